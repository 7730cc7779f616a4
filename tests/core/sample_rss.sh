#!/usr/bin/env bash
# Runs a command and prints its resident set size (VmRSS, kB) every INTERVAL seconds, then the
# peak (VmHWM). For the memory-flatness figure of docs/performance.md:
#   tests/core/sample_rss.sh 0.5 build/bin/mint run configs/prototype_sim.yaml \
#     --set world.params.stop_at_pattern_end=false --duration 6000s --out /tmp/long --quiet
set -euo pipefail
interval=${1:?usage: sample_rss.sh INTERVAL_S COMMAND...}
shift
"$@" > /dev/null &
pid=$!
start=$(date +%s.%N)
hwm=0
while kill -0 "$pid" 2> /dev/null; do
  if status=$(cat "/proc/$pid/status" 2> /dev/null); then
    rss=$(awk '/^VmRSS:/ {print $2}' <<< "$status")
    hwm=$(awk '/^VmHWM:/ {print $2}' <<< "$status")
    printf '%8.2f s  VmRSS %8s kB\n' "$(echo "$(date +%s.%N) - $start" | bc)" "${rss:-?}"
  fi
  sleep "$interval"
done
rc=0
wait "$pid" || rc=$?
echo "peak VmHWM ${hwm} kB (last sample), exit ${rc}"
