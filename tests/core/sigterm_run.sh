#!/usr/bin/env bash
# The test core.sigterm_ends_a_run_like_ctrl_c: `systemctl stop` sends SIGTERM; mint run must end
# as on Ctrl-C: exit 0, stop reason "interrupted", every recorded row in run.csv, summary.json
# written, and (over RSI, against mint-rsi-sim) the controller ends on mint's Stop. Log lines on a
# stderr that is not a terminal carry no colour codes (the journal shows them as they are).
#
#   sigterm_run.sh MINT SOURCE_DIR OUT_DIR [RSI_SIM]
set -u
mint="$1" src="$2" out="$3" sim="${4:-}"
rm -rf "$out"
mkdir -p "$out"
fail() { echo "sigterm_run.sh: $*" >&2; for f in "$out"/*.log; do echo "--- $f" >&2; cat "$f" >&2; done; exit 1; }

# Waits (bounded: 30 s) until FILE exists and holds PATTERN.
wait_for() {
  for _ in $(seq 1 300); do
    grep -q "$2" "$1" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}

# 1. The simulated cell on the real clock: SIGTERM after the first rows are on disk.
"$mint" run "$src/configs/prototype_sim.yaml" --clock realtime --set world.params.stop_at_pattern_end=false \
  --out "$out/sim" > "$out/sim.log" 2> "$out/sim.err.log" &
pid=$!
wait_for "$out/sim/run.csv" "^0\.[1-9]" || { kill -KILL "$pid"; fail "no rows in run.csv after 30 s"; }
kill -TERM "$pid"
wait "$pid"
rc=$?
[[ $rc -eq 0 ]] || fail "mint run exited with $rc after SIGTERM (expected 0)"
python3 - "$out/sim" <<'PY' || fail "run.csv or summary.json incomplete"
import csv, json, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
rows = list(csv.reader(open(f"{d}/run.csv")))
header, body = rows[0], rows[1:]
assert s["stop_reason"] == "interrupted", s["stop_reason"]
assert s["cycles"] > 5, s["cycles"]
assert len(body) == s["cycles"], (len(body), s["cycles"])
assert all(len(r) == len(header) for r in body), "a row is cut"
assert open(f"{d}/run.csv").read().endswith("\n"), "the last row is not complete"
print(f"sim: {s['cycles']} cycles, {len(body)} rows, stop: {s['stop_reason']}")
PY
grep -q "stopped: interrupted" "$out/sim.log" || fail "mint run did not report 'stopped: interrupted'"
if grep -q $'\x1b\[' "$out/sim.err.log" "$out/sim.log"; then fail "colour codes in a log that is not a terminal"; fi

# 2. Over RSI: the controller simulator sees mint's Stop.
if [[ -n "$sim" ]]; then
  port=$((49300 + RANDOM % 500))
  "$mint" run "$src/configs/rsi_loopback.yaml" --out "$out/rsi" --set "robot.params.listen=127.0.0.1:$port" \
    --set robot.params.late_limit=1000000 > "$out/rsi.log" 2>&1 &
  pid=$!
  wait_for "$out/rsi.log" "listening on" || { kill -KILL "$pid"; fail "mint did not listen"; }
  "$sim" --target "127.0.0.1:$port" --period-ms 12 --start-pose 1200 0 0 0 0 0 --late-limit 1000000 \
    --duration 30 --json "$out/controller.json" > /dev/null 2> "$out/controller.log" &
  sim_pid=$!
  wait_for "$out/rsi/run.csv" "^0\.[1-9]" || { kill -KILL "$pid" "$sim_pid"; fail "no RSI rows after 30 s"; }
  kill -TERM "$pid"
  wait "$pid"
  rc=$?
  wait "$sim_pid"
  sim_rc=$?
  [[ $rc -eq 0 ]] || fail "mint run (RSI) exited with $rc after SIGTERM"
  [[ $sim_rc -eq 0 ]] || fail "mint-rsi-sim exited with $sim_rc"
  python3 - "$out" <<'PY' || fail "the controller did not end on mint's Stop"
import json, sys
d = sys.argv[1]
c = json.load(open(f"{d}/controller.json"))
s = json.load(open(f"{d}/rsi/summary.json"))
assert s["stop_reason"] == "interrupted", s["stop_reason"]
assert c["stop_reason"] == "stop", c["stop_reason"]
assert c["stop_replies"] >= 1, c["stop_replies"]
print(f"rsi: mint {s['cycles']} cycles, stop: {s['stop_reason']}; controller {c['cycles']} cycles, "
      f"stop: {c['stop_reason']}, stop replies {c['stop_replies']:.0f}")
PY
fi
echo "sigterm_run.sh: ok"
