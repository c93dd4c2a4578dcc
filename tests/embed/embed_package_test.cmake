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
file(REMOVE_RECURSE "${prefix}" "${WORK_DIR}/sample")
run_step("install" "${CMAKE_COMMAND}" --install "${BINARY_DIR}" --prefix "${prefix}")
foreach(installed include/glint/Ui.h include/glint/ExternalContextBackend.h bin/glint share/glint/fonts
                  share/glint/probes share/glint/models lib/cmake/Glint/GlintConfig.cmake lib/pkgconfig/glint.pc)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "the install put no ${installed} under ${prefix}")
  endif()
endforeach()
file(GLOB_RECURSE private_headers "${prefix}/include/*")
list(FILTER private_headers EXCLUDE REGEX "/include/glint/[A-Za-z]+\\.h$")
if(private_headers)
  message(FATAL_ERROR "the install put non-public headers in place: ${private_headers}")
endif()

# Only the prefix is searched, so the sample cannot reach the build tree.
run_step("configure the sample" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/samples/embed" -B "${WORK_DIR}/sample"
         -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
run_step("build the sample" "${CMAKE_COMMAND}" --build "${WORK_DIR}/sample" -j2)
execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PKG_CONFIG_PATH=${prefix}/lib/pkgconfig"
                pkg-config --cflags --libs glint RESULT_VARIABLE status OUTPUT_VARIABLE flags ERROR_VARIABLE errors)
string(FIND "${flags}" "-I${prefix}/" include_flag)
if(NOT status EQUAL 0 OR include_flag EQUAL -1)
  message(FATAL_ERROR "pkg-config glint does not point into ${prefix}: ${flags}${errors}")
endif()

set(image "${WORK_DIR}/embed.png")
file(REMOVE "${image}")
run_step("run the sample headless" "${CMAKE_COMMAND}" -E env "GLINT_ASSET_DIR=${prefix}/share/glint"
         "${WORK_DIR}/sample/glint_embed" "${SOURCE_DIR}/samples/showcase/showcase.xml" --headless "${image}")
run_step("check the frame" "${IMAGE_CHECK}" "${image}" 720 420)
