#!/usr/bin/env bash
# Round-trip latency of AgentState between two processes: our comms layer against raw Fast DDS,
# over UDP loopback and shared memory. Runs each pairing ROUNDS times, alternating, and prints
# the median of the per-run p50 and p99 (the machine is shared, so single runs are noisy).
#   tools/bench/latency.sh [ROUNDS] [SAMPLES]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BIN="${SWARM_BUILD_DIR:-$ROOT/build}/bin/swarm_bench_latency"
ROUNDS="${1:-5}"
SAMPLES="${2:-10000}"
out="$(mktemp)"
for transport in udp shm; do
  for ((r = 1; r <= ROUNDS; r++)); do
    for layer in raw comms; do
      "$BIN" --layer "$layer" --transport "$transport" --samples "$SAMPLES" >>"$out"
      printf '.' >&2
    done
  done
done
echo >&2
python3 - "$out" <<'PY'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
print(f"{'transport':9} {'layer':6} {'runs':>4} {'p50 us':>8} {'p99 us':>8}")
med = {}
for t in ("udp", "shm"):
    for layer in ("raw", "comms"):
        rs = [r for r in runs if r["transport"] == t and r["layer"] == layer]
        p50 = statistics.median(r["rtt_p50_us"] for r in rs)
        p99 = statistics.median(r["rtt_p99_us"] for r in rs)
        med[(t, layer)] = p50
        print(f"{t:9} {layer:6} {len(rs):>4} {p50:8.1f} {p99:8.1f}")
for t in ("udp", "shm"):
    print(f"{t}: comms layer adds {100 * (med[(t, 'comms')] / med[(t, 'raw')] - 1):+.1f} % to raw p50")
PY
rm -f "$out"
