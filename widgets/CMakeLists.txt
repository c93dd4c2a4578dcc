# The widget tree, its layout and materials: no GL here; the renderer draws the surfaces this module collects.
# glint::Ui, the loaded UI over a tree, is defined above it, in glint_markup.
add_library(glint_widgets STATIC
  widget.cpp material.cpp layout.cpp draw_list.cpp properties.cpp property_values.cpp widget_defaults.cpp
  data_model.cpp easing.cpp transitions.cpp widget_states.cpp events.cpp bindings.cpp input.cpp
  custom_widget_type.cpp custom_widget_draw.cpp ui_files.cpp text_measurer.cpp widget_index.cpp ui_tree.cpp)
target_include_directories(glint_widgets PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})
target_link_libraries(glint_widgets PUBLIC glm::glm glint_text PRIVATE glint_source glint_warnings)
