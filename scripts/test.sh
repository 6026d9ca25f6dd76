#!/usr/bin/env bash
# Sets up (packages and a warnings-as-errors build), then runs the whole test suite.
# Called without arguments (as .ci/run does) it then runs the unit tests of sim, world, cli and
# controller, the fault-injection tests and the bounded fuzz runs again under ASan+UBSan
# (scripts/sanitize.sh, build-asan/).
# With ctest arguments (scripts/test.sh -L sim) it runs only those tests, in build/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
HERBERT_WERROR=ON scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
if [ $# -eq 0 ]; then
  HERBERT_SANITIZE_AREAS="sim;world;cli;controller;faults;fuzz" scripts/sanitize.sh -L '^(sim|world|cli|controller|faults|fuzz)$'
fi
