# Install: where the copy of Glint that runs lies, which the assets and the installed plugins are found from.
glint_add_module(glint_install src/loaded_object.cpp)
target_link_libraries(glint_install PRIVATE ${CMAKE_DL_LIBS} glint_warnings)
