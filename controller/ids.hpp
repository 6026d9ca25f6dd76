#pragma once
// Opaque ids of the parts of a compiled colony: indices in declaration order (modules, boards,
// levels) or in order of first naming (wires: sensors, then module ports, then node outputs).

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace herbert::controller {

enum class ModuleId : std::uint32_t {};
enum class WireId : std::uint32_t {};
enum class BoardId : std::uint32_t {};
enum class LevelId : std::uint32_t {};

/// The index an id stands for.
template <class Id>
requires std::is_enum_v<Id>
constexpr std::size_t index(Id id) { return static_cast<std::size_t>(id); }

/// The id of index `i`.
template <class Id>
requires std::is_enum_v<Id>
constexpr Id idOf(std::size_t i) { return static_cast<Id>(static_cast<std::underlying_type_t<Id>>(i)); }

}  // namespace herbert::controller
