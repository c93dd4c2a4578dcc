# Installs the build into a fresh prefix, builds samples/embed against the installed package only, runs it
# headless and checks the frame. Arguments: BINARY_DIR, SOURCE_DIR, WORK_DIR, IMAGE_CHECK.
function(run_step description)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  message(STATUS "${description}:\n${output}${errors}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${description} failed (${status}): ${ARGN}")
  endif()
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${prefix}")
run_step("install" "${CMAKE_COMMAND}" --install "${BINARY_DIR}" --prefix "${prefix}")
foreach(installed include/glint/Ui.h include/glint/ExternalContextBackend.h bin/glint share/glint/fonts
                  share/glint/probes share/glint/models lib/cmake/Glint/GlintConfig.cmake lib/pkgconfig/glint.pc
                  lib/pkgconfig/glint-shared.pc lib/libglint.so)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "the install put no ${installed} under ${prefix}")
  endif()
endforeach()
# libglint.so exports the public API (GLINT_API, include/glint/Export.h) and nothing of the modules' internals or
# of the third-party code they use.
execute_process(COMMAND nm -D --defined-only -C "${prefix}/lib/libglint.so" OUTPUT_VARIABLE exported RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "nm cannot list the symbols of ${prefix}/lib/libglint.so")
endif()
# A line is "ADDRESS TYPE NAME"; the name's own namespace counts, not the types in its parameters.
string(REGEX MATCHALL "\n[0-9a-f]+ [A-Za-z] (typeinfo for |typeinfo name for |vtable for )?(cv|YAML|glm|tinyxml2|glint::camera|glint::capture|glint::gl|glint::text|glint::ImageCache|glint::UiTree)::[^\n]*"
       internal "\n${exported}")
if(internal)
  list(LENGTH internal count)
  list(SUBLIST internal 0 5 first)
  message(FATAL_ERROR "libglint.so exports ${count} internal or third-party symbols, for example:\n${first}")
endif()
string(REGEX MATCHALL "glint::Renderer::render\\(|glint::Ui::loadFile|glint::Lighting::Builder::build" api "${exported}")
list(LENGTH api found)
if(found LESS 3)
  message(FATAL_ERROR "libglint.so does not export the public API (found ${api})")
endif()
file(GLOB_RECURSE private_headers "${prefix}/include/*")
list(FILTER private_headers EXCLUDE REGEX "/include/glint/[A-Za-z]+\\.h$")
if(private_headers)
  message(FATAL_ERROR "the install put non-public headers in place: ${private_headers}")
endif()

foreach(pc glint glint-shared)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PKG_CONFIG_PATH=${prefix}/lib/pkgconfig"
                  pkg-config --cflags --libs ${pc} RESULT_VARIABLE status OUTPUT_VARIABLE flags ERROR_VARIABLE errors)
  string(FIND "${flags}" "-I${prefix}/" include_flag)
  if(NOT status EQUAL 0 OR include_flag EQUAL -1)
    message(FATAL_ERROR "pkg-config ${pc} does not point into ${prefix}: ${flags}${errors}")
  endif()
endforeach()

# The sample twice, against the static modules and against libglint.so. Only the prefix is searched, so it
# cannot reach the build tree.
foreach(link static shared)
  if(link STREQUAL "shared")
    set(shared ON)
  else()
    set(shared OFF)
  endif()
  set(sample "${WORK_DIR}/sample-${link}")
  file(REMOVE_RECURSE "${sample}")
  run_step("configure the sample (${link})" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/samples/embed" -B "${sample}"
           -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" -DGLINT_EMBED_SHARED=${shared})
  run_step("build the sample (${link})" "${CMAKE_COMMAND}" --build "${sample}" -j2)
  execute_process(COMMAND readelf -d "${sample}/glint_embed" OUTPUT_VARIABLE dynamic)
  string(FIND "${dynamic}" "libglint.so" needs_shared)
  if(shared AND needs_shared EQUAL -1)
    message(FATAL_ERROR "the shared build of the sample does not load libglint.so:\n${dynamic}")
  elseif(NOT shared AND NOT needs_shared EQUAL -1)
    message(FATAL_ERROR "the static build of the sample loads libglint.so")
  endif()

  set(image "${WORK_DIR}/embed-${link}.png")
  file(REMOVE "${image}")
  run_step("run the sample headless (${link})" "${CMAKE_COMMAND}" -E env "GLINT_ASSET_DIR=${prefix}/share/glint"
           "${sample}/glint_embed" "${SOURCE_DIR}/samples/embed/player.xml" --headless "${image}")
  run_step("check the frame (${link})" "${IMAGE_CHECK}" "${image}" 480 200)
endforeach()
