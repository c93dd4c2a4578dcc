# The markup compiler: XML (tinyxml2) to a widget tree, with file:line:column diagnostics; and glint::Ui, the
# loaded UI, whole here: loading compiles markup, so the library that defines Ui links the compiler.
add_library(glint_markup STATIC
  source_text.cpp xml_scanner.cpp schema.cpp schema_xsd.cpp diagnostic.cpp diagnostic_sink.cpp markup_parser.cpp
  include_expander.cpp element_checks.cpp material_definitions.cpp data_declarations.cpp components.cpp
  property_reader.cpp behaviour_reader.cpp style_rules.cpp widget_builder.cpp ui_compiler.cpp
  markup_formatter.cpp ui_loader.cpp ui.cpp)
target_include_directories(glint_markup PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})
target_link_libraries(glint_markup PUBLIC glint_widgets PRIVATE glint_source PkgConfig::TINYXML2 glint_warnings)
