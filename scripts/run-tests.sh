#!/usr/bin/env bash
# Installs what is missing, builds rub and runs the test suite (what CI runs):
#  1. the Release build (build/): the unit tests (label `unit`), the fuzz-corpus
#     replays (label `fuzz`) and every validation suite (label `validation`, the
#     `long` variants included);
#  2. an AddressSanitizer + UBSan build (build-asan/, -DRUB_SANITIZE=ON, no
#     benchmarks) run on the unit tests, the fuzz replays and the default
#     validation suites, leaving out the `long` variants (they repeat the default
#     ones on finer grids) and the five paper suites labelled `heavy` (minutes
#     each under the sanitizers: 2,034 of the subset's 3,433 s of test time when
#     measured in full on 2026-12-17, 117/117 clean). --no-sanitize (or
#     RUB_SANITIZE_STAGE=0) skips this stage.
# The benchmarks (label `performance`) are left out: ctest --test-dir build -L performance -V
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=${RUB_SANITIZE_STAGE:-1}
for arg in "$@"; do
  case $arg in
    --no-sanitize) sanitize=0 ;;
    --sanitize) sanitize=1 ;;
    *) echo "usage: scripts/run-tests.sh [--sanitize | --no-sanitize]" >&2; exit 2 ;;
  esac
done
./scripts/install-deps.sh
jobs=$(nproc)
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
start=$SECONDS
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure --no-tests=error -LE performance -j"$jobs"
echo "run-tests: stage 1 (Release) took $((SECONDS - start)) s"
[ "$sanitize" = 1 ] || exit 0
start=$SECONDS
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DRUB_SANITIZE=ON -DRUB_BUILD_BENCHMARKS=OFF "${launcher[@]}"
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure --no-tests=error -LE "performance|long|heavy" -j"$jobs"
echo "run-tests: stage 2 (ASan + UBSan) took $((SECONDS - start)) s"
