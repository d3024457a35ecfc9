# line_element: embedded roots of 1-D elements, each root node tied to the soil
# point at the same place (design §5; docs/theory/line_element.md).
rhizo_add_plugin(contact_line_element SOURCES LineElement.cpp OUTPUT_DIRECTORY ${RHIZO_BUILD_PLUGIN_DIR})
install(TARGETS contact_line_element LIBRARY DESTINATION ${RHIZO_PLUGIN_INSTALL_DIR})
