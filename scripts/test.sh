#!/usr/bin/env bash
# Sets up (packages and a warnings-as-errors build), then runs the whole test suite.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
HERBERT_WERROR=ON scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
