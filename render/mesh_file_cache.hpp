#pragma once
// What a mesh file parsed to, kept for the life of the process. Every OBJ import costs assimp a
// 16 MB line buffer that it fills before reading (IOStreamBuffer's default cache): about 40 ms
// whenever those pages are fresh, and freed heap that glibc keeps afterwards. A trial reads
// Herbert's eleven mesh files three times (the robot's checks, the world's colliders, the
// striper's scene) and a batch worker builds the same robot and world for every trial.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>

namespace herbert::render {

template <typename Mesh>
class MeshFileCache {
 public:
  /// The mesh `parse(path)` returned for this file as it is now: the same path, size and
  /// modification time as at the parse. A file that cannot be stat'ed is parsed every time, so
  /// the parser reports what is wrong with it; a parse that throws is not kept.
  template <typename Parse>
  const Mesh& get(const std::string& path, Parse&& parse) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const auto time = ec ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(path, ec);
    if (ec) return uncached_ = parse(path);
    const Key key{path, size, static_cast<std::int64_t>(time.time_since_epoch().count())};
    auto found = meshes_.find(key);
    if (found == meshes_.end()) found = meshes_.emplace(key, parse(path)).first;
    return found->second;
  }

 private:
  using Key = std::tuple<std::string, std::uintmax_t, std::int64_t>;
  std::map<Key, Mesh> meshes_;
  Mesh uncached_;
};

}  // namespace herbert::render
