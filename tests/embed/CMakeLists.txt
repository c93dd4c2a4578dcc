# The embedding API (embed_api_tests) and the installed package used from outside the tree (embed_package).
# The API tests use the public headers only and link libglint.so, so each declaration they reach must be
# exported (GLINT_API).
glint_add_test(embed_api_tests SOURCES api_test.cpp input_test.cpp keyboard_test.cpp image_test.cpp custom_widget_test.cpp context_loss_test.cpp
  result_test.cpp
  LIBS glint_shared PkgConfig::EGL PkgConfig::GLESV2 LABELS embed)

add_executable(embed_image_check embed_image_check.cpp)
target_link_libraries(embed_image_check PRIVATE glint_io glint_warnings)

add_test(NAME embed_package
  COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package -DIMAGE_CHECK=$<TARGET_FILE:embed_image_check>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_package_test.cmake)
set_tests_properties(embed_package PROPERTIES LABELS embed TIMEOUT 300)
