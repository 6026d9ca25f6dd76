#pragma once
// Which mesh files may reach assimp. Debian's assimp has every one of its ~60 importers built
// in, and its importers have a long record of overflows on crafted files; the project's meshes
// (models/meshes, worlds/meshes) are all Wavefront OBJ, so only OBJ files of a bounded size are
// handed to it. Every reader of a mesh file (sim/world_mesh, render/mesh_load) asks here first.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace herbert::render {

/// File name extensions (lower case) assimp may be asked to read. Adding one means trusting one
/// more of assimp's importers: add a seed for it to tests/data/fuzz/mesh too.
inline constexpr std::array<std::string_view, 1> kMeshExtensions{".obj"};

/// Largest mesh file read, bytes. Herbert's largest mesh is 7 kB and a detailed office object
/// a few MB of OBJ text; 32 MiB keeps a mistaken or hostile file from exhausting memory.
inline constexpr std::uintmax_t kMaxMeshFileBytes = 32u << 20;

/// Why `path` must not be handed to assimp (missing, not a regular file, an extension not in
/// kMeshExtensions, larger than kMaxMeshFileBytes), in words naming the file; "" if it may.
std::string meshFileProblem(const std::string& path);

}  // namespace herbert::render
