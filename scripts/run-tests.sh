#!/usr/bin/env bash
# Installs what is missing, builds rub and runs the test suite: the unit tests
# (label `unit`) and every validation suite (label `validation`, the `long`
# variants included: together they take under a minute). The benchmarks (label
# `performance`) are left out: ctest --test-dir build -L performance -V
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure --no-tests=error -LE performance -j"$(nproc)"
