# nts: classic one-pass node-to-segment contact (Wriggers 2006 §4.3, §9; design §5).
# NodeToSegment.h holds the kinematics; contact_nts_stabilised includes it too.
rhizo_add_plugin(contact_nts SOURCES Nts.cpp OUTPUT_DIRECTORY ${RHIZO_BUILD_PLUGIN_DIR})
install(TARGETS contact_nts LIBRARY DESTINATION ${RHIZO_PLUGIN_INSTALL_DIR})
