// libFuzzer target (issue 14): YAML text -> the verdict of `rhizo check`.
//
// Each input is written to a case file and read by read_case, as `rhizo
// check` reads it. Bad input must come back as an InputError whose every
// message has a position (file:line:col) or names a file of its own (a mesh,
// an RSML file); anything else is a finding, reported by aborting: another
// exception (what `rhizo run` would report as an internal error, exit 3), a
// crash or undefined behaviour (ASan, UBSan), a hang (libFuzzer -timeout) or
// runaway memory (-rss_limit_mb).
//
//   tests/fuzz/run_fuzzers.sh BUILD_DIR RUNS   (tests/fuzz/README.md)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "rhizo/input/CaseReader.h"
#include "rhizo/input/Diagnostics.h"

namespace {

const std::string& case_path() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("rhizo_fuzz_case_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return (dir / "case.yaml").string();
  }();
  return path;
}

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "FINDING: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream os(case_path(), std::ios::binary | std::ios::trunc);
    os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  rhizo::CaseOptions options;
  options.output_directory = "/nonexistent/rhizo_fuzz_out";  // check only: nothing is written
  try {
    const rhizo::Model model = rhizo::read_case(case_path(), options);
    (void)model;
  } catch (const rhizo::InputError& e) {
    for (const auto& d : e.diagnostics().errors())
      if (d.where.line <= 0 && d.where.file == case_path())
        finding("an input error without a position: " + d.message);
  } catch (const std::exception& e) {
    finding(std::string("an internal error (exit 3): ") + e.what());
  } catch (...) {
    finding("an exception that is not a std::exception");
  }
  return 0;
}
