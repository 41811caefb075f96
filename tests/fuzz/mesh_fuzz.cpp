// Fuzz target: the mesh loader (sim/geometry loadTriangleMesh, assimp). The
// input's first byte picks the file name's extension, which is what assimp
// chooses its importer by; the rest is the file. The only acceptable failure
// is an InputError; a mesh that loads has triangles whose indices name its
// vertices, all finite.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/geometry/triangle_mesh.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

// The formats the loader's comment names, OFF, and Collada, whose up-axis
// the loader treats specially.
constexpr const char* kExtensions[] = {".obj", ".stl", ".ply", ".gltf", ".glb", ".off", ".dae"};
constexpr std::size_t kExtensionCount = sizeof kExtensions / sizeof kExtensions[0];

// Inputs that make assimp loop are stopped here, well before libFuzzer's own
// timeout; every well-formed input in the corpus imports in milliseconds.
constexpr std::chrono::milliseconds kImportLimit{2000};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::filesystem::path file =
      rowsim::fuzz::scratchFolder() /
      (std::string("fuzzed") + kExtensions[data[0] % kExtensionCount]);
  rowsim::fuzz::writeFile(file, std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  rowsim::geometry::TriangleMesh mesh;
  try {
    mesh = rowsim::geometry::loadTriangleMesh(file, kImportLimit);
  } catch (const rowsim::InputError&) {
    return 0;
  }
  FUZZ_REQUIRE(!mesh.triangles.empty());
  for (const auto& triangle : mesh.triangles) {
    for (const std::uint32_t index : triangle) FUZZ_REQUIRE(index < mesh.vertices_m.size());
  }
  for (const Eigen::Vector3d& vertex : mesh.vertices_m) FUZZ_REQUIRE(vertex.allFinite());
  return 0;
}
