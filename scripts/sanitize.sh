#!/usr/bin/env bash
# Builds the test suite with clang under AddressSanitizer and UndefinedBehaviorSanitizer into
# build-asan/ (CMake option HERBERT_SANITIZE; also the libFuzzer targets of tests/fuzz) and
# runs it. Any sanitizer report fails the test it happens in.
#   scripts/sanitize.sh                      the whole suite
#   scripts/sanitize.sh -L 'sim|world'       ctest arguments choose tests (labels as in README.md)
#   HERBERT_SANITIZE_AREAS="sim;fuzz" scripts/sanitize.sh -L sim   build only those test folders
# Packages: clang, libclang-rt-dev and llvm (the symbolizer) from scripts/packages.txt.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"

areas="${HERBERT_SANITIZE_AREAS:-sim;world;cli;controller;sensors;striper;render;colony;fuzz}"
# -O1 with line tables: the speed ASan's authors recommend, and stack traces with lines.
# Warnings are not errors here: the gcc build of scripts/test.sh is the warnings gate, and
# clang's own extra warnings should not stop a sanitizer run.
cmake -S . -B build-asan -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DHERBERT_SANITIZE=ON -DHERBERT_WERROR=OFF \
  -DHERBERT_TEST_AREAS="$areas" >/dev/null
cmake --build build-asan -j "$(nproc)"

# Leaks are errors too (LeakSanitizer), except inside the system libraries of lsan.supp, as is
# initialisation-order dependence between files.
export ASAN_OPTIONS="detect_leaks=1:strict_init_order=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$here/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer || true)"
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" "$@"
