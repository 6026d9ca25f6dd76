// striper_bench: the cost of one light-striper sweep and the simulator's real-time factor with
// the striper on and off (shared/design.md: speed is measured, not asserted). Not a test.
//   striper_bench [simulated seconds, default 11]
// Scenes: Herbert before a can on a bench, standing still, turning in place, and driving (backward,
// away from the bench, so the scene stays in view). The views are rendered again only when
// something moves relative to the camera, at most once per StriperDef::views_interval_deflections.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "striper_rig.hpp"

namespace {

using namespace herbert;
using Clock = std::chrono::steady_clock;

/// CPU seconds of the whole process, llvmpipe's raster threads included: on a machine shared
/// with other jobs the wall clock counts their time too, this does not (their cache and core
/// sharing still slow it: it varied by a third between runs on 2 cores shared by 4 builds;
/// valgrind --tool=callgrind's instruction counts are the repeatable measure).
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Run {
  double wall_s = 0;
  double striper_s = 0;      ///< all deflections
  double striper_cpu_s = 0;  ///< the same in CPU time
  double cpu_s = 0;          ///< the whole run in CPU time
  double scan_only_s = 0;    ///< deflections that reused the last views
  long scan_only = 0;
  long sweeps = 0;
  long renders = 0;
  double construction_s = 0;  ///< making the LightStriper (context, shaders, meshes)
};

Run run(const world::WorldDef& w, double seconds, bool striper_on, body::BaseDrive translate, body::BaseDrive rotate) {
  test::Rig rig(w);
  std::unique_ptr<sensors::LightStriper> striper;
  Run out;
  if (striper_on) {
    const auto t0 = Clock::now();
    striper = std::make_unique<sensors::LightStriper>(*rig.sim, test::herbertUrdf());
    striper->openContext();
    out.construction_s = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  vision::LovpChain chain;
  body::ActuatorCommands commands;
  commands.translate = translate;
  commands.rotate = rotate;
  const auto start = Clock::now();
  const double cpu_start = cpuSeconds();
  while (rig.sim->time_s() < seconds) {
    if (striper && rig.sim->time_s() + 0.5 * rig.sim->step_s() >= striper->nextDeflectionTime()) {
      const long renders = striper->renders();
      const auto t0 = Clock::now();
      const double cpu0 = cpuSeconds();
      if (chain.push(striper->deflect(*rig.sim))) ++out.sweeps;
      const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
      out.striper_s += dt;
      out.striper_cpu_s += cpuSeconds() - cpu0;
      if (striper->renders() == renders) {
        out.scan_only_s += dt;
        ++out.scan_only;
      }
      continue;
    }
    rig.sim->step(commands);
  }
  out.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  out.cpu_s = cpuSeconds() - cpu_start;
  if (striper) out.renders = striper->renders();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 11.0;
  world::WorldDef w = test::striperWorld();
  const Eigen::Vector2d at = test::fromCamera(1.0, 0.0);
  test::addBench(w, "bench", test::fromCamera(1.2, 0.0), 0.0);
  test::addCanOf(w, "can", {at.x(), at.y(), test::kBenchHeight}, test::kAluminium);
  test::addBoxOf(w, "wall", {3.0, 0.0, 1.2}, {0.1, 6.0, 2.4}, test::kWhitePaper);
  struct Motion {
    const char* name;
    body::BaseDrive translate, rotate;
  };
  using body::BaseDrive;
  for (const Motion& m : {Motion{"still", BaseDrive::Hold, BaseDrive::Hold}, Motion{"turning", BaseDrive::Hold, BaseDrive::Increase},
                          Motion{"driving", BaseDrive::Decrease, BaseDrive::Hold}}) {
    const Run off = run(w, seconds, false, m.translate, m.rotate);
    const Run on = run(w, seconds, true, m.translate, m.rotate);
    const double sweeps = static_cast<double>(std::max<long>(on.sweeps, 1));
    const double rendered = static_cast<double>(vision::kDeflections * on.sweeps - on.scan_only);
    std::printf("%-8s %5.1f s simulated: striper off %6.1fx real time (%.1fx per CPU second), on %6.1fx (%.1fx); "
                "%.1f ms per sweep (%.1f ms CPU); "
                "%ld of %ld deflections rendered again (%.2f ms each), the rest %.2f ms each; made in %.0f ms\n",
                m.name, seconds, seconds / off.wall_s, seconds / off.cpu_s, seconds / on.wall_s, seconds / on.cpu_s,
                1000 * on.striper_s / sweeps, 1000 * on.striper_cpu_s / sweeps, on.renders,
                vision::kDeflections * on.sweeps, 1000 * (on.striper_s - on.scan_only_s) / std::max(rendered, 1.0),
                1000 * on.scan_only_s / static_cast<double>(std::max<long>(on.scan_only, 1)), 1000 * on.construction_s);
  }
  return 0;
}
