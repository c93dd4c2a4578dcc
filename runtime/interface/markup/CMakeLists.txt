# The markup compiler: XML (tinyxml2) to a widget tree, with file:line:column diagnostics; and glint::Ui, the
# loaded UI, whole here: loading compiles markup, so the library that defines Ui links the compiler.
glint_add_module(glint_markup
  src/source_text.cpp src/xml_scanner.cpp src/schema.cpp src/schema_xsd.cpp src/diagnostic.cpp src/diagnostic_sink.cpp src/markup_parser.cpp
  src/include_expander.cpp src/element_checks.cpp src/material_definitions.cpp src/data_declarations.cpp src/components.cpp
  src/property_reader.cpp src/behaviour_reader.cpp src/animation_reader.cpp src/binding_names.cpp src/binding_compiler.cpp src/style_rules.cpp src/unchecked_uses.cpp src/widget_builder.cpp src/ui_compiler.cpp
  src/markup_formatter.cpp src/ui_loader.cpp src/ui.cpp src/list_model.cpp)
target_link_libraries(glint_markup PUBLIC glint_widgets glint_plugins PRIVATE glint_source PkgConfig::TINYXML2 glint_warnings)
