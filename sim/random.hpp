#pragma once
// Seeded, named random streams. One trial seed splits into independent streams
// (placements, sensor noise, unit calibration, board phases), so adding draws to one
// stream never shifts another. Nothing here touches a global generator.

#include <cstdint>
#include <random>
#include <string_view>

namespace herbert {

/// splitmix64 finaliser: a well-mixed 64-bit function of its input.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// FNV-1a of a stream name: stable across builds and platforms.
constexpr std::uint64_t nameHash(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return h;
}

using Rng = std::mt19937_64;

/// The stream called `name` of the trial (or unit) seeded with `seed`.
inline Rng stream(std::uint64_t seed, std::string_view name) { return Rng(mix64(seed ^ mix64(nameHash(name)))); }

/// Uniform draw in [lo, hi) that does not depend on the standard library's distribution code.
inline double uniform(Rng& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

}  // namespace herbert
