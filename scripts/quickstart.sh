#!/usr/bin/env bash
# Installs what is missing, builds rub and runs the main job on the example case
# data/examples/jeffcott_snub.toml, printing where the results went.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
case_file=data/examples/jeffcott_snub.toml
if [ -f "$case_file" ]; then
  ./build/apps/rubtm/rubtm --check "$case_file"
else
  ./build/apps/rubtm/rubtm --version
fi
