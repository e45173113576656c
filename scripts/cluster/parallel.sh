#!/bin/bash
# Runs a study's shards under GNU parallel, then merges them (rubstudy, issue 14).
#
#   scripts/cluster/parallel.sh STUDY.toml [-j JOBS] [-n SHARDS] [-S HOSTS] [-- rubstudy options]
#
# -j JOBS   shards at a time per host (default: the host's cores); the study is cut
#           into 4 x JOBS x hosts shards so that a slow shard does not hold up the end
# -n SHARDS the number of shards instead (each costs one rubstudy start: with many
#           very short cases, -n JOBS keeps that overhead smallest)
# -S HOSTS  GNU parallel's host list (e.g. node1,node2 or 2/node1,: for this host too);
#           the study folder and the rubstudy executable must be at the same paths on
#           every host (a shared file system), and the remote runs start in this folder
# RUBSTUDY names the executable (default: rubstudy on the PATH). Each shard runs with
# --resume, so running the script again after an interruption runs only what is left.
set -euo pipefail
study="" jobs="" hosts="" shards=""
while [ $# -gt 0 ]; do
  case "$1" in
    -j) jobs="$2"; shift 2 ;;
    -S) hosts="$2"; shift 2 ;;
    -n) shards="$2"; shift 2 ;;
    --) shift; break ;;
    *) if [ -z "$study" ]; then study="$1"; shift; else break; fi ;;
  esac
done
[ -n "$study" ] || { echo "usage: $0 STUDY.toml [-j JOBS] [-S HOSTS] [-- rubstudy options]" >&2; exit 2; }
rubstudy="${RUBSTUDY:-rubstudy}"
jobs="${jobs:-$(nproc)}"
nhosts=1
[ -n "$hosts" ] && nhosts=$(tr ',' '\n' <<<"$hosts" | grep -c .)
shards="${shards:-$((4 * jobs * nhosts))}"
args=(--will-cite --jobs "$jobs" --halt never)
[ -n "$hosts" ] && args+=(-S "$hosts" --workdir "$PWD")
parallel "${args[@]}" "$rubstudy" "$study" "$@" --quiet --resume --shard {}/"$shards" ::: $(seq 1 "$shards")
exec "$rubstudy" collect "$study" "$@"
