#pragma once
// How alike a batch's base paths are (report 5.4, figure 5-15: five wall-following runs with
// "near-identical" paths): the largest symmetric Hausdorff distance between any two trials'
// paths over the floor. Each path is first resampled by arc length, so time spent standing
// still or creeping weighs nothing and long trials cost no more than the course is long.

#include <Eigen/Core>
#include <vector>

namespace herbert::batch {

using FloorPath = std::vector<Eigen::Vector2d>;

/// Points along `path` every `step_m` of arc length, its first and last point included.
FloorPath resampledByArcLength(const FloorPath& path, double step_m);

/// The symmetric Hausdorff distance between two polylines: the farthest any point of either lies
/// from the other (vertices against segments, so equal sampling is not needed). Both non-empty.
double hausdorffDistance_m(const FloorPath& a, const FloorPath& b);

/// The largest Hausdorff distance between any two of `paths` (0 for fewer than two).
double pathSpread_m(const std::vector<FloorPath>& paths);

/// The resampling step the spread is measured at (chosen: 2 cm, a tenth of the narrowest
/// spread worth stating and below the IR rings' 4" resolution of a wall's distance).
inline constexpr double kPathSampleStep_m = 0.02;

}  // namespace herbert::batch
