#!/usr/bin/env bash
# Installs what is missing, builds rub and runs the test suite: the unit tests
# (label `unit`) and the fast validation suites (label `validation`). The long
# validation runs (label `long`) are left out; run them with
#   ctest --test-dir build -L long --output-on-failure
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure --no-tests=error -LE "long|performance" -j"$(nproc)"
