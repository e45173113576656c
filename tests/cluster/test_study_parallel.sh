#!/bin/bash
# rubstudy under GNU parallel (issue 14 item 4): a study of 8 short cases (one of
# them failing with bad input) run unsharded, then as 8 shards under
# scripts/cluster/parallel.sh on 2 job slots and merged by `rubstudy collect`:
# the merged study.csv must equal the unsharded one (but for the wall times).
# Then a worker killed by SIGKILL in the middle of the study: collect names the
# missing cases, --resume completes the study, and the result is again the same.
# Usage: test_study_parallel.sh RUBSTUDY EXAMPLES_DIR SCRIPTS_DIR
set -euo pipefail
rubstudy=$1 examples=$2 scripts=$3
command -v parallel >/dev/null || { echo "SKIP: GNU parallel is not installed (scripts/install-deps.sh)"; exit 77; }
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cd "$d"
cat > study.toml <<EOT
case = "$examples/jeffcott_snub.toml"
output = "ref"
set = { timedomain.duration = 0.05, output.fft_channels = [] }
[list]
keys = ["element.2.clearance"]
rows = [[2e-5], [4e-5], [6e-5], [8e-5], [-1.0], [1.2e-4], [1.6e-4], [2e-4]]
[[metric]]
name = "peak_x"
kind = "max"
channel = "disk.x"
[[metric]]
name = "max_force"
kind = "max"
channel = "element.2:normal_force"
[[metric]]
name = "steps"
kind = "summary"
key = "steps"
EOT
strip() { sed 's/,[^,]*$//' "$1"; }   # drop wall_time_s, the last column

"$rubstudy" study.toml -q
[ "$(wc -l < ref/study.csv)" -eq 9 ] || { echo "FAIL: ref/study.csv has $(wc -l < ref/study.csv) lines"; exit 1; }
grep -q '^0005,-1.0,,,,2,bad input,' ref/study.csv || { echo "FAIL: the bad case is not recorded"; cat ref/study.csv; exit 1; }

# The plots of study.csv: one PNG per metric (against the clearance).
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$scripts/studyplot.py" ref >/dev/null
  for m in peak_x max_force steps; do
    [ -s "ref/plots/$m.png" ] || { echo "FAIL: studyplot.py wrote no ref/plots/$m.png"; exit 1; }
  done
fi

RUBSTUDY="$rubstudy" "$scripts/cluster/parallel.sh" study.toml -j 2 -- -o sharded
diff <(strip ref/study.csv) <(strip sharded/study.csv) || { echo "FAIL: sharded != unsharded"; exit 1; }
echo "parallel: 8 shards merged equal the unsharded study"

"$rubstudy" study.toml -q -o killed &
pid=$!
for _ in $(seq 1 600); do
  [ -f killed/cases/0003/study_row.csv ] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
done_before=$(ls killed/cases/*/study_row.csv 2>/dev/null | wc -l)
set +e
"$rubstudy" collect study.toml -q -o killed 2>collect.err
status=$?
set -e
if [ "$done_before" -lt 8 ]; then
  [ "$status" -eq 1 ] && grep -q "cases without results" collect.err ||
    { echo "FAIL: collect after the kill: exit $status"; cat collect.err; exit 1; }
fi
"$rubstudy" study.toml -q --resume -o killed
diff <(strip ref/study.csv) <(strip killed/study.csv) || { echo "FAIL: resumed != unsharded"; exit 1; }
echo "killed after $done_before of 8 cases; --resume completed the study with the same result"
