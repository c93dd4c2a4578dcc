# glint_add_module(TARGET SOURCES...): one module's static library. A module's folder holds include/<module>/, its
# public headers, which reach only the targets that link it (so a file that includes a module its target does not
# link fails to compile), and src/, its sources and private headers, which its sources include by bare name.
function(glint_add_module target)
  add_library(${target} STATIC ${ARGN})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include)
endfunction()

# glint_internal_access(TARGET): a white-box test or benchmark, which may also include a module's private
# headers, spelled "<module>/src/<header>.h" so that the reach into a module's inside shows where it is made.
function(glint_internal_access target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/runtime/foundation
    ${PROJECT_SOURCE_DIR}/runtime/environment ${PROJECT_SOURCE_DIR}/runtime/interface
    ${PROJECT_SOURCE_DIR}/runtime/drawing)
endfunction()
