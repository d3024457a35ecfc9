// libFuzzer target (issue 14): bytes -> the .msh reader (Gmsh 4.1, ASCII or
// binary; libgmsh is not involved). A bad file must throw MeshError naming
// the file; anything else is a finding, reported by aborting: another
// exception, a crash or undefined behaviour (ASan, UBSan), a hang or runaway
// memory.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "rhizo/mesh/Gmsh.h"

namespace {

const std::string& msh_path() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("rhizo_fuzz_msh_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return (dir / "mesh.msh").string();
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
    std::ofstream os(msh_path(), std::ios::binary | std::ios::trunc);
    os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const rhizo::Mesh mesh = rhizo::read_gmsh(msh_path());
    (void)mesh;
  } catch (const rhizo::MeshError& e) {
    if (std::string(e.what()).find(msh_path()) == std::string::npos)
      finding(std::string("a mesh error that does not name the file: ") + e.what());
  } catch (const std::exception& e) {
    finding(std::string("an internal error (exit 3): ") + e.what());
  } catch (...) {
    finding("an exception that is not a std::exception");
  }
  return 0;
}
