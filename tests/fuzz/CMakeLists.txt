# libFuzzer targets (issue 14; tests/fuzz/README.md). Built only with
# -DRHIZO_FUZZ=ON and clang; everything else in that build carries ASan,
# UBSan and libFuzzer's coverage instrumentation.
foreach(target fuzz_case_reader fuzz_msh_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE rhizo_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The campaign of the issue's bar: 10^6 inputs per target (hours on 2 cores;
# label heavy, so it runs only when asked: ctest --test-dir build-fuzz -L heavy).
add_test(NAME heavy.fuzz_readers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh ${CMAKE_BINARY_DIR} 1000000)
set_tests_properties(heavy.fuzz_readers PROPERTIES LABELS heavy TIMEOUT 86400)
