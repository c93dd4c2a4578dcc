include(GoogleTest)

# glint_add_test(NAME SOURCES... LIBS ...): one GoogleTest binary, each of its tests registered with CTest.
function(glint_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main glint_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support ${PROJECT_SOURCE_DIR})
  glint_internal_access(${name})
  target_compile_definitions(${name} PRIVATE
    GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GLINT_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(lighting)
add_subdirectory(fuzz)
add_subdirectory(camera)
add_subdirectory(capture)
add_subdirectory(embed)
add_subdirectory(plugins)
add_subdirectory(soak)

glint_add_test(markup_tests
  SOURCES markup/xml_scanner_test.cpp markup/ui_loader_test.cpp markup/diagnostics_test.cpp markup/include_test.cpp markup/components_styles_test.cpp markup/elements_test.cpp markup/behaviour_test.cpp markup/reload_test.cpp markup/formatter_test.cpp markup/value_parsing_test.cpp markup/fuzz_regressions_test.cpp markup/expression_bindings_test.cpp markup/schema_test.cpp markup/xsd_test.cpp markup/docs_tables_test.cpp
  markup/list_data_test.cpp markup/repeat_test.cpp markup/ui_scale_test.cpp markup/animation_test.cpp
  markup/material_properties_test.cpp markup/glass_group_markup_test.cpp
  markup/text_markup_test.cpp
  LIBS glint_markup LABELS markup)
# The schema test validates markup with xmllint (libxml2-utils, which scripts/install-dependencies installs).
find_program(XMLLINT xmllint)
if(NOT XMLLINT)
  set(XMLLINT "")
  message(STATUS "xmllint not found: the XSD validation tests skip (scripts/install-dependencies installs it)")
endif()
target_compile_definitions(markup_tests PRIVATE GLINT_XMLLINT="${XMLLINT}")
glint_add_test(widgets_tests SOURCES widgets/layout_test.cpp widgets/property_values_test.cpp widgets/expression_test.cpp
  LIBS glint_widgets LABELS widgets)
glint_add_test(input_tests SOURCES widgets/input_test.cpp widgets/custom_container_test.cpp widgets/scroll_view_test.cpp widgets/pages_test.cpp widgets/page_transitions_test.cpp
  widgets/list_view_test.cpp LIBS glint_markup glint_widgets LABELS widgets)
glint_add_test(text_field_tests SOURCES widgets/text_editing_test.cpp widgets/text_field_test.cpp widgets/paragraph_test.cpp LIBS glint_markup glint_widgets LABELS widgets)
glint_add_test(render_tests
  SOURCES render/render_test.cpp render/shader_program_test.cpp render/shading_reference_test.cpp
    render/missing_assets_test.cpp render/headless_backend_test.cpp render/parallax_test.cpp render/text_relief_test.cpp
    render/backdrop_blur_test.cpp render/texture_upload_test.cpp render/image_widget_test.cpp
    render/render_if_changed_test.cpp render/repeat_render_test.cpp render/scroll_clip_test.cpp render/command_bounds_test.cpp render/frame_parts_test.cpp render/model_view_test.cpp render/bloom_test.cpp render/legibility_test.cpp
    render/ui_scale_render_test.cpp render/image_cache_test.cpp render/material_properties_render_test.cpp render/looks_test.cpp render/glass_lens_test.cpp render/glass_veil_test.cpp
    render/glass_rim_light_test.cpp render/reduce_transparency_test.cpp render/glass_capture_test.cpp
    render/glass_group_test.cpp render/frame_budget_test.cpp
  LIBS glint_render glint_backends glint_markup glint_io glint_snapshot LABELS render)
glint_add_test(snapshot_tests SOURCES snapshots/snapshot_test.cpp LIBS glint_snapshot glint_io LABELS snapshot)
# samples/embed/player.xml imports the meters plugin, which the suite gives each case as glint test --plugin does.
set_target_properties(snapshot_tests PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(snapshot_tests PRIVATE GLINT_METERS_PLUGIN="$<TARGET_FILE:meters>")
add_dependencies(snapshot_tests meters)
glint_add_test(source_tests SOURCES source/source_spec_test.cpp LIBS glint_source LABELS source)
glint_add_test(scene_tests SOURCES scene/orientation_test.cpp scene/camera_frames_test.cpp scene/lighting_builder_test.cpp
  LIBS glint_scene glint_capture glint_camera LABELS scene)
glint_add_test(cli_tests SOURCES cli/cli_test.cpp cli/bake_test.cpp cli/snap_orientation_test.cpp cli/snap_inspector_test.cpp
  cli/snap_scroll_test.cpp cli/snap_text_test.cpp cli/snap_animation_test.cpp cli/command_line_test.cpp
  cli/test_command_test.cpp cli/plugin_options_test.cpp
  LIBS glint_io glint_scene LABELS cli)
target_compile_definitions(cli_tests PRIVATE GLINT_CLI_PATH="$<TARGET_FILE:glint>" GLINT_METERS_PLUGIN="$<TARGET_FILE:meters>"
  GLINT_RESERVED_NAME_PLUGIN="$<TARGET_FILE:reserved_name_plugin>" GLINT_XMLLINT="${XMLLINT}")
add_dependencies(cli_tests glint meters reserved_name_plugin)
# glint_add_snapshot_tests(CASES FILE) (cmake/GlintSnapshotTests.cmake) used by a project of its own.
add_test(NAME cli_add_snapshot_tests
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/add-snapshot-tests
          -DGLINT=$<TARGET_FILE:glint> -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/add_snapshot_tests_test.cmake)
set_tests_properties(cli_add_snapshot_tests PROPERTIES LABELS cli TIMEOUT 120)

# The module layers (docs/architecture.md): no include runs upward or reaches into another module's src/.
add_test(NAME Architecture.ModuleLayers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.cmake)
set_tests_properties(Architecture.ModuleLayers PROPERTIES LABELS architecture)
# The check itself, on a fixture tree that breaks each of its rules.
add_test(NAME Architecture.LayerCheckCatchesEachBrokenRule
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/architecture/broken
          -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.cmake)
set_tests_properties(Architecture.LayerCheckCatchesEachBrokenRule PROPERTIES LABELS architecture
  PASS_REGULAR_EXPRESSION "stray: module folder not in the layer table.*upward.cpp:2: io includes render, a module above it.*upward.cpp:3: includes .render/src/private_part.h.: a module's src/ is private.*frame_part.h:3: public header includes .private_part.h.*5 include.s. break the module layers")

# The viewer in a real window under Xvfb, driven by xdotool (scripts/install-dependencies installs both).
find_program(XVFB Xvfb)
find_program(XDOTOOL xdotool)
if(XVFB AND XDOTOOL)
  add_test(NAME Viewer.WindowInputScreenshotsAndLiveReloadUnderXvfb
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_test.sh $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/test-output/viewer)
  set_tests_properties(Viewer.WindowInputScreenshotsAndLiveReloadUnderXvfb PROPERTIES LABELS viewer TIMEOUT 300)
  # A plugin rebuilt under the running viewer: the swatch plugin built red, then blue in its place.
  foreach(tint red blue)
    glint_add_plugin(swatch_${tint} SOURCES viewer/swatch_plugin.cpp)
  endforeach()
  target_compile_definitions(swatch_red PRIVATE SWATCH_TINT=0.9f,0.2f,0.15f)
  target_compile_definitions(swatch_blue PRIVATE SWATCH_TINT=0.15f,0.35f,0.95f)
  add_test(NAME Viewer.PluginRebuiltUnderTheRunningViewerUnderXvfb
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/plugin_reload_test.sh $<TARGET_FILE:glint>
            $<TARGET_FILE:swatch_red> $<TARGET_FILE:swatch_blue> ${CMAKE_BINARY_DIR}/test-output/viewer-plugin-reload)
  set_tests_properties(Viewer.PluginRebuiltUnderTheRunningViewerUnderXvfb PROPERTIES LABELS viewer TIMEOUT 120)
else()
  message(STATUS "Xvfb or xdotool not found: the viewer test is not registered (scripts/install-dependencies installs them)")
endif()
