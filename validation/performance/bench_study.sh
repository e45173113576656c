#!/bin/bash
# rubstudy benchmark (issue 14): 20 short cases of the Jeffcott snub (10 s of
# simulated time each, the clearance varied), run
#   (a) alone: 20 separate `rubtm` processes, one after the other (the reference);
#   (b) by one `rubstudy` process, in-process, one after the other;
#   (c) by scripts/cluster/parallel.sh on 2 job slots (2 shards of 10, then collect).
# Prints wall and CPU (user + sys) times, the study's overhead per case against
# (a), and the parallel efficiency T(b) / (2 T(c)) on 2 cores. Never asserts.
# Usage: bench_study.sh RUBTM RUBSTUDY EXAMPLES_DIR SCRIPTS_DIR
set -euo pipefail
rubtm=$1 rubstudy=$2 examples=$3 scripts=$4
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cd "$d"
values=$(awk 'BEGIN { for (i = 0; i < 20; i++) printf "%s[%.3e]", (i ? ", " : ""), 4e-5 + i * 1e-5 }')
cat > study.toml <<EOT
case = "$examples/jeffcott_snub.toml"
output = "serial"
set = { timedomain.duration = 10.0, output.fft_channels = [] }
[list]
keys = ["element.2.clearance"]
rows = [$values]
[[metric]]
name = "peak_x"
kind = "max"
channel = "disk.x"
EOT
TIMEFORMAT='%R %U %S'
measure() {  # prints "wall cpu" of the command
  local t
  t=$( { time "$@" >/dev/null 2>&1; } 2>&1 )
  awk '{ printf "%.3f %.3f", $1, $2 + $3 }' <<<"$t"
}
alone() {
  local i=0
  for c in $(awk 'BEGIN { for (i = 0; i < 20; i++) printf "%.3e ", 4e-5 + i * 1e-5 }'); do
    i=$((i + 1))
    "$rubtm" "$examples/jeffcott_snub.toml" -q -o "alone/$i" --set timedomain.duration=10.0 \
      --set 'output.fft_channels=[]' --set element.2.clearance="$c"
  done
}
echo "load before: $(uptime | sed 's/.*load/load/')"
read -r a_wall a_cpu <<<"$(measure alone)"
read -r s_wall s_cpu <<<"$(measure "$rubstudy" study.toml -q)"
read -r p_wall p_cpu <<<"$(RUBSTUDY="$rubstudy" measure "$scripts/cluster/parallel.sh" study.toml -j 2 -n 2 -- -o par)"
# a second serial study, to show the spread of wall times on this machine
read -r s2_wall s2_cpu <<<"$(measure "$rubstudy" study.toml -q -o serial2)"
echo "load after: $(uptime | sed 's/.*load/load/')"
cmp <(sed 's/,[^,]*$//' serial/study.csv) <(sed 's/,[^,]*$//' par/study.csv) && echo "parallel study.csv == serial study.csv"
printf '%-40s %10s %10s\n' run wall_s cpu_s
printf '%-40s %10s %10s\n' "(a) 20 x rubtm alone" "$a_wall" "$a_cpu"
printf '%-40s %10s %10s\n' "(b) rubstudy, in-process, serial" "$s_wall" "$s_cpu"
printf '%-40s %10s %10s\n' "(b') the same again" "$s2_wall" "$s2_cpu"
printf '%-40s %10s %10s\n' "(c) parallel.sh -j 2 -n 2 (2 shards)" "$p_wall" "$p_cpu"
awk -v a="$a_wall" -v ac="$a_cpu" -v s="$s_wall" -v sc="$s_cpu" -v p="$p_wall" -v pc="$p_cpu" 'BEGIN {
  printf "overhead per case, rubstudy vs rubtm alone: wall %+.1f ms, cpu %+.1f ms\n", (s - a) / 20 * 1000, (sc - ac) / 20 * 1000
  printf "parallel efficiency on 2 slots: T(b) / (2 T(c)) = %.1f %% (wall; only meaningful on an idle machine)\n", 100 * s / (2 * p)
  printf "CPU efficiency of the parallel run: cpu(b) / cpu(c) = %.1f %%\n", 100 * sc / pc
  printf "cpu cost of parallel.sh (perl, 2 rubstudy starts, collect): %+.2f s over (b)\n", pc - sc
}'
