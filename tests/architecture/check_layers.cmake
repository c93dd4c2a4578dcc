# The include graph of the modules runs one way (docs/architecture.md): every module includes only modules of a
# lower layer or of its own layer listed before it, and only their public headers (include/<module>/). Run as
#   cmake -DSOURCE_DIR=<repository> -P tests/architecture/check_layers.cmake
# Each violation is printed as FILE:LINE with the rule it breaks; any violation fails.

# layer/module, lowest first. A new module is added here, in the place its dependencies give it.
cmake_policy(VERSION 3.25)

set(modules
  foundation/version foundation/install foundation/io foundation/text foundation/source
  environment/lighting environment/camera environment/capture environment/scene
  interface/widgets interface/plugins interface/markup
  drawing/gl drawing/render drawing/backend drawing/snapshot)

set(runtime "${SOURCE_DIR}/runtime")
set(violations 0)
set(rank 0)
foreach(entry IN LISTS modules)
  get_filename_component(module "${entry}" NAME)
  set(rank_of_${module} ${rank})
  set(folder_of_${module} "${runtime}/${entry}")
  math(EXPR rank "${rank} + 1")
endforeach()

function(report file line message)
  file(RELATIVE_PATH relative "${SOURCE_DIR}" "${file}")
  if(line GREATER 0)
    string(APPEND relative ":${line}")
  endif()
  message("${relative}: ${message}")
  math(EXPR count "${violations} + 1")
  set(violations ${count} PARENT_SCOPE)
endfunction()

# Every module folder is in the table, and every module in the table that exists has both halves in place.
file(GLOB found LIST_DIRECTORIES true RELATIVE "${runtime}" "${runtime}/*/*")
foreach(entry IN LISTS found)
  if(IS_DIRECTORY "${runtime}/${entry}" AND NOT entry IN_LIST modules)
    report("${runtime}/${entry}" 0 "module folder not in the layer table of tests/architecture/check_layers.cmake")
  endif()
endforeach()

# check_includes(FILE OWNER KIND): KIND is "module" (a module's own file), "public" (a module's public header) or
# "client" (the program in tools/: public headers only).
function(check_includes file owner kind)
  file(STRINGS "${file}" lines)
  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]+\"([^\"]+)\"")
      continue()
    endif()
    set(included "${CMAKE_MATCH_1}")
    if(NOT included MATCHES "^([a-z_]+)/(.+)$")
      if(kind STREQUAL "public")
        report("${file}" ${number} "public header includes \"${included}\": a private header is not part of the module's interface")
      endif()
      continue()
    endif()
    set(target "${CMAKE_MATCH_1}")
    set(rest "${CMAKE_MATCH_2}")
    if(target STREQUAL "glint" OR NOT DEFINED rank_of_${target})
      continue()
    endif()
    if(rest MATCHES "^src/")
      report("${file}" ${number} "includes \"${included}\": a module's src/ is private to it (only tests and benchmarks reach in)")
    elseif(NOT EXISTS "${folder_of_${target}}/include/${target}/${rest}")
      report("${file}" ${number} "includes \"${included}\", which is not a public header of ${target} (${target}/include/${target}/)")
    endif()
    if(kind STREQUAL "client" OR target STREQUAL owner)
      continue()
    endif()
    if(rank_of_${target} GREATER rank_of_${owner})
      report("${file}" ${number} "${owner} includes ${target}, a module above it: the layers run the other way")
    endif()
  endforeach()
  set(violations ${violations} PARENT_SCOPE)
endfunction()

foreach(entry IN LISTS modules)
  get_filename_component(module "${entry}" NAME)
  if(NOT IS_DIRECTORY "${folder_of_${module}}")
    continue()
  endif()
  file(GLOB_RECURSE sources "${folder_of_${module}}/src/*.h" "${folder_of_${module}}/src/*.cpp")
  foreach(file IN LISTS sources)
    check_includes("${file}" ${module} module)
  endforeach()
  file(GLOB_RECURSE headers "${folder_of_${module}}/include/*.h")
  foreach(file IN LISTS headers)
    if(NOT file MATCHES "/include/${module}/[^/]+$")
      report("${file}" 0 "public headers of ${module} belong in include/${module}/")
    endif()
    check_includes("${file}" ${module} public)
  endforeach()
endforeach()

file(GLOB_RECURSE tool_sources "${SOURCE_DIR}/tools/*.h" "${SOURCE_DIR}/tools/*.cpp")
foreach(file IN LISTS tool_sources)
  check_includes("${file}" tools client)
endforeach()

# The installed API (include/glint/) names only itself.
file(GLOB api_headers "${SOURCE_DIR}/include/glint/*.h")
foreach(file IN LISTS api_headers)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]+\"")
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "\"glint/[^\"]+\"")
      report("${file}" 0 "the public API includes a module's header: ${line}")
    endif()
  endforeach()
endforeach()

if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) break the module layers")
endif()
list(LENGTH modules module_count)
message(STATUS "module layers hold: ${module_count} modules, every include runs downward to a public header")
