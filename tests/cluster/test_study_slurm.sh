#!/bin/bash
# The Slurm recipe of rubstudy (issue 14 item 4) on a real single-node Slurm
# (/work/shared/SLURM.md): installs slurm-wlm and munge when missing (as root),
# starts munged, slurmctld and slurmd with every state file in a temporary
# folder, submits scripts/cluster/rubstudy.sbatch as a 4-task job array over a
# study of 8 short cases, waits for it, merges with `rubstudy collect`, and
# checks that study.csv equals the unsharded run (but for the wall times).
# Stops the daemons it started by their pid files. Label `cluster`.
# Usage: test_study_slurm.sh RUBSTUDY EXAMPLES_DIR SCRIPTS_DIR
set -euo pipefail
rubstudy=$1 examples=$2 scripts=$3
[ "$(id -u)" -eq 0 ] || { echo "SKIP: needs root to start slurmctld, slurmd and munged"; exit 77; }
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi
d=$(mktemp -d)
pids=()
cleanup() {
  for f in "$d/slurmd.pid" "$d/slurmctld.pid" "$d/munged.pid"; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 1
  rm -rf "$d"
}
trap cleanup EXIT
mkdir -p "$d/state" "$d/spool" "$d/log" /etc/munge /run/munge /var/log/munge /var/lib/munge
[ -f /etc/munge/munge.key ] || dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null
chmod 400 /etc/munge/munge.key
chown -R munge:munge /etc/munge /run/munge /var/log/munge /var/lib/munge
if ! munge -n >/dev/null 2>&1; then   # no munged answering yet: start ours
  munged --force --pid-file="$d/munged.pid"
fi
h=$(hostname -s)
cat > "$d/slurm.conf" <<EOT
ClusterName=local
SlurmctldHost=$h
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$h CPUs=$(nproc) RealMemory=$(( $(free -m | awk '/Mem:/{print $2}') - 1024 )) State=UNKNOWN
PartitionName=main Nodes=$h Default=YES MaxTime=INFINITE State=UP
EOT
export SLURM_CONF=$d/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 60); do sinfo -h -o %T 2>/dev/null | grep -q idle && break; sleep 0.5; done
sinfo

mkdir -p "$d/work"
cd "$d/work"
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
EOT
"$rubstudy" study.toml -q
start=$(date +%s.%N)
RUBSTUDY="$rubstudy" sbatch --wait --array=1-4 --output="$d/log/task-%a.out" \
  --export=ALL,RUBSTUDY="$rubstudy" "$scripts/cluster/rubstudy.sbatch" "$d/work/study.toml" -o "$d/work/slurm"
end=$(date +%s.%N)
"$rubstudy" collect study.toml -o slurm
strip() { sed 's/,[^,]*$//' "$1"; }
diff <(strip ref/study.csv) <(strip slurm/study.csv) || { echo "FAIL: Slurm array != unsharded"; cat "$d"/log/*; exit 1; }
printf 'slurm: a 4-task array over 8 cases ran in %.1f s; merged study.csv equals the unsharded one\n' \
  "$(echo "$end - $start" | bc)"
