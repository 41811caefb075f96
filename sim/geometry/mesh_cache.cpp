#include "sim/geometry/mesh_cache.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

namespace rowsim::geometry {
namespace fs = std::filesystem;
namespace {

// An entry's first bytes: what wrote it, and the layout's version.
constexpr char kMagic[] = "rowsim mesh import cache 1\n";
constexpr std::size_t kMagicBytes = sizeof kMagic - 1;

// FNV-1a, 64 bits: names an entry and checks it is whole. A collision or a
// torn entry costs only a miss: an entry answers only the bytes it holds.
std::uint64_t fnv1a(const char* data, std::size_t size,
                    std::uint64_t hash = 14695981039346656037u) {
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211u;
  }
  return hash;
}

void appendSized(std::string& out, const std::string& part) {
  const std::uint64_t size = part.size();
  out.append(reinterpret_cast<const char*>(&size), sizeof size);
  out += part;
}

// Reads a size and that many bytes at `at`, moving it on; false past the end.
bool readSized(const std::string& in, std::size_t& at, std::string& part) {
  std::uint64_t size = 0;
  if (in.size() - at < sizeof size) return false;
  std::memcpy(&size, in.data() + at, sizeof size);
  at += sizeof size;
  if (in.size() - at < size) return false;
  part.assign(in, at, size);
  at += size;
  return true;
}

bool writtenByRowsim(const fs::path& entry) {
  std::ifstream in(entry, std::ios::binary);
  char head[kMagicBytes] = {};
  in.read(head, kMagicBytes);
  return in.gcount() == static_cast<std::streamsize>(kMagicBytes) &&
         std::memcmp(head, kMagic, kMagicBytes) == 0;
}

}  // namespace

std::optional<std::string> readFileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return std::nullopt;
  return bytes;
}

std::optional<fs::path> meshCacheFolder() {
  if (const char* dir = std::getenv("ROWSIM_CACHE_DIR")) {
    if (*dir == '\0') return std::nullopt;
    return fs::path(dir) / "meshes";
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg == '/') {
    return fs::path(xdg) / "rowsim" / "meshes";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/') {
    return fs::path(home) / ".cache" / "rowsim" / "meshes";
  }
  return std::nullopt;
}

MeshCache::MeshCache(fs::path folder, std::string importer)
    : folder_(std::move(folder)), importer_(std::move(importer)) {}

fs::path MeshCache::entryPath(const std::string& file_bytes) const {
  const std::uint64_t key =
      fnv1a(file_bytes.data(), file_bytes.size(), fnv1a(importer_.data(), importer_.size()));
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.mesh", static_cast<unsigned long long>(key));
  return folder_ / name;
}

std::optional<std::string> MeshCache::find(const std::string& file_bytes) const {
  const std::optional<std::string> entry = readFileBytes(entryPath(file_bytes));
  if (!entry || entry->size() < kMagicBytes + sizeof(std::uint64_t) ||
      entry->compare(0, kMagicBytes, kMagic) != 0) {
    return std::nullopt;
  }
  const std::size_t body = entry->size() - sizeof(std::uint64_t);
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, entry->data() + body, sizeof checksum);
  if (checksum != fnv1a(entry->data(), body)) return std::nullopt;
  std::size_t at = kMagicBytes;
  std::string importer, bytes, answer;
  if (!readSized(*entry, at, importer) || !readSized(*entry, at, bytes) ||
      !readSized(*entry, at, answer) || at != body) {
    return std::nullopt;
  }
  if (importer != importer_ || bytes != file_bytes) return std::nullopt;
  return answer;
}

void MeshCache::store(const std::string& file_bytes, const std::string& answer) const {
  const fs::path entry = entryPath(file_bytes);
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) return;
  if (fs::exists(entry, ec) && !writtenByRowsim(entry)) return;
  std::string out(kMagic, kMagicBytes);
  appendSized(out, importer_);
  appendSized(out, file_bytes);
  appendSized(out, answer);
  const std::uint64_t checksum = fnv1a(out.data(), out.size());
  out.append(reinterpret_cast<const char*>(&checksum), sizeof checksum);
  // Unique to this process: two cases storing the same entry at once each
  // rename a whole file of their own into place. Made only if it does not
  // exist ("x"), so no file of that name is ever written over.
  const fs::path partial =
      entry.string() + "." + std::to_string(static_cast<long>(::getpid())) + ".partial";
  std::FILE* file = std::fopen(partial.c_str(), "wbx");
  if (file == nullptr) return;
  const bool written = std::fwrite(out.data(), 1, out.size(), file) == out.size();
  if (std::fclose(file) != 0 || !written) {
    fs::remove(partial, ec);
    return;
  }
  fs::rename(partial, entry, ec);
  if (ec) fs::remove(partial, ec);
}

}  // namespace rowsim::geometry
