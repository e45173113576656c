#!/usr/bin/env bash
# Installs what is missing, builds rub, runs the main job (a transient of the
# example case data/examples/jeffcott_snub.toml), draws its figures and prints
# where the results went.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
out=out/jeffcott_snub
./build/apps/rubtm/rubtm data/examples/jeffcott_snub.toml -o "$out"
/usr/bin/python3 scripts/rubplot.py "$out" >/dev/null
echo "quickstart: results (history.csv, fft.csv, summary.json, case.toml) in $(pwd)/$out"
echo "quickstart: figures in $(pwd)/$out/plots"
