#!/usr/bin/env bash
# Benchmark of the live view (not a test: timings depend on the machine and its load; the figures
# go into docs/performance.md). Two real-time runs of the prototype in simulation, one after the
# other: without telemetry, and with the dashboard and 4 clients reading its stream (plus the
# PlotJuggler stream to a port nobody reads). Prints the cycle's p50/p99/max and overruns of
# each (summary.json), the samples the live view dropped, and the CPU time of its threads
# (mint-telemetry, mint-live-http and its workers) as a share of one core.
#   tests/core/live_bench.sh [MINT] [SECONDS]
set -euo pipefail
mint=${1:-build/bin/mint}
secs=${2:-60}
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
cfg=$src/configs/prototype_sim.yaml
figures() {
  python3 - "$1" <<'PY'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
c = s["stages_us"]["cycle"]
t = s.get("telemetry", {})
print(f"cycle p50 {c['p50_us']:.1f} us  p99 {c['p99_us']:.1f} us  max {c['max_us']:.1f} us  "
      f"overruns {s['overruns']}  cycles {s['cycles']}  live dropped {t.get('dropped', '-')}  frames {t.get('frames', '-')}")
PY
}
echo "machine: $(nproc) CPUs, load $(cut -d' ' -f1-3 /proc/loadavg)"
"$mint" run "$cfg" --clock realtime --duration "${secs}s" --out "$work/plain" --quiet >/dev/null 2>&1
echo -n "without telemetry:        "; figures "$work/plain"

"$mint" run "$cfg" --clock realtime --duration "${secs}s" --out "$work/live" --quiet \
  --live 127.0.0.1:0 --set live.plotjuggler=127.0.0.1:9 >/dev/null 2>"$work/live.log" &
pid=$!
for _ in $(seq 1 100); do url=$(grep -o 'http://127.0.0.1:[0-9]*/' "$work/live.log" | head -1 || true); [ -n "$url" ] && break; sleep 0.1; done
for i in 1 2 3 4; do curl -s -N "${url}events" >"$work/client$i.txt" 2>/dev/null & done
sleep $((secs - 2))
# CPU time (utime + stime, clock ticks) of the live view's threads so far
ticks=0
for t in /proc/$pid/task/*; do
  name=$(cat "$t/comm" 2>/dev/null || true)
  case "$name" in mint-telemetry | mint-live-http)
    read -r -a f <"$t/stat"; ticks=$((ticks + f[13] + f[14])) ;;
  esac
done
wait $pid || true
echo -n "4 dashboard clients:      "; figures "$work/live"
hz=$(getconf CLK_TCK)
python3 -c "print(f'live view threads: {$ticks/$hz:.2f} s of CPU in {$secs - 2} s = {100*$ticks/$hz/($secs-2):.2f} % of one core')"
for i in 1 2 3 4; do echo "client $i received $(grep -c '^data: ' "$work/client$i.txt") frames"; done

# Third run: the same 4 clients, and hostile traffic the whole time (malformed requests, a 1 MB
# header, path traversal, clients that connect and never read), over bash's /dev/tcp.
"$mint" run "$cfg" --clock realtime --duration "${secs}s" --out "$work/hostile" --quiet \
  --live 127.0.0.1:0 >/dev/null 2>"$work/hostile.log" &
pid=$!
for _ in $(seq 1 100); do url=$(grep -o 'http://127.0.0.1:[0-9]*/' "$work/hostile.log" | head -1 || true); [ -n "$url" ] && break; sleep 0.1; done
port=${url#http://127.0.0.1:}; port=${port%/}
for i in 1 2 3 4; do curl -s -N "${url}events" >/dev/null 2>&1 & done
big=$(head -c 1048576 /dev/zero | tr '\0' b)
(
  n=0
  while kill -0 $pid 2>/dev/null; do
    for junk in $'GET\r\n\r\n' $'GET / HTTP/9.9\r\n\r\n' $'GET /../../etc/passwd HTTP/1.1\r\n\r\n' \
                $'\x16\x03\x01' "GET / HTTP/1.1"$'\r\n'"X: $big"$'\r\n\r\n'; do
      { exec 3<>"/dev/tcp/127.0.0.1/$port" && printf '%s' "$junk" >&3 && exec 3>&-; } 2>/dev/null || true
      n=$((n + 1))
    done
    { exec 4<>"/dev/tcp/127.0.0.1/$port" && printf 'GET /events HTTP/1.1\r\n\r\n' >&4; } 2>/dev/null || true  # never read
    sleep 0.05
  done
  echo "$n" >"$work/hostile.count"
) &
wait $pid || true
sleep 0.5
echo -n "4 clients + hostile HTTP: "; figures "$work/hostile"
echo "hostile requests sent: $(cat "$work/hostile.count" 2>/dev/null || echo '?')"
