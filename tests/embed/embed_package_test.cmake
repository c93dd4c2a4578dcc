# Installs the build into a fresh prefix, builds the meters plugin (with glint_add_plugin, and with pkg-config's
# flags) and samples/embed against the installed package only, runs the sample headless and checks the frame; then
# moves the prefix out of the build tree and checks that the installed programs find their library, assets and
# plugins there, never in the source tree, that glint lint, snap and test take a UI that imports the plugin, and
# that an application's cases file that uses the plugin runs under CTest through glint_add_snapshot_tests(PLUGINS).
# Arguments: BINARY_DIR, SOURCE_DIR, WORK_DIR, IMAGE_CHECK.
cmake_minimum_required(VERSION 3.25)  # the policies of today: if() takes a quoted "shared" as text, not a variable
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
                  lib/pkgconfig/glint-shared.pc lib/pkgconfig/glint-plugin.pc lib/libglint.so
                  lib/cmake/Glint/GlintSnapshotTests.cmake lib/cmake/Glint/GlintPlugin.cmake)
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
# An application of libglint.so compiles against Glint's headers and GLM's only: the include paths are Glint's and
# those GLM's own package gives.
execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PKG_CONFIG_PATH=${prefix}/lib/pkgconfig"
                pkg-config --cflags glint-shared OUTPUT_VARIABLE shared_cflags)
execute_process(COMMAND pkg-config --cflags glm OUTPUT_VARIABLE glm_cflags)
string(REGEX MATCHALL "-I[^ \n]+" shared_includes "${shared_cflags}")
string(REGEX MATCHALL "-I[^ \n]+" allowed_includes "-I${prefix}/lib/pkgconfig/../../include ${glm_cflags}")
list(REMOVE_ITEM shared_includes ${allowed_includes})
file(READ "${prefix}/lib/pkgconfig/glint-shared.pc" shared_pc)
if(shared_includes OR shared_pc MATCHES "Requires.private")
  message(FATAL_ERROR
          "glint-shared.pc gives include paths beyond Glint's and GLM's (${shared_includes}):\n${shared_pc}")
endif()

# The meters plugin out of tree, by glint_add_plugin, installed into the prefix's lib/glint/plugins; and by hand
# with pkg-config's flags alone.
set(meters "${WORK_DIR}/meters")
file(REMOVE_RECURSE "${meters}")
run_step("configure the meters plugin" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/samples/plugins/meters" -B "${meters}"
         -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
run_step("build the meters plugin" "${CMAKE_COMMAND}" --build "${meters}" -j2)
run_step("install the meters plugin into Glint's prefix" "${CMAKE_COMMAND}" --install "${meters}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/lib/glint/plugins/meters.so")
  message(FATAL_ERROR "the meters plugin did not install into ${prefix}/lib/glint/plugins")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PKG_CONFIG_PATH=${prefix}/lib/pkgconfig"
                pkg-config --cflags --libs glint-plugin OUTPUT_VARIABLE plugin_flags RESULT_VARIABLE status)
separate_arguments(plugin_flags UNIX_COMMAND "${plugin_flags}")
file(MAKE_DIRECTORY "${WORK_DIR}/meters-pkg-config")
set(pkg_config_meters "${WORK_DIR}/meters-pkg-config/meters.so")
run_step("build the meters plugin with pkg-config's flags" c++ -std=c++20 "${SOURCE_DIR}/samples/plugins/meters/meters.cpp"
         ${plugin_flags} -o "${pkg_config_meters}")
run_step("lint the sample's UI with the pkg-config plugin" "${prefix}/bin/glint" lint
         "${SOURCE_DIR}/samples/embed/player.xml" --plugin "${pkg_config_meters}")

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
  if(shared)
    run_step("install the sample into Glint's prefix" "${CMAKE_COMMAND}" --install "${sample}" --prefix "${prefix}")
  endif()
  execute_process(COMMAND readelf -d "${sample}/glint_embed" OUTPUT_VARIABLE dynamic)
  string(FIND "${dynamic}" "libglint.so" needs_shared)
  if(shared AND needs_shared EQUAL -1)
    message(FATAL_ERROR "the shared build of the sample does not load libglint.so:\n${dynamic}")
  elseif(NOT shared AND NOT needs_shared EQUAL -1)
    message(FATAL_ERROR "the static build of the sample loads libglint.so")
  endif()

  set(image "${WORK_DIR}/embed-${link}.png")
  file(REMOVE "${image}")
  # Built outside the prefix, the sample finds the plugin through GLINT_PLUGIN_PATH.
  run_step("run the sample headless (${link})" "${CMAKE_COMMAND}" -E env "GLINT_ASSET_DIR=${prefix}/share/glint"
           "GLINT_PLUGIN_PATH=${prefix}/lib/glint/plugins"
           "${sample}/glint_embed" "${SOURCE_DIR}/samples/embed/player.xml" --headless "${image}")
  run_step("check the frame (${link})" "${IMAGE_CHECK}" "${image}" 480 200)
endforeach()

# The install moved away from where it was made: copied out of the build tree, the original removed. Neither the
# installed glint nor libglint.so may reach the source tree: they find the assets beside themselves.
string(MD5 work_hash "${WORK_DIR}")
string(SUBSTRING "${work_hash}" 0 12 work_hash)
set(temporary "$ENV{TMPDIR}")
if(NOT temporary)
  set(temporary "/tmp")
endif()
set(moved "${temporary}/glint-package-${work_hash}")
file(REMOVE_RECURSE "${moved}")
file(COPY "${prefix}/" DESTINATION "${moved}")
file(REMOVE_RECURSE "${prefix}")
file(REAL_PATH "${moved}" moved)
file(COPY "${SOURCE_DIR}/samples/embed/player.xml" "${SOURCE_DIR}/samples/first-button/first-button.xml"
     DESTINATION "${moved}")
set(no_asset_dir "${CMAKE_COMMAND}" -E env --unset=GLINT_ASSET_DIR)

# glint links Glint's static modules, so it needs no RPATH to libglint.so; the shared sample carries $ORIGIN/../lib.
execute_process(COMMAND readelf -d "${moved}/bin/glint" OUTPUT_VARIABLE glint_dynamic)
execute_process(COMMAND readelf -d "${moved}/bin/glint_embed" OUTPUT_VARIABLE sample_dynamic)
string(FIND "${glint_dynamic}" "libglint.so" glint_loads)
string(FIND "${sample_dynamic}" "[$ORIGIN/../lib]" sample_rpath)
if(NOT glint_loads EQUAL -1 OR sample_rpath EQUAL -1)
  message(FATAL_ERROR "expected glint to load no libglint.so and glint_embed to find it through $ORIGIN/../lib:\n"
                      "${glint_dynamic}${sample_dynamic}")
endif()

function(expect_output description expected)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE output ERROR_VARIABLE errors RESULT_VARIABLE status)
  message(STATUS "${description}:\n${output}${errors}")
  string(FIND "${output}${errors}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR
            "${description}: expected '${expected}' in the output (status ${status}):\n${output}${errors}")
  endif()
endfunction()
expect_output("the moved glint's asset folder" "assets: ${moved}/share/glint\n"
              ${no_asset_dir} "${moved}/bin/glint" version)
string(CONCAT missing_warning "glint: GLINT_ASSET_DIR is '${moved}/missing', which does not exist; "
              "using '${moved}/share/glint' instead\n")
expect_output("a GLINT_ASSET_DIR that does not exist" "${missing_warning}"
              "${CMAKE_COMMAND}" -E env "GLINT_ASSET_DIR=${moved}/missing" "${moved}/bin/glint" version)
string(CONCAT fontless_warning "glint: GLINT_ASSET_DIR is '${moved}/share', which has no fonts/DejaVuSans-Bold.ttf; "
              "using '${moved}/share/glint' instead\n")
expect_output("a GLINT_ASSET_DIR without the font" "${fontless_warning}"
              "${CMAKE_COMMAND}" -E env "GLINT_ASSET_DIR=${moved}/share" "${moved}/bin/glint" version)

run_step("snap with the moved glint" ${no_asset_dir} "${moved}/bin/glint" snap "${moved}/first-button.xml"
         -o "${moved}/snap.png" --size 320x180)
run_step("check the moved glint's frame" "${IMAGE_CHECK}" "${moved}/snap.png" 320 180)
run_step("run the installed shared sample from the moved prefix" ${no_asset_dir} "${moved}/bin/glint_embed"
         "${moved}/player.xml" --headless "${moved}/embed.png")
run_step("check the installed shared sample's frame" "${IMAGE_CHECK}" "${moved}/embed.png" 480 200)

# The moved glint finds the installed plugin in its own lib/glint/plugins: lint, snap and test take the UI that
# imports it, the test through a cases file beside it (its golden made by --update, then compared).
run_step("lint the UI importing the installed plugin" ${no_asset_dir} "${moved}/bin/glint" lint "${moved}/player.xml")
run_step("snap the UI importing the installed plugin" ${no_asset_dir} "${moved}/bin/glint" snap "${moved}/player.xml"
         -o "${moved}/player.png")
run_step("check the plugin UI's frame" "${IMAGE_CHECK}" "${moved}/player.png" 480 200)
file(WRITE "${moved}/cases.txt" "player | player.xml | default | 0,0,0 | -\n")
run_step("make the plugin case's golden" ${no_asset_dir} "${moved}/bin/glint" test "${moved}/cases.txt" --update
         --output "${moved}/report")
expect_output("glint test on the plugin case" "1 passed, 0 failed"
              ${no_asset_dir} "${moved}/bin/glint" test "${moved}/cases.txt" --output "${moved}/report")

# An application's own snapshot tests through the installed package: a project that finds Glint, builds the meters
# plugin with glint_add_plugin and registers a cases file of two meter cases with glint_add_snapshot_tests(CASES
# ... PLUGINS meters). The installed plugin is put aside meanwhile, so only PLUGINS can give the import its library.
# Both cases pass under ctest; with one case's golden swapped for the other's, that case fails and the other passes.
file(RENAME "${moved}/lib/glint/plugins/meters.so" "${moved}/meters.so.aside")
set(app "${WORK_DIR}/meter-snapshots")
file(REMOVE_RECURSE "${app}")
file(WRITE "${app}/ui/meter.xml" [[<ui width="280" height="64" background="#1b1e23">
  <import plugin="meters"/>
  <lighting source="default"/>
  <column width="fill" height="fill" align="center" padding="16">
    <level-meter id="meter" value="0.3" segments="8"/>
  </column>
</ui>
]])
file(WRITE "${app}/ui/cases.txt" [[# NAME | UI FILE | ENVIRONMENT | ORIENTATION | ACTIONS
meter      | meter.xml | default | 0,0,0 | -
meter.full | meter.xml | default | 0,0,0 | set:meter.value=1
]])
file(WRITE "${app}/CMakeLists.txt" "cmake_minimum_required(VERSION 3.25)
project(MeterSnapshots LANGUAGES CXX)
enable_testing()
find_package(Glint CONFIG REQUIRED)
glint_add_plugin(meters SOURCES \"${SOURCE_DIR}/samples/plugins/meters/meters.cpp\")
glint_add_snapshot_tests(CASES ui/cases.txt PLUGINS meters)
")
run_step("configure the snapshot-testing application" "${CMAKE_COMMAND}" -S "${app}" -B "${app}/build"
         -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${moved}")
run_step("build its plugin" "${CMAKE_COMMAND}" --build "${app}/build" -j2)
run_step("make its goldens" ${no_asset_dir} "${moved}/bin/glint" test "${app}/ui/cases.txt" --update
         --plugin "${app}/build/meters.so" --output "${app}/report")
execute_process(COMMAND "${CMAKE_CTEST_COMMAND}" --test-dir "${app}/build" -N OUTPUT_VARIABLE listed)
if(NOT listed MATCHES "Test #1: meter\n.*Test #2: meter.full\n.*Total Tests: 2\n")
  message(FATAL_ERROR "the application did not register exactly the cases meter and meter.full:\n${listed}")
endif()
execute_process(COMMAND ${no_asset_dir} "${CMAKE_CTEST_COMMAND}" --test-dir "${app}/build" --output-on-failure
                RESULT_VARIABLE status OUTPUT_VARIABLE output)
message(STATUS "the application's snapshot tests:\n${output}")
if(NOT status EQUAL 0 OR NOT output MATCHES "100% tests passed, 0 tests failed out of 2")
  message(FATAL_ERROR "the application's snapshot tests with the plugin did not pass")
endif()
file(COPY_FILE "${app}/ui/goldens/meter.png" "${app}/ui/goldens/meter.full.png")
execute_process(COMMAND ${no_asset_dir} "${CMAKE_CTEST_COMMAND}" --test-dir "${app}/build" --output-on-failure
                RESULT_VARIABLE status OUTPUT_VARIABLE output)
message(STATUS "with meter.full's golden swapped for meter's:\n${output}")
if(status EQUAL 0 OR NOT output MATCHES "FAIL    meter.full: " OR NOT output MATCHES "1 tests failed out of 2"
   OR NOT output MATCHES "- meter.full \\(Failed\\)" OR output MATCHES "- meter \\(Failed\\)")
  message(FATAL_ERROR "the case whose golden shows another meter did not fail alone")
endif()
file(RENAME "${moved}/meters.so.aside" "${moved}/lib/glint/plugins/meters.so")

# Without the installed font both fail and say where they looked; the source tree, which holds it, is not a place
# an installed copy looks.
file(REMOVE_RECURSE "${moved}/share/glint/fonts")
foreach(program glint glint_embed)
  if(program STREQUAL "glint")
    set(command "${moved}/bin/glint" snap "${moved}/first-button.xml" -o "${moved}/none.png")
  else()
    set(command "${moved}/bin/glint_embed" "${moved}/player.xml" --headless "${moved}/none.png")
  endif()
  execute_process(COMMAND ${no_asset_dir} ${command}
                  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  string(FIND "${errors}" "no asset folder holds fonts/DejaVuSans-Bold.ttf (looked in '${moved}/share/glint'" looked)
  string(FIND "${output}${errors}" "${SOURCE_DIR}" source_named)
  if(status EQUAL 0 OR looked EQUAL -1 OR NOT source_named EQUAL -1)
    message(FATAL_ERROR "${program} without its installed font should fail, naming where it looked and not the source "
                        "tree (status ${status}):\n${output}${errors}")
  endif()
  message(STATUS "${program} without its installed font:\n${errors}")
endforeach()
file(REMOVE_RECURSE "${moved}")
