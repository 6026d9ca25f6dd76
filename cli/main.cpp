// herbert: the command line of the Herbert simulator.
//   herbert run SCENARIO [--seed N] [--out DIR]
//   herbert check FILE...
//   herbert wiring [--dot]
//   herbert sense SCENARIO [--seed N] [--at T]
//   herbert sensor-pictures [--out DIR] [--unit-seed N]
//   herbert plot SCENARIO RUN_DIR [--out DIR]
//   herbert bench [SCENARIO] [--seconds S] [--repeats N] [--seed N] [--json FILE]
//   herbert bench [SCENARIO] --throughput [--trials N] [--repeats N] [--json FILE]
//   herbert bench-peer [SCENARIO] [--seconds S] [--repeats N] [--seed N] [--json FILE]   (with MuJoCo)
//   herbert batch SCENARIO [--trials N] [--jobs J] [--out DIR] [--resume] [--min-success P] [--shard i/n]
//   herbert merge OUT.sqlite DB...
//   herbert plot-batch DIR [--out DIR]
//   herbert report DIR... [--csv] [--html OUT]
//   herbert ablate SCENARIO [--trials N] [--jobs J] [--out DIR]
//   herbert soak SCENARIO [--sim-hours H] [--seed N] [--out DIR] [--max-growth-mib M]
// Exit status (exit_status.hpp): 0 ran, 2 bad input or usage, 1 internal error, 3 a batch below
// --min-success or a soak that failed. No exception leaves main.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/ablate_command.hpp"
#include "cli/batch_command.hpp"
#include "cli/bench_command.hpp"
#ifdef HERBERT_HAVE_MUJOCO
#include "cli/bench_peer_command.hpp"
#endif
#include "cli/check_command.hpp"
#include "cli/exit_status.hpp"
#include "cli/merge_command.hpp"
#include "cli/plot_batch_command.hpp"
#include "cli/plot_command.hpp"
#include "cli/report_command.hpp"
#include "cli/run_command.hpp"
#include "cli/soak_command.hpp"
#include "cli/striper_command.hpp"
#include "cli/wiring_command.hpp"
#include "cli/sense_command.hpp"
#include "cli/sensor_pictures_command.hpp"

namespace {

int dispatch(int argc, char** argv) {
  using namespace herbert::cli;
  CLI::App app{"Herbert: a physics simulation of Connell's can-collecting robot (MIT AI-TR 1151, 1989)", "herbert"};
  app.require_subcommand(1);
  // Each subcommand: its options, and the action run once parsing has picked it.
  int status = kExitInternalError;
  RunOptions run_options;
  addRunCommand(app, run_options)->final_callback([&] { status = runScenario(run_options); });
  CheckOptions check_options;
  addCheckCommand(app, check_options)->final_callback([&] { status = checkFiles(check_options); });
  WiringOptions wiring_options;
  addWiringCommand(app, wiring_options)->final_callback([&] { status = printWiring(wiring_options); });
  SenseOptions sense_options;
  addSenseCommand(app, sense_options)->final_callback([&] { status = senseScenario(sense_options); });
  SensorPicturesOptions picture_options;
  addSensorPicturesCommand(app, picture_options)->final_callback([&] { status = drawSensorPictures(picture_options); });
  StriperImageOptions striper_options;
  addStriperImageCommand(app, striper_options)->final_callback([&] { status = striperImage(striper_options); });
  PlotOptions plot_options;
  addPlotCommand(app, plot_options)->final_callback([&] { status = plotRun(plot_options); });
  PlotBatchOptions plot_batch_options;
  addPlotBatchCommand(app, plot_batch_options)->final_callback([&] { status = plotBatchCommand(plot_batch_options); });
  BatchOptions batch_options;
  addBatchCommand(app, batch_options)->final_callback([&] { status = runBatchCommand(batch_options); });
  BatchWorkerOptions worker_options;
  addBatchWorkerCommand(app, worker_options)->final_callback([&] { status = runBatchWorker(worker_options); });
  MergeOptions merge_options;
  addMergeCommand(app, merge_options)->final_callback([&] { status = mergeCommand(merge_options); });
  ReportOptions report_options;
  addReportCommand(app, report_options)->final_callback([&] { status = reportCommand(report_options); });
  AblateOptions ablate_options;
  addAblateCommand(app, ablate_options)->final_callback([&] { status = ablateCommand(ablate_options); });
  SoakOptions soak_options;
  addSoakCommand(app, soak_options)->final_callback([&] { status = soakCommand(soak_options); });
  BenchOptions bench_options;
  addBenchCommand(app, bench_options)->final_callback([&] { status = benchScenario(bench_options); });
#ifdef HERBERT_HAVE_MUJOCO
  BenchPeerOptions peer_options;
  addBenchPeerCommand(app, peer_options)->final_callback([&] { status = benchPeer(peer_options); });
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError too, with status 0; every real usage error becomes 2.
    return app.exit(e) == 0 ? kExitRan : kExitBadInput;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "herbert: internal error: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "herbert: internal error: unknown exception\n";
  }
  return herbert::cli::kExitInternalError;
}
