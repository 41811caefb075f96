#pragma once
// Mesh imports kept on disk, so that the next process to load the same mesh
// file (the next run, a study's next case) does not start assimp again: an
// import forks a child and assimp's OBJ reader fills a 16 MiB buffer for
// any file (docs/performance.md), 12-17 ms for a 1 kB mesh.
//
// An entry holds the importer's identity, the mesh file's bytes and the
// import's answer, and is named by a hash of the first two. It answers only
// a file whose bytes equal the ones it holds, byte for byte, read by the
// same importer, and only when its own checksum holds: a stale, truncated
// or colliding entry is a miss, never a wrong mesh. Entries are written
// whole under a temporary name and renamed into place, so a reader (another
// case of the same study) sees an entry whole or not at all; a folder that
// cannot be made or written costs only the cache, never the run.

#include <filesystem>
#include <optional>
#include <string>

namespace rowsim::geometry {

// Where mesh imports are kept: $ROWSIM_CACHE_DIR/meshes, else
// $XDG_CACHE_HOME/rowsim/meshes, else $HOME/.cache/rowsim/meshes. None (no
// cache) where ROWSIM_CACHE_DIR is set but empty, or no folder is named.
std::optional<std::filesystem::path> meshCacheFolder();

// The whole content of `file` (a mesh file, an entry); none where it cannot
// be read.
std::optional<std::string> readFileBytes(const std::filesystem::path& file);

class MeshCache {
 public:
  // importer: what reads the files, with every option that changes its
  // answer (an entry made by another importer is a miss).
  MeshCache(std::filesystem::path folder, std::string importer);

  // The answer kept for a mesh file of these bytes, if any.
  std::optional<std::string> find(const std::string& file_bytes) const;
  // Keeps `answer` for a mesh file of these bytes. An entry of that name
  // that rowsim did not write is left as it is.
  void store(const std::string& file_bytes, const std::string& answer) const;

  // The entry a mesh file of these bytes is kept in.
  std::filesystem::path entryPath(const std::string& file_bytes) const;

 private:
  std::filesystem::path folder_;
  std::string importer_;
};

}  // namespace rowsim::geometry
