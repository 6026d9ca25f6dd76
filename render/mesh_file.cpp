#include "render/mesh_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace herbert::render {

std::string meshFileProblem(const std::string& path) {
  namespace fs = std::filesystem;
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (std::find(kMeshExtensions.begin(), kMeshExtensions.end(), extension) == kMeshExtensions.end()) {
    std::string allowed;
    for (std::string_view e : kMeshExtensions) allowed += (allowed.empty() ? "" : ", ") + std::string(e);
    return "the mesh '" + path + "' is not of a format the simulator reads (expected " + allowed + ")";
  }
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return "the mesh '" + path + "' is not a readable file";
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec) return "the mesh '" + path + "' is not a readable file";
  if (bytes > kMaxMeshFileBytes)
    return "the mesh '" + path + "' is " + std::to_string(bytes) + " bytes, more than the " +
           std::to_string(kMaxMeshFileBytes) + " a mesh may have";
  return "";
}

}  // namespace herbert::render
