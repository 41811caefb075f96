// The cache of mesh imports (sim/geometry/mesh_cache.hpp): an entry answers
// only the bytes and the importer it was made for, a damaged or foreign
// entry is a miss, and loadTriangleMesh answered from it gives the mesh
// assimp gives, bit for bit.

#include "sim/geometry/mesh_cache.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include "sim/geometry/triangle_mesh.hpp"
#include "tests/support/temp_folder_test.hpp"

namespace rowsim::geometry {
namespace {

namespace fs = std::filesystem;

const fs::path kLeafletFile = fs::path(ROWSIM_MODELS_DIR) / "plants/soybean_leaflet.obj";

std::string readWhole(const fs::path& file) { return readFileBytes(file).value_or(""); }

void writeWhole(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// Sets ROWSIM_CACHE_DIR for one test and puts it back after.
class CacheFolderTest : public test::TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    if (const char* was = std::getenv("ROWSIM_CACHE_DIR")) saved_ = was;
  }
  void TearDown() override {
    if (saved_) {
      ::setenv("ROWSIM_CACHE_DIR", saved_->c_str(), 1);
    } else {
      ::unsetenv("ROWSIM_CACHE_DIR");
    }
    TempFolderTest::TearDown();
  }
  void useCache(const fs::path& folder) { ::setenv("ROWSIM_CACHE_DIR", folder.c_str(), 1); }

  // The cache's only entry (there must be exactly one).
  fs::path onlyEntry() const {
    std::optional<fs::path> found;
    for (const auto& entry : fs::directory_iterator(dir_ / "cache/meshes")) {
      EXPECT_FALSE(found) << "more than one entry: " << entry.path();
      found = entry.path();
    }
    EXPECT_TRUE(found);
    return found.value_or(fs::path());
  }

 private:
  std::optional<std::string> saved_;
};

bool sameBits(const TriangleMesh& a, const TriangleMesh& b) {
  if (a.vertices_m.size() != b.vertices_m.size() || a.triangles != b.triangles) return false;
  return std::memcmp(a.vertices_m.data(), b.vertices_m.data(),
                     a.vertices_m.size() * sizeof(Eigen::Vector3d)) == 0;
}

TEST_F(CacheFolderTest, AnEntryAnswersOnlyTheBytesAndTheImporterItWasMadeFor) {
  const MeshCache cache(dir_ / "meshes", "importer 1");
  EXPECT_FALSE(cache.find("v 0 0 0\n"));
  cache.store("v 0 0 0\n", "answer");
  EXPECT_EQ(cache.find("v 0 0 0\n"), "answer");
  EXPECT_FALSE(cache.find("v 0 0 1\n"));
  EXPECT_FALSE(MeshCache(dir_ / "meshes", "importer 2").find("v 0 0 0\n"));
  // Stored again, the entry is replaced whole.
  cache.store("v 0 0 0\n", "another answer");
  EXPECT_EQ(cache.find("v 0 0 0\n"), "another answer");
  // Nothing but the entry is left in the folder (no partial file).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "meshes"), fs::directory_iterator()), 1);
}

TEST_F(CacheFolderTest, ADamagedEntryIsAMiss) {
  const MeshCache cache(dir_ / "meshes", "importer");
  const std::string bytes = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  cache.store(bytes, "the answer");
  const fs::path entry = cache.entryPath(bytes);
  const std::string whole = readWhole(entry);
  ASSERT_GT(whole.size(), 40u);
  // One byte flipped anywhere, or the entry cut short, or empty.
  for (const std::size_t at :
       {std::size_t{0}, whole.size() / 2, whole.size() - 12, whole.size() - 1}) {
    std::string damaged = whole;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x20);
    writeWhole(entry, damaged);
    EXPECT_FALSE(cache.find(bytes)) << "byte " << at;
  }
  for (const std::size_t size : {std::size_t{0}, std::size_t{10}, whole.size() - 1}) {
    writeWhole(entry, whole.substr(0, size));
    EXPECT_FALSE(cache.find(bytes)) << size << " bytes";
  }
  writeWhole(entry, whole);
  EXPECT_EQ(cache.find(bytes), "the answer");
}

TEST_F(CacheFolderTest, AFileRowsimDidNotWriteIsLeftAsItIs) {
  const MeshCache cache(dir_ / "meshes", "importer");
  fs::create_directories(dir_ / "meshes");
  const fs::path entry = cache.entryPath("v 0 0 0\n");
  writeWhole(entry, "somebody's notes");
  cache.store("v 0 0 0\n", "answer");
  EXPECT_EQ(readWhole(entry), "somebody's notes");
  EXPECT_FALSE(cache.find("v 0 0 0\n"));
}

TEST_F(CacheFolderTest, AFileNamedLikeAPartialEntryIsNotWrittenOver) {
  const MeshCache cache(dir_ / "meshes", "importer");
  fs::create_directories(dir_ / "meshes");
  const fs::path partial = cache.entryPath("v 0 0 0\n").string() + "." +
                           std::to_string(static_cast<long>(::getpid())) + ".partial";
  writeWhole(partial, "somebody's notes");
  cache.store("v 0 0 0\n", "answer");
  EXPECT_EQ(readWhole(partial), "somebody's notes");
  EXPECT_FALSE(cache.find("v 0 0 0\n"));
}

TEST_F(CacheFolderTest, AFolderThatCannotBeMadeCostsOnlyTheCache) {
  writeWhole(dir_ / "a_file", "x");
  const MeshCache cache(dir_ / "a_file" / "meshes", "importer");
  cache.store("v 0 0 0\n", "answer");  // no throw
  EXPECT_FALSE(cache.find("v 0 0 0\n"));
}

TEST_F(CacheFolderTest, TheFolderComesFromTheEnvironment) {
  useCache(dir_ / "cache");
  EXPECT_EQ(meshCacheFolder(), dir_ / "cache" / "meshes");
  ::setenv("ROWSIM_CACHE_DIR", "", 1);
  EXPECT_FALSE(meshCacheFolder());  // set but empty: no cache
}

TEST_F(CacheFolderTest, AMeshAnsweredFromTheCacheIsTheImportedMeshBitForBit) {
  useCache(dir_ / "cache");
  const TriangleMesh imported = loadTriangleMesh(kLeafletFile);
  const fs::path entry = onlyEntry();
  const TriangleMesh cached = loadTriangleMesh(kLeafletFile);
  EXPECT_TRUE(sameBits(imported, cached));

  // The second load was the entry's: an entry made to answer one triangle
  // (by the importer the first entry names) is what the next load returns.
  const std::string whole = readWhole(entry);
  const std::string magic = "rowsim mesh import cache 1\n";
  ASSERT_EQ(whole.rfind(magic, 0), 0u);
  std::uint64_t importer_size = 0;
  std::memcpy(&importer_size, whole.data() + magic.size(), sizeof importer_size);
  const std::string importer = whole.substr(magic.size() + sizeof importer_size, importer_size);
  EXPECT_NE(importer.find("assimp"), std::string::npos) << importer;
  const std::uint64_t counts[2] = {3, 1};
  const double vertices[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint32_t triangle[3] = {0, 1, 2};
  std::string one_triangle(reinterpret_cast<const char*>(counts), sizeof counts);
  one_triangle.append(reinterpret_cast<const char*>(vertices), sizeof vertices);
  one_triangle.append(reinterpret_cast<const char*>(triangle), sizeof triangle);
  MeshCache(dir_ / "cache/meshes", importer).store(readWhole(kLeafletFile), one_triangle);
  EXPECT_EQ(loadTriangleMesh(kLeafletFile).triangles.size(), 1u);
}

TEST_F(CacheFolderTest, AChangedFileIsImportedAgain) {
  useCache(dir_ / "cache");
  const fs::path file = write("shape.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(loadTriangleMesh(file).triangles.size(), 1u);
  write("shape.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  EXPECT_EQ(loadTriangleMesh(file).triangles.size(), 2u);
  // Each content has its entry; the first answers the first content again.
  write("shape.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(loadTriangleMesh(file).triangles.size(), 1u);
}

TEST_F(CacheFolderTest, FormatsWhoseGeometryMayLieInOtherFilesAreNotCached) {
  useCache(dir_ / "cache");
  const fs::path file = write("triangle.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <library_geometries>
    <geometry id="tri"><mesh>
      <source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
        <technique_common><accessor source="#pa" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s"><node><instance_geometry url="#tri"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)");
  EXPECT_EQ(loadTriangleMesh(file).triangles.size(), 1u);
  EXPECT_FALSE(fs::exists(dir_ / "cache/meshes"));
}

}  // namespace
}  // namespace rowsim::geometry
