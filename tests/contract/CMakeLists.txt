# Contract tests: every material, interface law and contact scheme registered by the
# plugins of the build tree (design §7). One executable; each check shows up in
# ctest per plugin name, e.g.
# Registered/MaterialContract.TangentMatchesFiniteDifferences/neo_hookean,
# Registered/InterfaceLawContract.TangentMatchesFiniteDifferences/mohr_coulomb.
add_executable(rhizo_contract_tests test_material_contract.cpp test_interface_law_contract.cpp
                                    test_contact_scheme_contract.cpp)
target_link_libraries(rhizo_contract_tests PRIVATE rhizo_core GTest::gtest_main)
target_include_directories(rhizo_contract_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(rhizo_contract_tests PRIVATE RHIZO_BUILD_PLUGIN_DIR="${RHIZO_BUILD_PLUGIN_DIR}")

# The tests load every plugin built in plugins/, so build them first. The unit
# tests load plugins too (e.g. the neo_hookean closed forms), so they get the
# same dependency. Targets are collected from plugins/*/ rather than named, so
# a new plugin folder needs no edit here.
get_property(rhizo_plugin_subdirs DIRECTORY ${PROJECT_SOURCE_DIR}/plugins PROPERTY SUBDIRECTORIES)
foreach(dir ${rhizo_plugin_subdirs})
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    add_dependencies(rhizo_contract_tests ${t})
    if(TARGET rhizo_unit_tests)
      add_dependencies(rhizo_unit_tests ${t})
    endif()
  endforeach()
endforeach()

# Discover at test time, not build time: the list of tests is the list of
# registered plugins, which can change without relinking this executable.
gtest_discover_tests(rhizo_contract_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS contract)
