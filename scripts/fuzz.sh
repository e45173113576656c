#!/usr/bin/env bash
# Fuzzes one parser with libFuzzer (clang; ASan + UBSan), e.g.
#   ./scripts/fuzz.sh mtx 600        # 10 minutes on the Matrix Market reader
# Harnesses: case_toml mtx dmig op4_ascii op4_binary csv point_file checkpoint
# calculix calculix_deck wear
# (fuzz/fuzz_NAME.cpp). Builds build-fuzz/ (-DRUB_FUZZ=ON) for that harness,
# starts from the committed corpus fuzz/corpus/NAME, runs at nice 19 on one core
# (the machine is shared; RUB_FUZZ_NICE=N sets another niceness) and prints
# libFuzzer's final line and statistics: executions, coverage (cov: edges, ft: features), corpus size, peak memory.
# A finding (crash, sanitizer report, timeout > 10 s, > 2 GB) is written to
# build-fuzz/artifacts/NAME-*; replay it with build-fuzz/fuzz/fuzz_NAME FILE.
# Afterwards `./scripts/fuzz.sh NAME merge` folds the new inputs that add
# coverage into fuzz/corpus/NAME (what CI replays, label `fuzz`).
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?usage: scripts/fuzz.sh NAME [SECONDS|merge]}
what=${2:-600}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DRUB_FUZZ=ON -DRUB_BUILD_TESTS=OFF "${launcher[@]}" >/dev/null
nice -n 10 cmake --build build-fuzz -j2 --target "fuzz_$name" >/dev/null
harness=build-fuzz/fuzz/fuzz_$name
work=build-fuzz/corpus/$name
mkdir -p "$work" build-fuzz/artifacts
if [ "$what" = merge ]; then
  tmp=$(mktemp -d)
  "$harness" -merge=1 "$tmp" "fuzz/corpus/$name" "$work" 2>&1 | grep -E "MERGE-OUTER: [0-9]+ new files" || true
  rm -rf "fuzz/corpus/$name" && mkdir -p "fuzz/corpus/$name"
  for f in "$tmp"/*; do cp "$f" "fuzz/corpus/$name/"; done
  rm -rf "$tmp"
  echo "fuzz/corpus/$name: $(ls "fuzz/corpus/$name" | wc -l) inputs"
  exit 0
fi
log=build-fuzz/fuzz_$name.log
set +e
nice -n "${RUB_FUZZ_NICE:-19}" "$harness" "$work" "fuzz/corpus/$name" -max_total_time="$what" -timeout=10 \
     -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$name-" \
     >"$log" 2>&1
status=$?
set -e
grep -E "^#[0-9]+ +(INITED|DONE)|^stat::|ERROR|SUMMARY" "$log" | tail -12
echo "fuzz_$name: exit $status, log $log"
exit $status
