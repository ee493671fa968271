#!/usr/bin/env bash
# Tree-search speed and memory against size and node count (issue 12,
# docs/results.md "Tree search: nodes per second and memory"): for each
# generated instance and node limit, `spaplan solve --method bnb
# --node-limit N`, with the nodes it expanded, its CPU time (user + system,
# from /usr/bin/time, so that a loaded machine changes it less than wall
# time) and its peak resident memory. Prints a Markdown table.
#
#   scripts/bnb-speed.sh SPAPLAN WORKDIR [OBJECTIVE]
set -euo pipefail
spaplan=${1:?usage: bnb-speed.sh SPAPLAN WORKDIR [OBJECTIVE]}
work=${2:?usage: bnb-speed.sh SPAPLAN WORKDIR [OBJECTIVE]}
objective=${3:-minmax}
mkdir -p "$work"
echo "| instance | node limit | nodes | CPU s | nodes per CPU s | peak memory (MiB) |"
echo "|---|---:|---:|---:|---:|---:|"
for inst in parallel:2:26 parallel:3:22 parallel:4:18 parallel:8:60 chain:3:30 sync:4:24 mixed:8:60 parallel:16:200; do
  IFS=: read -r family v n <<<"$inst"
  f="$work/$family-v$v-t$n.json"
  [ -f "$f" ] || "$spaplan" generate --family "$family" --vehicles "$v" --tasks "$n" --seed 1 -o "$f" >/dev/null
  for limit in 10000 100000 1000000 4000000; do
    /usr/bin/time -f "%U %S %M" -o "$work/time.txt" "$spaplan" solve "$f" --method bnb --objective "$objective" \
      --node-limit "$limit" --json >"$work/out.json" 2>/dev/null || true
    read -r user sys rss <"$work/time.txt"
    nodes=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['stats'].get('nodes', 0))" "$work/out.json")
    python3 - "$family $v x $n" "$limit" "$nodes" "$user" "$sys" "$rss" <<'EOF'
import sys
name, limit, nodes, user, sys_, rss = sys.argv[1:]
cpu = float(user) + float(sys_)
rate = int(nodes) / cpu if cpu > 0 else float("nan")
print(f"| {name} | {int(limit):,} | {int(nodes):,} | {cpu:.2f} | {rate:,.0f} | {int(rss) / 1024:.1f} |")
EOF
    # Past the node limit the search ended by itself (a proof): larger limits change nothing.
    [ "$nodes" -lt "$limit" ] && break
  done
done
