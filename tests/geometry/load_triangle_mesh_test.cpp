#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include "sim/core/input_error.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::geometry {
namespace {

// The OBJ file writes coordinates with 6 decimals [m].
constexpr double kFileRounding_m = 1e-6;

const std::filesystem::path kLeafletFile =
    std::filesystem::path(ROWSIM_MODELS_DIR) / "plants/soybean_leaflet.obj";

std::filesystem::path writeTempFile(const std::string& name, const std::string& content) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(file, std::ios::binary) << content;
  return file;
}

// Expects loadTriangleMesh(file) to throw an InputError whose message names the file.
void expectInputErrorNaming(const std::filesystem::path& file) {
  try {
    loadTriangleMesh(file);
    FAIL() << "no InputError for " << file;
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
}

TEST(LoadTriangleMesh, ReadsTheSoybeanLeafletAsDocumented) {
  const TriangleMesh leaflet = loadTriangleMesh(kLeafletFile);
  // models/plants/README.md: 23 vertices, 28 triangles, none duplicated.
  EXPECT_EQ(leaflet.vertices_m.size(), 23u);
  ASSERT_EQ(leaflet.triangles.size(), 28u);
  const Eigen::AlignedBox3d box = bounds(leaflet);
  EXPECT_NEAR(box.min().x(), 0.0, kFileRounding_m);                    // petiole at the origin ...
  EXPECT_NEAR(box.max().x(), 0.050, kFileRounding_m);                  // ... tip 50 mm along +x
  EXPECT_NEAR(box.max().y() - box.min().y(), 0.030, kFileRounding_m);  // 30 mm wide
  EXPECT_LT(box.max().z() - box.min().z(), 0.005);  // slightly cupped, not a bowl
  for (const auto& t : leaflet.triangles) {
    for (const std::uint32_t index : t) ASSERT_LT(index, leaflet.vertices_m.size());
    const Eigen::Vector3d normal = (leaflet.vertices_m[t[1]] - leaflet.vertices_m[t[0]])
                                       .cross(leaflet.vertices_m[t[2]] - leaflet.vertices_m[t[0]]);
    EXPECT_GT(normal.z(), 0.0) << "every triangle winds counter-clockwise seen from +z";
  }
}

TEST(LoadTriangleMesh, AppliesNodeTransformsAndMergesMeshes) {
  // One triangle instanced twice: under a translated node inside another
  // translated node, and under a third node. Z_UP must not rotate anything.
  const std::filesystem::path file =
      writeTempFile("two_instances.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri">
      <mesh>
        <source id="tri-pos">
          <float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
          <technique_common>
            <accessor source="#tri-pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="outer"><translate>10 0 0</translate>
        <node id="inner"><translate>0 5 0</translate><instance_geometry url="#tri"/></node>
      </node>
      <node id="below"><translate>0 0 -3</translate><instance_geometry url="#tri"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const TriangleMesh mesh = loadTriangleMesh(file);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  ASSERT_EQ(mesh.vertices_m.size(), 6u);
  const Eigen::AlignedBox3d box = bounds(mesh);
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(0, 0, -3)));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(11, 6, 0)));
  EXPECT_TRUE(mesh.vertices_m[mesh.triangles[0][0]].isApprox(Eigen::Vector3d(10, 5, 0)) ||
              mesh.vertices_m[mesh.triangles[1][0]].isApprox(Eigen::Vector3d(10, 5, 0)));
}

TEST(LoadTriangleMesh, TriangulatesPolygons) {
  const std::filesystem::path file =
      writeTempFile("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const TriangleMesh mesh = loadTriangleMesh(file);
  EXPECT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.vertices_m.size(), 4u);
}

TEST(LoadTriangleMesh, MissingFileIsAnInputErrorNamingIt) {
  expectInputErrorNaming(std::filesystem::path(::testing::TempDir()) / "no_such_mesh.obj");
}

TEST(LoadTriangleMesh, DirectoryIsAnInputErrorNamingIt) {
  expectInputErrorNaming(std::filesystem::path(::testing::TempDir()));
}

TEST(LoadTriangleMesh, GarbageIsAnInputErrorNamingIt) {
  expectInputErrorNaming(
      writeTempFile("garbage.obj", std::string("not a mesh\n\x01\x02\xff\xfe garbage\n", 24)));
  expectInputErrorNaming(writeTempFile("garbage.bin", std::string(200, '\x7f')));
}

TEST(LoadTriangleMesh, FileWithoutTrianglesIsAnInputErrorNamingIt) {
  expectInputErrorNaming(writeTempFile("only_a_line.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"));
}

// Found by tests/fuzz (a binary glTF with garbage in its buffer).
TEST(LoadTriangleMesh, NonFiniteVertexIsAnInputErrorNamingIt) {
  expectInputErrorNaming(writeTempFile("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  expectInputErrorNaming(writeTempFile("inf.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
}

// assimp's OFF importer leaves the announced but missing face without
// indices; its triangulation then aborts the process on an assertion unless
// validation runs first (found by tests/fuzz, regressions/mesh/).
TEST(LoadTriangleMesh, OffFileMissingItsAnnouncedFaceIsAnInputErrorNamingIt) {
  expectInputErrorNaming(writeTempFile("face_missing.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n"));
}

// Files that crash or hang assimp 5.2.5 itself (found by fuzz_mesh): the
// import runs in a child process, so each is an InputError naming the file
// within the time limit, and rowsim lives on.
const std::filesystem::path kBrokenMeshes =
    std::filesystem::path(ROWSIM_TESTS_DIR) / "geometry/broken_meshes";

// Long enough for a healthy import of these small files under sanitizers,
// short enough that the hanging ones keep the test quick [ms].
constexpr std::chrono::milliseconds kShortImportLimit{3000};

std::string importErrorOf(const std::filesystem::path& file) {
  try {
    loadTriangleMesh(file, kShortImportLimit);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no InputError";
}

TEST(LoadTriangleMesh, AnImporterCrashIsAnInputError) {
  const std::filesystem::path file = kBrokenMeshes / "collada_float_array_count_0.dae";
  const std::string message = importErrorOf(file);
  EXPECT_EQ(message.rfind(file.string() + ": the mesh importer (assimp) crashed", 0), 0u)
      << message;
}

TEST(LoadTriangleMesh, AnImporterThatNeverReturnsIsStoppedAtTheTimeLimit) {
  for (const char* name : {"collada_vertical_tab_in_p.dae", "ply_header_without_end_header.ply"}) {
    const std::filesystem::path file = kBrokenMeshes / name;
    const auto start = std::chrono::steady_clock::now();
    const std::string message = importErrorOf(file);
    const auto took = std::chrono::steady_clock::now() - start;
    EXPECT_EQ(message.rfind(file.string() + ": the mesh importer (assimp) did not finish", 0), 0u)
        << message;
    // The limit, plus the time to kill and reap the child (well under 1 s).
    EXPECT_LT(took, kShortImportLimit + std::chrono::seconds(1)) << name;
  }
}

TEST(LoadTriangleMesh, AnErrorInsideTheImportStillNamesTheFileOnce) {
  const std::filesystem::path file = writeTempFile("holds_nothing.obj", "# a comment, no faces\n");
  const std::string message = importErrorOf(file);
  EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find(file.string(), 1), std::string::npos) << message;
}

TEST(LoadTriangleMesh, TheTimeLimitGrowsWithTheFileSize) {
  EXPECT_EQ(meshImportTimeLimit(0), std::chrono::seconds(10));
  EXPECT_EQ(meshImportTimeLimit(100u << 20), std::chrono::seconds(110));
}

}  // namespace
}  // namespace rowsim::geometry
