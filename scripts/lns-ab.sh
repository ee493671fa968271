#!/usr/bin/env bash
# A/B evaluation of `--method lns` variants on issue 14's grid (docs/results.md,
# "Good plans fast"): the families parallel, chain, sync, mixed x 4, 8
# vehicles x 24, 60 tasks, minmax, on several instance seeds (default 1,2,5:
# 48 instances; seed 5 alone is the 16 of the issue's targets).
#
#   scripts/lns-ab.sh time SPAPLAN OUT.csv SECONDS [SEEDS]
#       `spaplan bench ... --time-limit SECONDS` (the targets themselves; a
#       run under a time limit varies from run to run).
#   scripts/lns-ab.sh rounds SPAPLAN OUT.csv ROUNDS [SEEDS] [LNS_SEED]
#       `spaplan solve --method lns --node-limit ROUNDS` per instance: the
#       same rounds as under a time limit (restarts, settle rule, the
#       acceptance margin shrinking with the budget used) but deterministic,
#       so two variants differ by their algorithm only, not by the machine's
#       load. Same CSV columns as bench.
#   scripts/lns-ab.sh compare A.csv B.csv [C.csv ...]
#       By instance: each run's excess over the best of the runs and over the
#       best known plan (scripts/lns_ab.py has the costs from docs/results.md;
#       for other seeds the best of the runs is the reference), then per
#       run: instances within 2% and 1% of that reference, mean excess, and
#       on how many instances it alone is the cheapest.
#
# Run benchmarks one at a time under `nice -n 10` on a shared machine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage() { sed -n '2,21p' "$0" >&2; exit 2; }
mode=${1:-}
case "$mode" in
  time)
    spaplan=${2:?}; out=${3:?}; secs=${4:?}; seeds=${5:-1,2,5}
    "$spaplan" bench --family parallel,chain,sync,mixed --vehicles 4,8 --tasks 24,60 --seeds "$seeds" \
      --methods lns --objective minmax --time-limit "$secs" --csv "$out" >/dev/null
    ;;
  rounds)
    spaplan=${2:?}; out=${3:?}; rounds=${4:?}; seeds=${5:-1,2,5}; lseed=${6:-1}
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
    echo "instance,family,vehicles,tasks,seed,objectives,method,status,cost,lower_bound,gap,seconds,nodes,message" >"$out"
    for family in parallel chain sync mixed; do
      for v in 4 8; do
        for t in 24 60; do
          for s in ${seeds//,/ }; do
            name="$family-v$v-t$t-s$s"
            "$spaplan" generate --family "$family" --vehicles "$v" --tasks "$t" --seed "$s" -o "$work/$name.json" >/dev/null
            # Exit 0 with a plan, or the node limit's code: the JSON has the plan either way.
            "$spaplan" solve "$work/$name.json" --method lns --objective minmax --node-limit "$rounds" \
              --seed "$lseed" --json >"$work/out.json" 2>/dev/null || true
            python3 "$here/lns_ab.py" row "$work/out.json" "$name" "$family" "$v" "$t" "$s" >>"$out"
          done
        done
      done
    done
    ;;
  compare)
    shift
    [ $# -ge 2 ] || usage
    python3 "$here/lns_ab.py" compare "$@"
    ;;
  *) usage ;;
esac
