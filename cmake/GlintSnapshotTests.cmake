# glint_add_snapshot_tests(CASES FILE [PLUGINS LIBRARY...]): registers each case of a snapshot cases file (docs/testing.md) as a CTest
# test of the same name, labelled snapshot, that runs `glint test FILE --filter NAME`, so `ctest -R NAME` runs one
# case and a failure's log holds its numbers and its images. The file is read again when it changes. The names come
# from the first column of each line that is not blank or a comment; everything else, a bad line included, is read
# and reported by glint test itself (FILE:LINE:COLUMN), so there is one reader of the format. Images and the report
# go to snapshot-report/ in the current binary folder. GLINT_PROGRAM is the glint program (GlintConfig.cmake sets
# it to the installed one). PLUGINS are plugin libraries (paths or targets, as glint_add_plugin makes them) given to
# each case as glint test --plugin.
function(glint_add_snapshot_tests)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "CASES" "PLUGINS")
  if(NOT arg_CASES OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "glint_add_snapshot_tests(CASES FILE [PLUGINS LIBRARY...]) takes one cases file (given: ${ARGV})")
  endif()
  set(plugin_options "")
  foreach(plugin IN LISTS arg_PLUGINS)
    if(TARGET "${plugin}")
      list(APPEND plugin_options --plugin "$<TARGET_FILE:${plugin}>")
    else()
      get_filename_component(plugin "${plugin}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
      list(APPEND plugin_options --plugin "${plugin}")
    endif()
  endforeach()
  if(NOT GLINT_PROGRAM)
    message(FATAL_ERROR "glint_add_snapshot_tests: GLINT_PROGRAM does not name the glint program")
  endif()
  get_filename_component(cases "${arg_CASES}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${cases}")
    message(FATAL_ERROR "glint_add_snapshot_tests: no cases file ${cases}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${cases}")
  file(STRINGS "${cases}" lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*(#|\r?$)" OR NOT line MATCHES "^[ \t]*([^ \t|]+)")
      continue()
    endif()
    set(name "${CMAKE_MATCH_1}")
    add_test(NAME "${name}" COMMAND "${GLINT_PROGRAM}" test "${cases}" --filter "${name}"
             --output "${CMAKE_CURRENT_BINARY_DIR}/snapshot-report" ${plugin_options})
    set_tests_properties("${name}" PROPERTIES LABELS snapshot)
  endforeach()
endfunction()
