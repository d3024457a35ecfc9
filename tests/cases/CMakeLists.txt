# Case tests: whole runs (read_case -> Problem -> Solver -> output) checked
# against closed forms and published numbers, in process. Long ones carry the
# `heavy` label and stay out of the default run.
file(GLOB RHIZO_CASE_TEST_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(rhizo_case_tests ${RHIZO_CASE_TEST_SOURCES})
target_link_libraries(rhizo_case_tests PRIVATE rhizo_core GTest::gtest)
target_compile_definitions(rhizo_case_tests PRIVATE
  RHIZO_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
  RHIZO_CASE_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/inputs"
  RHIZO_CASE_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
gtest_discover_tests(rhizo_case_tests PROPERTIES LABELS cases DISCOVERY_TIMEOUT 60
                     TEST_FILTER "-*Heavy*")
gtest_discover_tests(rhizo_case_tests TEST_PREFIX "heavy." PROPERTIES LABELS heavy DISCOVERY_TIMEOUT 60
                     TEST_FILTER "*Heavy*")

# Serial and 2-rank runs of the same case give the same history (design §2).
find_package(Python3 COMPONENTS Interpreter)
if(MPIEXEC_EXECUTABLE AND Python3_FOUND)
  add_test(NAME mpi.serial_equals_parallel
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_parallel.py
                   ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:rhizo> ${CMAKE_CURRENT_SOURCE_DIR}/inputs/parallel_block.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/parallel)
  set_tests_properties(mpi.serial_equals_parallel PROPERTIES LABELS "mpi;cases" TIMEOUT 300)
endif()

# rhizo study: a reduced pull-out scheme study (four variants, one forced to
# fail) through the command; study.csv rows, statuses and error bounds.
if(Python3_FOUND)
  add_test(NAME cases.study_pullout_schemes_reduced
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study/check_study.py $<TARGET_FILE:rhizo>
                   ${CMAKE_CURRENT_SOURCE_DIR}/study/pullout_schemes_reduced.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/study_pullout_schemes_reduced)
  set_tests_properties(cases.study_pullout_schemes_reduced PROPERTIES LABELS cases TIMEOUT 120)
endif()

# Reproducible runs (issue 14): two runs of the 3-D n = 4 pull-out (MUMPS
# with reused factors, the renewal rule deciding when to refactorise) give
# the same history.csv apart from the wall times.
if(Python3_FOUND)
  add_test(NAME cases.pullout_3d_reproducible
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reproducible.py $<TARGET_FILE:rhizo>
                   ${PROJECT_SOURCE_DIR}/cases/pullout_3d/pullout_3d.yaml ${CMAKE_CURRENT_BINARY_DIR}/reproducible)
  set_tests_properties(cases.pullout_3d_reproducible PROPERTIES LABELS cases TIMEOUT 300)
endif()
