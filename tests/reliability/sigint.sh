#!/usr/bin/env bash
# Ctrl-C: a real SIGINT to a running `spaplan solve -o` of an instance far
# too large to finish. For every method that runs a search (and so can be
# interrupted mid-way) it must stop cleanly: exit 130, "interrupted" status,
# and, when a plan had been found, the plan written to -o and valid; with no
# plan found yet, no file. Nothing here depends on how fast the machine is:
# the wait before the signal only lets the solve get going, and the instance
# cannot be solved in any time a test would wait.
#   sigint.sh SPAPLAN WORKDIR
set -uo pipefail
exe="$1"
work="$2"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0

# Five vehicles, thirty chained tasks: no method proves this optimal.
"$exe" generate --family chain --vehicles 5 --tasks 30 --seed 1 -o big.json || exit 1
# enumerate refuses the instance above; 1.8 million candidate schedules is
# the most it takes, a second or two of work: it is signalled sooner, and
# only reported (not failed) if it finished first.
"$exe" generate --family parallel --vehicles 3 --tasks 8 --seed 1 -o enum.json || exit 1

methods=$("$exe" solve --help | sed -n 's/.*--method TEXT:{\([^}]*\)}.*/\1/p' | tr ',' ' ')
[ -n "$methods" ] || { echo "cannot read the methods from spaplan solve --help"; exit 1; }

# exact runs stages one after another (tree search, column generation, lns,
# MILP, tree search): it is signalled at three moments, so that the signal
# meets more than one of them (a signal that Clp took during the column
# generation's LPs once let it run on through every later stage).
runs=""
for m in $methods; do
  [ "$m" = greedy ] && continue  # one dive: nothing to interrupt
  case "$m" in
    enumerate) runs="$runs $m@0.3" ;;
    exact) runs="$runs $m@2 $m@5 $m@9" ;;
    *) runs="$runs $m@2" ;;
  esac
done

for run in $runs; do
  m="${run%@*}"
  scen=big.json
  [ "$m" = enumerate ] && scen=enum.json
  out="$m.plan.json"
  next_method=0
  wait_s="${run#*@}"
  # A signal that arrives while the scenario is still being read (before
  # the solve installs its handler) kills the process by the default
  # action, which the shell also reports as exit 130, with no output: then
  # try again, waiting twice as long (a slow machine, or the sanitizer
  # build, can take longer than the wait to start).
  for attempt in 1 2 3 4 5; do
  rm -f "$out"
  # Job control on: the solve gets its own process group and the default
  # SIGINT disposition (a non-interactive shell would start it ignoring
  # SIGINT).
  set -m
  # lns ends by itself when its rounds stagnate: an exact budget of rounds it
  # cannot reach keeps it running.
  extra=()
  [ "$m" = lns ] && extra=(--lns-iterations 1000000000)
  "$exe" solve "$scen" --method "$m" "${extra[@]}" -o "$out" > "$m.stdout" 2> "$m.stderr" &
  pid=$!
  set +m
  sleep "$wait_s"
  if ! kill -0 "$pid" 2> /dev/null; then
    wait "$pid"
    rc=$?
    if [ "$m" = enumerate ] && [ $rc -eq 0 ]; then
      echo "skip $m: finished (exit 0) before the signal"
    else
      echo "FAIL $m (signal at ${wait_s} s): the solve ended (exit $rc) before the signal; the instance is meant to be too large:"
      cat "$m.stderr"
      fail=1
    fi
    next_method=1
    break
  fi
  kill -INT "$pid"
  # Hang guard only (not a timing assertion): a solve that ignores SIGINT.
  for _ in $(seq 1 600); do kill -0 "$pid" 2> /dev/null || break; sleep 0.2; done
  if kill -0 "$pid" 2> /dev/null; then
    echo "FAIL $m (signal at ${wait_s} s): still running 120 s after SIGINT"
    kill -KILL "$pid"
    wait "$pid"
    fail=1
    next_method=1
    break
  fi
  wait "$pid"
  rc=$?
  if [ $rc -eq 130 ] && [ ! -f "$out" ] && ! grep -q . "$m.stderr" && [ "$attempt" -lt 5 ]; then
    echo "note $m: killed before the solve started (signal after ${wait_s} s); again, waiting longer"
    wait_s=$(awk -v w="$wait_s" 'BEGIN { print w * 2 }')
    continue
  fi
  break
  done
  [ "$next_method" = 1 ] && continue
  if [ $rc -ne 130 ]; then
    echo "FAIL $m (signal at ${wait_s} s): exit $rc after SIGINT, expected 130"
    cat "$m.stderr"
    fail=1
    continue
  fi
  if [ -f "$out" ]; then
    if ! grep -q '"status": "interrupted"' "$out"; then
      echo "FAIL $m (signal at ${wait_s} s): the written plan does not say status interrupted"
      fail=1
    fi
    if ! "$exe" verify "$scen" "$out" > "$m.verify" 2>&1; then
      echo "FAIL $m (signal at ${wait_s} s): the plan written on SIGINT does not verify:"
      cat "$m.verify"
      fail=1
    fi
    echo "ok   $m (signal at ${wait_s} s): exit 130, incumbent written and valid ($(grep -o '"cost": [0-9.e+]*' "$out" | head -1))"
  else
    if ! grep -q . "$m.stderr"; then
      echo "FAIL $m (signal at ${wait_s} s): exit 130 without a plan and without saying why"
      fail=1
    fi
    echo "ok   $m (signal at ${wait_s} s): exit 130, no incumbent yet: $(head -1 "$m.stderr")"
  fi
  ls -a | grep -q '^\..*\.tmp\.' && { echo "FAIL $m (signal at ${wait_s} s): temporary file left behind"; fail=1; }
done
exit $fail
