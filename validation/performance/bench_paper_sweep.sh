#!/bin/bash
# The paper's 5 s sweep of the twelve-blade rotor (issue 12): "approximately 270
# revolutions and 3250 potential contacts ... approximately 6 minutes to solve on a
# 2.2GHz single processor PC". rubtm on
#   (a) data/paper/paper_rotor12_sweep.toml: the paper's Fig 12 sweep (rigid casing
#       with a ramp, friction 0.1), 5 s, 340 revolutions (mode 1 at EO 6 of our disk);
#   (b) data/paper/paper_rotor12_liner.toml: the same sweep with the 2 mm liner (720
#       wear cells), the advancing segment and the dynamic blades (lean 0).
# Prints CPU (user + sys) and wall times, steps, CPU per revolution, the machine load
# before and after, the CPU, and the ratio to the paper's 360 s. Never asserts.
# Usage: bench_paper_sweep.sh RUBTM DATA_PAPER_DIR [--quick]  (--quick: 1 s of each sweep)
set -euo pipefail
rubtm=$1 cases=$2 quick=${3:-}
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
extra=()
[ "$quick" = "--quick" ] && extra=(--set timedomain.duration=1.0)
TIMEFORMAT='%R %U %S'
measure() {  # prints "wall cpu" of the command
  local t
  t=$( { time "$@" >/dev/null 2>&1; } 2>&1 )
  awk '{ printf "%.2f %.2f", $1, $2 + $3 }' <<<"$t"
}
json() { sed -n "s/.*\"$2\": \\([0-9.e+-]*\\).*/\\1/p" "$1" | head -1; }
echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(nproc) cores"
printf '%-34s %8s %8s %9s %6s %11s %9s  %s\n' run cpu_s wall_s steps revs cpu_ms/rev vs_paper load_before..after
for name in sweep liner; do
  before=$(cut -d' ' -f1 /proc/loadavg)
  read -r wall cpu <<<"$(measure "$rubtm" "$cases/paper_rotor12_$name.toml" -q -o "$d/$name" "${extra[@]}")"
  after=$(cut -d' ' -f1 /proc/loadavg)
  steps=$(json "$d/$name/summary.json" steps)
  revs=$(tail -n +2 "$d/$name/contacts.csv" | wc -l)
  awk -v n="paper_rotor12_$name" -v c="$cpu" -v w="$wall" -v s="$steps" -v r="$revs" \
      -v b="$before" -v a="$after" \
      'BEGIN { printf "%-34s %8.1f %8.1f %9d %6d %11.1f %8.3fx  %s..%s\n", n, c, w, s, r, 1000 * c / r, c / 360, b, a }'
done
echo "vs_paper: CPU time / the paper's 360 s (2.2 GHz single-processor PC, 270 revolutions)"
