# The field output opens as a consistent XDMF/HDF5 pair: a unit test writes a
# two-block mesh with two frames (and again with a contact interface grid),
# then check_xdmf.py (python3 + h5py) reads the XDMF, resolves every dataset it
# references and checks the shapes. A small contact run (contact_block.yaml)
# checks the interface grid as `rhizo run` writes it. check_summary.py checks
# the solver counts of summary.json (plain python3).
# RHIZO_H5PY_PYTHON: tests/CMakeLists.txt.
if(RHIZO_H5PY_PYTHON)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/output_xdmf)
  add_test(NAME output.xdmf_write COMMAND ${CMAKE_COMMAND} -E env RHIZO_OUTPUT_TEST_DIR=${dir}
           $<TARGET_FILE:rhizo_unit_tests> --gtest_filter=FieldWriterTest.TwoBlockMeshFrames)
  set_tests_properties(output.xdmf_write PROPERTIES FIXTURES_SETUP output_xdmf LABELS unit)
  add_test(NAME output.xdmf_check COMMAND ${RHIZO_H5PY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py
           ${dir}/TwoBlockMeshFrames/out/fields.xdmf --frames 2)
  set_tests_properties(output.xdmf_check PROPERTIES FIXTURES_REQUIRED output_xdmf LABELS unit)
  add_test(NAME output.xdmf_interface_write COMMAND ${CMAKE_COMMAND} -E env RHIZO_OUTPUT_TEST_DIR=${dir}
           $<TARGET_FILE:rhizo_unit_tests> --gtest_filter=FieldWriterTest.InterfacePointGrids)
  set_tests_properties(output.xdmf_interface_write PROPERTIES FIXTURES_SETUP output_xdmf_interface LABELS unit)
  add_test(NAME output.xdmf_interface_check COMMAND ${RHIZO_H5PY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py
           ${dir}/InterfacePointGrids/out/fields.xdmf --frames 2 --interfaces 1)
  set_tests_properties(output.xdmf_interface_check PROPERTIES FIXTURES_REQUIRED output_xdmf_interface LABELS unit)

  set(contact_dir ${CMAKE_CURRENT_BINARY_DIR}/output_contact)
  add_test(NAME output.xdmf_contact_run
           COMMAND $<TARGET_FILE:rhizo> run ${CMAKE_CURRENT_SOURCE_DIR}/contact_block.yaml --out ${contact_dir})
  set_tests_properties(output.xdmf_contact_run PROPERTIES FIXTURES_SETUP output_contact LABELS cases)
  add_test(NAME output.xdmf_contact_check COMMAND ${RHIZO_H5PY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py
           ${contact_dir}/fields.xdmf --frames 4 --interfaces 1)
  set_tests_properties(output.xdmf_contact_check PROPERTIES FIXTURES_REQUIRED output_contact LABELS cases)
endif()

# summary.json counts every linear solve under its method. A 3-D run factorises
# in single precision by default (reuse_factors): the first solve of an
# increment's graph is mumps(single)+gmres, later ones reuse the factors; the
# same run with factor_precision: double factorises exactly (mumps).
find_program(RHIZO_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(RHIZO_PYTHON3 NAMES python3)
if(RHIZO_PYTHON3)
  set(summary_dir ${CMAKE_CURRENT_BINARY_DIR}/output_summary)
  set(uniaxial_3d ${PROJECT_SOURCE_DIR}/tests/cases/inputs/uniaxial_3d.yaml)
  add_test(NAME output.summary_single_run COMMAND $<TARGET_FILE:rhizo> run ${uniaxial_3d} --out ${summary_dir}/single)
  set_tests_properties(output.summary_single_run PROPERTIES FIXTURES_SETUP output_summary_single LABELS cases)
  add_test(NAME output.summary_single_check COMMAND ${RHIZO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py
           ${summary_dir}/single/summary.json --method "mumps(single)+gmres" --method "mumps(reused)+gmres")
  set_tests_properties(output.summary_single_check PROPERTIES FIXTURES_REQUIRED output_summary_single LABELS cases)
  add_test(NAME output.summary_double_run COMMAND $<TARGET_FILE:rhizo> run ${uniaxial_3d} --out ${summary_dir}/double
           --set solver.linear.factor_precision=double)
  set_tests_properties(output.summary_double_run PROPERTIES FIXTURES_SETUP output_summary_double LABELS cases)
  add_test(NAME output.summary_double_check COMMAND ${RHIZO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py
           ${summary_dir}/double/summary.json --method mumps)
  set_tests_properties(output.summary_double_check PROPERTIES FIXTURES_REQUIRED output_summary_double LABELS cases)
endif()
