#!/usr/bin/env bash
# Installs what is missing, builds rub and runs the test suite, in two stages:
#  1. the Release build: the unit tests (label `unit`), the fuzz-corpus replays
#     (label `fuzz`) and every validation suite (label `validation`, the `long`
#     variants included);
#  2. an AddressSanitizer + UBSan build (build-asan/, -DRUB_SANITIZE=ON) of the
#     same, run on the unit tests, the fuzz replays and the default validation
#     suites (the `long` variants are left out there to keep CI short).
# The benchmarks (label `performance`) are left out: ctest --test-dir build -L performance -V
# `--no-sanitize` runs stage 1 only.
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=1
[ "${1:-}" = "--no-sanitize" ] && sanitize=0
./scripts/install-deps.sh
jobs=$(nproc)
start=$SECONDS
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure --no-tests=error -LE performance -j"$jobs"
echo "run-tests: stage 1 (Release) took $((SECONDS - start)) s"
[ "$sanitize" = 1 ] || exit 0
start=$SECONDS
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DRUB_SANITIZE=ON
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure --no-tests=error -LE "performance|long" -j"$jobs"
echo "run-tests: stage 2 (ASan + UBSan) took $((SECONDS - start)) s"
