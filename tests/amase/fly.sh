#!/usr/bin/env bash
# Plans a UxAS example with spaplan, flies the plan in AMASE (headless,
# faster than real time, for a bounded simulated time) and checks the flight
# against the plan with `spaplan flown-check`. docs/uxas.md.
#
#   fly.sh SPAPLAN AMASE_BUILD MESSAGES_DIR RUNS_DIR WORK [--plan-from file|serve]
#          [--holds release|duration] [--margin S] [--sync-holds] [--tolerance S]
#          [-- SOLVE_OPTIONS...]
#
# AMASE_BUILD is the output folder of build-amase.sh; RUNS_DIR holds the
# example's AMASE scenario (the *.xml that is not a *cfg*). The plan comes
# from `spaplan solve` (--plan-from file, the default) or, with serve, from
# `spaplan serve` connected to AMASE over TCP (SPAPLAN_AMASE_RATE, default
# 20, is the simulation's speed-up then). --sync-holds flies the plan with
# every vehicle of a synchronized start held long enough to be released
# together: `spaplan amase-plan` makes it from the file, `serve --sync-holds
# --holds release` sends it and its releases over the wire. Exit: 0
# the check passed (flown-check), 1 it failed, 77 skipped (no AMASE build, JDK
# or example), 2 bad arguments, other: a step failed.
set -euo pipefail
[ $# -ge 5 ] || { echo "usage: fly.sh SPAPLAN AMASE_BUILD MESSAGES_DIR RUNS_DIR WORK [options] [-- solve options]"; exit 2; }
# Absolute paths: the steps run inside WORK.
abs() { case $1 in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
spaplan=$(abs "$1") build=$(abs "$2") messages=$(abs "$3") runs=$(abs "$4") work=$(abs "$5")
shift 5
plan_from=file holds=release margin=120 sync_holds=0 tolerance=5
solve_args=()
while [ $# -gt 0 ]; do
  case $1 in
    --plan-from) plan_from=$2; shift 2 ;;
    --holds) holds=$2; shift 2 ;;
    --margin) margin=$2; shift 2 ;;
    --sync-holds) sync_holds=1; shift ;;
    --tolerance) tolerance=$2; shift 2 ;;
    --) shift; solve_args=("$@"); break ;;
    *) echo "fly.sh: unknown option $1"; exit 2 ;;
  esac
done
[ -f "$build/classes/SpaplanAmaseRun.class" ] || { echo "skipped: no AMASE build in $build (build-amase.sh)"; exit 77; }
command -v java >/dev/null || { echo "skipped: no java"; exit 77; }
[ -d "$messages" ] || { echo "skipped: no UxAS messages folder $messages"; exit 77; }
scenario=$(find "$runs" -maxdepth 1 -name '*.xml' ! -iname '*cfg*' 2>/dev/null | LC_ALL=C sort | head -1)
[ -n "$scenario" ] || { echo "skipped: no AMASE scenario in $runs"; exit 77; }
mkdir -p "$work"
cd "$work"

# The simulated time to fly: the last completion in plan file $1 plus the margin.
flight_duration() {
  local completion
  completion=$(sed -n 's/^ *"completion": *\([0-9.eE+-]*\).*/\1/p' "$1" | sort -g | tail -1)
  awk -v c="${completion:-0}" -v m="$margin" 'BEGIN { printf "%d", c + m }'
}
# SpaplanAmaseRun (AMASE headless) with the given arguments, killed after
# $1 seconds of wall clock.
amase_run() {
  local limit=$1
  shift
  timeout "$limit" java -Djava.awt.headless=true -Xmx1g -cp "$build/classes:$(cat "$build/classpath.txt")" \
    SpaplanAmaseRun "$@"
}

case $plan_from in
  file)
    "$spaplan" solve "$messages" -q --deterministic -o plan.json --lmcp response.xml "${solve_args[@]}"
    if [ "$sync_holds" = 1 ]; then
      travel_args=()
      for ((i = 0; i < ${#solve_args[@]}; i++)); do
        [ "${solve_args[i]}" = --travel ] && travel_args+=(--travel "${solve_args[i + 1]}")
      done
      mv plan.json solved.json
      "$spaplan" amase-plan "$messages" solved.json -o plan.json --lmcp response.xml "${travel_args[@]}"
    fi
    # Fly until the last planned completion plus a margin.
    duration=$(flight_duration plan.json)
    "$spaplan" amase-scenario "$scenario" response.xml -o scenario.xml --duration "$duration" --holds "$holds"
    # A bounded run: the simulated time is bounded above; this bounds the
    # wall clock too (a flight of this length takes a few seconds).
    amase_run 240 --scenario scenario.xml --output record.xml --duration "$duration" --work . >amase.log 2>&1 ||
      { cat amase.log; echo "error: AMASE failed or ran over 240 s"; exit 3; }
    tail -1 amase.log
    ;;
  serve)
    # The live link: SpaplanAmaseRun opens AMASE's TcpServer on a free port
    # (--port 0, written to ./port) and runs at RATE x real time; spaplan
    # serve connects to it as UxAS's LmcpObjectNetworkTcpBridge would, hears
    # the vehicles from AMASE and the tasks and request from the messages
    # folder, and sends its AutomationResponse over the wire. The flight's
    # length comes from the same plan made offline.
    "$spaplan" serve --help >/dev/null 2>&1 || { echo "skipped: this spaplan has no serve command"; exit 77; }
    "$spaplan" solve "$messages" -q --deterministic -o offline.json "${solve_args[@]}"
    # Without --sync-holds AMASE counts the holds (in seconds); with it,
    # serve holds the synchronized starts and releases every hold itself.
    serve_holds=(--holds seconds)
    if [ "$sync_holds" = 1 ]; then
      travel_args=()
      for ((i = 0; i < ${#solve_args[@]}; i++)); do
        [ "${solve_args[i]}" = --travel ] && travel_args+=(--travel "${solve_args[i + 1]}")
      done
      # The held plan is later: the flight's length comes from it.
      "$spaplan" amase-plan "$messages" offline.json -o offline-held.json "${travel_args[@]}"
      mv offline-held.json offline.json
      serve_holds=(--holds release --sync-holds)
    fi
    duration=$(flight_duration offline.json)
    rm -f port record.xml
    amase_run 300 --scenario "$scenario" --output record.xml --duration "$duration" --work . --port 0 \
      --rate "${SPAPLAN_AMASE_RATE:-20}" >amase.log 2>&1 &
    amase=$!
    for _ in $(seq 1 300); do [ -s port ] && break; sleep 0.1; done
    [ -s port ] || { kill $amase 2>/dev/null; cat amase.log; echo "error: AMASE opened no port"; exit 3; }
    "$spaplan" serve --host 127.0.0.1 --port "$(cat port)" --messages "$messages" "${serve_holds[@]}" \
      --work-dir serve --time-limit 10 "${solve_args[@]}" >serve.log 2>&1 &
    served=$!
    wait $amase || { kill $served 2>/dev/null; cat amase.log; echo "error: AMASE failed or ran over 300 s"; exit 3; }
    kill $served 2>/dev/null; wait $served 2>/dev/null || true
    tail -1 amase.log
    [ -f serve/request-1/plan.json ] || { cat serve.log; echo "error: serve answered no request"; exit 3; }
    cp serve/request-1/plan.json plan.json
    ;;
  *) echo "fly.sh: --plan-from expects file or serve"; exit 2 ;;
esac

# The check binds the plan with the travel model it was made with.
check_args=()
for ((i = 0; i < ${#solve_args[@]}; i++)); do
  [ "${solve_args[i]}" = --travel ] && check_args+=(--travel "${solve_args[i + 1]}")
done
"$spaplan" flown-check "$messages" plan.json record.xml --svg flown.svg --tolerance "$tolerance" "${check_args[@]}"
