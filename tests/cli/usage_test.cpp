// Usage of `herbert`: help on every subcommand exits 0, any usage mistake exits 2.

#include <gtest/gtest.h>

#include "tests/cli/run_herbert.hpp"

namespace herbert {
namespace {

using test_support::runHerbert;

TEST(Usage, HelpOnEverySubcommandExitsZero) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"run", "--help"}, {"check", "--help"}, {"bench", "--help"}, {"-h"}}) {
    const auto run = runHerbert(args);
    EXPECT_EQ(run.status, 0) << args[0] << ": " << run.err;
    EXPECT_NE(run.out.find("Usage"), std::string::npos) << run.out;
  }
  EXPECT_NE(runHerbert({"run", "--help"}).out.find("--seed"), std::string::npos);
  EXPECT_NE(runHerbert({"check", "--help"}).out.find("'world' key"), std::string::npos);
}

TEST(Usage, MistakesExitTwo) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {},                                                  // no subcommand
           {"frobnicate"},                                      // unknown subcommand
           {"run", "--bogus", "scenarios/smoke.yaml"},          // unknown flag
           {"run"},                                             // no scenario
           {"run", "scenarios/smoke.yaml", "--seed", "seven"},  // not a number
           {"run", "scenarios/smoke.yaml", "--seed", "-1"},     // not a whole number >= 0
           {"check"},                                           // no files
       }) {
    const auto run = runHerbert(args);
    EXPECT_EQ(run.status, 2) << (args.empty() ? "(none)" : args[0]) << " " << run.err;
    EXPECT_FALSE(run.err.empty());
  }
}

}  // namespace
}  // namespace herbert
