#include "batch/path_spread.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace herbert::batch {
namespace {

double pointToSegment_m(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double pointToPolyline_m(const Eigen::Vector2d& p, const FloorPath& line) {
  if (line.size() == 1) return (p - line.front()).norm();
  double best = INFINITY;
  for (std::size_t i = 1; i < line.size(); ++i) best = std::min(best, pointToSegment_m(p, line[i - 1], line[i]));
  return best;
}

/// The farthest a vertex of `from` lies from the polyline `to`.
double directed_m(const FloorPath& from, const FloorPath& to) {
  double worst = 0.0;
  for (const auto& p : from) worst = std::max(worst, pointToPolyline_m(p, to));
  return worst;
}

}  // namespace

FloorPath resampledByArcLength(const FloorPath& path, double step_m) {
  if (path.empty()) return {};
  FloorPath out = {path.front()};
  double carried_m = 0.0;  // arc length since the last point kept
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1], b = path[i];
    const double length_m = (b - a).norm();
    double at_m = step_m - carried_m;  // where along this segment the next point falls
    while (at_m <= length_m) {
      out.push_back(a + (b - a) * (at_m / length_m));
      at_m += step_m;
    }
    carried_m = length_m - (at_m - step_m);
  }
  if ((out.back() - path.back()).norm() > 0.0) out.push_back(path.back());
  return out;
}

double hausdorffDistance_m(const FloorPath& a, const FloorPath& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("hausdorffDistance_m: an empty path");
  return std::max(directed_m(a, b), directed_m(b, a));
}

double pathSpread_m(const std::vector<FloorPath>& paths) {
  double spread = 0.0;
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j) spread = std::max(spread, hausdorffDistance_m(paths[i], paths[j]));
  return spread;
}

}  // namespace herbert::batch
