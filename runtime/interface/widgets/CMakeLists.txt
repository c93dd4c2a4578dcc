# The widget tree, its layout and materials: no GL here; the renderer draws the surfaces this module collects.
# glint::Ui, the loaded UI over a tree, is defined above it, in glint_markup.
glint_add_module(glint_widgets
  src/widget.cpp src/material.cpp src/layout.cpp src/draw_list.cpp src/properties.cpp src/property_values.cpp src/widget_defaults.cpp
  src/data_model.cpp src/data_list.cpp src/easing.cpp src/transitions.cpp src/animations.cpp src/widget_states.cpp src/events.cpp src/bindings.cpp src/input.cpp
  src/expression.cpp src/expression_lexer.cpp src/expression_parser.cpp src/expression_types.cpp src/expression_functions.cpp
  src/expression_evaluate.cpp src/expression_format.cpp
  src/custom_widget_type.cpp src/custom_widget_draw.cpp src/ui_files.cpp src/text_measurer.cpp src/widget_index.cpp src/repeat.cpp src/ui_tree.cpp
  src/scroll_motion.cpp src/scrolling.cpp src/pages.cpp src/row_extents.cpp src/list_view.cpp
  src/ui_scale.cpp src/key_names.cpp src/overflow.cpp src/text_editing.cpp src/text_field.cpp
  src/frame_budget.cpp)
target_link_libraries(glint_widgets PUBLIC glm::glm glint_text PRIVATE glint_source glint_warnings)
