# ntn: node-to-node contact for conforming interfaces, paired once in the
# reference configuration (design §5; Wriggers 2006 §4.2).
rhizo_add_plugin(contact_ntn SOURCES Ntn.cpp OUTPUT_DIRECTORY ${RHIZO_BUILD_PLUGIN_DIR})
install(TARGETS contact_ntn LIBRARY DESTINATION ${RHIZO_PLUGIN_INSTALL_DIR})
