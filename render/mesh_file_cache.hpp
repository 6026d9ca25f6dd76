#pragma once
// What a mesh file parsed to, kept for the life of the process. Every OBJ import costs assimp a
// 16 MB line buffer that it fills before reading (IOStreamBuffer's default cache): about 40 ms
// whenever those pages are fresh, and freed heap that glibc keeps afterwards. A trial reads
// Herbert's eleven mesh files three times (the robot's checks, the world's colliders, the
// striper's scene) and a batch worker builds the same robot and world for every trial.

#include <fstream>
#include <iterator>
#include <map>
#include <string>

namespace herbert::render {

template <typename Mesh>
class MeshFileCache {
 public:
  /// The mesh `parse(path)` returns for the file's bytes as they are now. One entry per path,
  /// checked against the whole file on every call (a few kilobytes to read, where a size and a
  /// time stamp would miss a rewrite within the clock's tick): a fuzzer rewriting one file keeps
  /// one entry. A file that cannot be read is parsed every time, so the parser reports what is
  /// wrong with it; a parse that throws is not kept.
  template <typename Parse>
  const Mesh& get(const std::string& path, Parse&& parse) {
    std::ifstream in(path, std::ios::binary);
    if (!in.is_open()) return uncached_ = parse(path);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto found = files_.find(path);
    if (found != files_.end() && found->second.bytes == bytes) return found->second.mesh;
    Entry entry{std::move(bytes), parse(path)};
    return files_.insert_or_assign(path, std::move(entry)).first->second.mesh;
  }

 private:
  struct Entry {
    std::string bytes;
    Mesh mesh;
  };
  std::map<std::string, Entry> files_;
  Mesh uncached_;
};

}  // namespace herbert::render
