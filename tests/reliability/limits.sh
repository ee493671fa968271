#!/usr/bin/env bash
# Limits: every method of `spaplan solve --help` stops on --time-limit,
# and the search methods on --node-limit and --memory-limit, with the best
# plan so far (written, valid) and the status saying which limit fired.
# Assertions are on exit codes and statuses only, never on elapsed time
# (fuzz/time_limits.sh measures the accuracy, docs/reliability.md).
#   limits.sh SPAPLAN WORKDIR
set -uo pipefail
exe="$1"
work="$2"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0

# Far beyond what any method finishes (see sigint.sh), and a small one
# within enumerate's reach.
"$exe" generate --family chain --vehicles 5 --tasks 30 --seed 1 -o big.json || exit 1
"$exe" generate --family parallel --vehicles 3 --tasks 7 --seed 2 -o small.json || exit 1
methods=$("$exe" solve --help | sed -n 's/.*--method TEXT:{\([^}]*\)}.*/\1/p' | tr ',' ' ')
[ -n "$methods" ] || { echo "cannot read the methods from spaplan solve --help"; exit 1; }

# check NAME "ALLOWED STATUSES" SCENARIO ARGS...: exit 0 with a plan whose
# status is one of ALLOWED, and the plan verifies.
check() {
  local name="$1" allowed="$2" scen="$3"
  shift 3
  local out="$name.json"
  rm -f "$out"
  "$exe" solve "$scen" -o "$out" "$@" > "$name.stdout" 2> "$name.stderr"
  local rc=$?
  if [ $rc -ne 0 ]; then
    echo "FAIL $name: exit $rc (solve $scen $*)"
    head -5 "$name.stderr"
    fail=1
    return
  fi
  local status
  status=$(sed -n 's/^  "status": "\([a-z_]*\)",$/\1/p' "$out")
  if [[ " $allowed " != *" $status "* ]]; then
    echo "FAIL $name: status \"$status\", expected one of: $allowed (solve $scen $*)"
    fail=1
    return
  fi
  if ! "$exe" verify "$scen" "$out" > "$name.verify" 2>&1; then
    echo "FAIL $name: the plan does not verify"
    head -5 "$name.verify"
    fail=1
    return
  fi
  echo "ok   $name: $status"
}

for m in $methods; do
  scen=big.json
  [ "$m" = enumerate ] && scen=small.json
  # A limit of 0 s fires at the first check, on any machine: the status must
  # say so (greedy's single dive is not interrupted by it; enumerate may have
  # found nothing yet, which is exit 2 "no plan", handled below).
  case "$m" in
    greedy) check "$m.time0" "feasible optimal" "$scen" --method "$m" --time-limit 0 ;;
    enumerate)
      "$exe" solve "$scen" --method enumerate --time-limit 0 -o enum0.json > /dev/null 2> enum0.stderr
      rc=$?
      if [ $rc -eq 0 ]; then
        check "$m.time0" "time_limit" "$scen" --method "$m" --time-limit 0
      elif [ $rc -ne 3 ] || ! grep -q "stopped before any feasible" enum0.stderr; then
        echo "FAIL $m.time0: exit $rc"; cat enum0.stderr; fail=1
      fi
      ;;
    *) check "$m.time0" "time_limit" "$scen" --method "$m" --time-limit 0 ;;
  esac
  # One second: too short for the large instance (a method that proves
  # optimality anyway is not wrong, just fast). A method stopped by the
  # limit must say time_limit, not feasible.
  if [ "$m" = greedy ]; then
    check "$m.time1" "feasible optimal" "$scen" --method "$m" --time-limit 1
  elif [ "$m" = lns ]; then
    # lns also ends by itself, when its rounds stagnate: then it is feasible.
    check "$m.time1" "feasible time_limit optimal" "$scen" --method "$m" --time-limit 1
  else
    check "$m.time1" "time_limit optimal" "$scen" --method "$m" --time-limit 1
  fi
done

# The tree search counts nodes and its live memory.
for m in bnb alg1; do
  check "$m.nodes" "node_limit" big.json --method "$m" --node-limit 50
  check "$m.memory" "memory_limit" big.json --method "$m" --memory-limit 0.01
done
# exact chains the tree search and the MILP; the MILP's node limit is Cbc's.
check "exact.memory" "memory_limit" big.json --method exact --memory-limit 0.01
check "milp.nodes" "node_limit time_limit" big.json --method milp --node-limit 0 --time-limit 30

ls -a | grep -q '^\..*\.tmp\.' && { echo "FAIL: temporary files left behind"; fail=1; }
exit $fail
