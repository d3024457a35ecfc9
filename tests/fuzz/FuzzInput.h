// What both fuzz targets share: the file each input is written to (one per
// process, in the temporary directory) and how a finding is reported (an
// abort, which libFuzzer records with the input).
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace rhizo::fuzz {

/// Writes the input to `name` in this process's scratch folder; returns its path.
inline const std::string& write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  static const std::string path = [&] {
    const auto dir = std::filesystem::temp_directory_path() / ("rhizo_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return (dir / name).string();
  }();
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "FINDING: %s\n", what.c_str());
  std::abort();
}

}  // namespace rhizo::fuzz
