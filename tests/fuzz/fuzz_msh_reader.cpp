// libFuzzer target (issue 14): bytes -> the .msh reader (Gmsh 4.1, ASCII or
// binary; libgmsh is not involved). A bad file must throw MeshError naming
// the file; anything else is a finding, reported by aborting: another
// exception, a crash or undefined behaviour (ASan, UBSan), a hang or runaway
// memory.
#include "rhizo/mesh/Gmsh.h"
#include "FuzzInput.h"

using rhizo::fuzz::finding;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = rhizo::fuzz::write_input("mesh.msh", data, size);
  try {
    const rhizo::Mesh mesh = rhizo::read_gmsh(path);
    (void)mesh;
  } catch (const rhizo::MeshError& e) {
    if (std::string(e.what()).find(path) == std::string::npos)
      finding(std::string("a mesh error that does not name the file: ") + e.what());
  } catch (const std::exception& e) {
    finding(std::string("an internal error (exit 3): ") + e.what());
  } catch (...) {
    finding("an exception that is not a std::exception");
  }
  return 0;
}
