#!/usr/bin/env bash
# How far the swarm scales on one machine: N agent processes at time scale 1, each N of the
# list in turn, all in a network namespace of their own (so the wire can be counted and nothing
# else is on it) with an observer (the ground station, headless). For each N it reports:
#   - discovery: when the ground station (started first) had heard every agent, in s after the
#     last agent started, and when the slowest agent had matched every peer's state writer (s
#     after its own start);
#   - CPU (% of one core) and RSS (MiB) per agent, mean and max, over the steady window;
#   - state samples the ground station received per second per agent, and deadlines it missed;
#   - packets and bytes per second per agent: on lo (everything between processes of the host)
#     and, with --transport lan, on eth0 (what the host would put on the LAN: multicast).
#
#   tools/bench/scale.sh [--transport udp|shm|lan] [--discovery-server | --static-discovery]
#                        [--state-rate HZ]
#                        [--full-rate-agents K] [--stagger-ms MS] [--start-when-discovered]
#                        [--start-after S] [--window S] [--settle S] [N ...]
# --discovery-server runs swarm_discovery in the namespace and makes every process its client;
# --static-discovery has every process match endpoints from the topic list (no endpoint
# announcements, see docs/topics.md);
# --state-rate sets the scenario's comms.state_rate_hz (default 10); --full-rate-agents its
# comms.full_rate_agents (default 25: above, periods grow as N / 25); --stagger-ms starts the
# agents that far apart (default 0: all at once, the worst case for discovery);
# --start-when-discovered has the agents wait on the ground until the ground station has heard
# every one and starts the mission (as swarm_launch --hosts does), instead of a fixed epoch;
# --start-after S puts that epoch S seconds after the last agent starts (default 3).
# Needs root (ip netns). Not part of CI: each N runs for settle + window seconds.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BIN="${SWARM_BUILD_DIR:-$ROOT/build}/bin"
TRANSPORT=udp
WINDOW=20
SETTLE=15
SIZES=()
DS=0
STATIC=0
STATE_RATE=10
STAGGER_MS=0
FULL_RATE=25
WAIT_START=0
START_AFTER=3
while [ $# -gt 0 ]; do
  case "$1" in
    --transport) TRANSPORT="$2"; shift 2 ;;
    --window) WINDOW="$2"; shift 2 ;;
    --settle) SETTLE="$2"; shift 2 ;;
    --discovery-server) DS=1; shift ;;
    --static-discovery) STATIC=1; shift ;;
    --state-rate) STATE_RATE="$2"; shift 2 ;;
    --stagger-ms) STAGGER_MS="$2"; shift 2 ;;
    --full-rate-agents) FULL_RATE="$2"; shift 2 ;;
    --start-when-discovered) WAIT_START=1; shift ;;
    --start-after) START_AFTER="$2"; shift 2 ;;
    -h|--help) sed -n 2,24p "$0"; exit 0 ;;
    *) SIZES+=("$1"); shift ;;
  esac
done
[ ${#SIZES[@]} -gt 0 ] || SIZES=(10 25 50 100)
[ "$(id -u)" -eq 0 ] || { echo "scale.sh: needs root (a network namespace of its own)" >&2; exit 77; }
for b in swarm_agent swarm_gs; do
  [ -x "$BIN/$b" ] || { echo "scale.sh: $BIN/$b missing: build first (tools/run.sh build)" >&2; exit 2; }
done
NS="swscale-$$"
OUT="$(mktemp -d /tmp/swarm_scale.XXXXXX)"
pids=()
cleanup() {
  for p in "${pids[@]:-}"; do kill -TERM "$p" 2>/dev/null || true; done
  sleep 1
  for p in "${pids[@]:-}"; do kill -KILL "$p" 2>/dev/null || true; done
  ip netns del "$NS" 2>/dev/null || true
}
trap cleanup EXIT
ip netns add "$NS"
ip -n "$NS" link set lo up
# A LAN interface that goes nowhere (a veth pair with both ends in the namespace, the far one
# without an address): what is sent on it is counted there and dropped; multicast is looped
# back to the host's own sockets.
ip -n "$NS" link add eth0 type veth peer name eth1
ip -n "$NS" addr add 10.214.0.1/24 dev eth0
ip -n "$NS" link set eth1 up
ip -n "$NS" link set eth0 up multicast on
ip -n "$NS" route add 224.0.0.0/4 dev eth0
dds=(--domain 7 --transport "$TRANSPORT")
[ "$TRANSPORT" = lan ] && dds+=(--lan-interface 10.214.0.1)
if [ "$DS" = 1 ]; then
  if [ "$TRANSPORT" = lan ]; then ds_at=10.214.0.1:11811; else ds_at=127.0.0.1:11811; fi
  dds+=(--discovery-server "$ds_at")
fi
[ "$STATIC" = 1 ] && dds+=(--static-discovery)

counters() {  # rx_bytes rx_packets of lo, tx_bytes tx_packets of eth0
  ip netns exec "$NS" cat /proc/net/dev | awk '
    $1=="lo:" {lo_b=$2; lo_p=$3} $1=="eth0:" {e_b=$10; e_p=$11}
    END {printf "%.0f %.0f %.0f %.0f\n", lo_b, lo_p, e_b, e_p}'
}
cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat" 2>/dev/null || echo 0; }
rss_kib() { awk '/^VmRSS/ {print $2}' "/proc/$1/status" 2>/dev/null || echo 0; }

results="$OUT/results.jsonl"
for n in "${SIZES[@]}"; do
  run="$OUT/n$n"
  mkdir -p "$run"
  python3 - "$n" "$run/scenario.yaml" "$STATE_RATE" "$FULL_RATE" <<'PY'
import math, sys
n, path, rate, full = int(sys.argv[1]), sys.argv[2], float(sys.argv[3]), int(sys.argv[4])
# A strip of 100 m x 600 m per searcher, the searchers abreast below their strips: every
# agent has its own share to fly (a square of 200 sqrt(N) m left most of 50 agents none).
width, depth = 100 * n, 600
with open(path, "w") as f:
    f.write(f"name: scale_{n}\nseed: 5\ntime_scale: 1\nstrategy: distributed\n")
    f.write(f"area: {{x_min_m: 0, y_min_m: 0, x_max_m: {width}, y_max_m: {depth}}}\n")
    f.write(f"base_enu_m: [{width / 2}, 0]\nsearch_height_m: 50\ncoverage_cell_m: 10\n")
    f.write(f"max_duration_s: 3600\ncomms: {{state_rate_hz: {rate}, full_rate_agents: {full}}}\nsurvivors: []\nagents:\n")
    for i in range(n):
        f.write(f"  - {{id: {i + 1}, role: search, start_enu_m: [{50 + 100 * i}, 5, 0]}}\n")
PY
  pids=()
  if [ "$DS" = 1 ]; then
    ip netns exec "$NS" "$BIN/swarm_discovery" --id 0 --listen "$ds_at" --domain 7 \
      >"$run/discovery.log" 2>&1 &
    pids+=($!)
    sleep 0.5
  fi
  epoch=$(( $(date +%s%N) + START_AFTER * 1000000000 + n * STAGGER_MS * 1000000 ))
  if [ "$WAIT_START" = 1 ]; then
    agent_start=(--wait-start)
    gs_start=(--start-when-discovered)
  else
    agent_start=(--epoch-unix-ns "$epoch")
    gs_start=(--epoch-unix-ns "$epoch")
  fi
  # The ground station first, as an operator's would be: it hears each agent join.
  gs_t0=$(date +%s.%N)
  ip netns exec "$NS" "$BIN/swarm_gs" --scenario "$run/scenario.yaml" --run-dir "$run/gs" \
    --headless --quiet --no-report \
    --until "elapsed>=$((SETTLE + WINDOW + 5 + n * STAGGER_MS / 1000 + 1))" \
    "${gs_start[@]}" "${dds[@]}" >"$run/gs.out" 2>&1 &
  gs=$!
  pids+=("$gs")
  start=$(date +%s.%N)
  for ((i = 1; i <= n; i++)); do
    [ "$STAGGER_MS" -gt 0 ] && sleep "$(awk -v m="$STAGGER_MS" 'BEGIN {print m / 1000}')"
    ip netns exec "$NS" "$BIN/swarm_agent" --id "$i" --scenario "$run/scenario.yaml" \
      "${agent_start[@]}" "${dds[@]}" >"$run/agent_$i.log" 2>&1 &
    pids+=($!)
  done
  agents=("${pids[@]:$((DS + 1))}")
  last_start=$(date +%s.%N)
  sleep "$SETTLE"
  read -r lo_b0 lo_p0 e_b0 e_p0 < <(counters)
  declare -A c0=()
  for p in "${agents[@]}"; do c0[$p]=$(cpu_ticks "$p"); done
  t0=$(date +%s.%N)
  sleep "$WINDOW"
  read -r lo_b1 lo_p1 e_b1 e_p1 < <(counters)
  t1=$(date +%s.%N)
  cpus=()
  rsss=()
  for p in "${agents[@]}"; do
    cpus+=($(( $(cpu_ticks "$p") - ${c0[$p]} )))
    rsss+=("$(rss_kib "$p")")
  done
  wait "$gs" || true
  for p in "${agents[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  # An agent that has not exited 10 s after SIGTERM is killed (and counted).
  ( sleep 10; for p in "${agents[@]}"; do kill -KILL "$p" 2>/dev/null && echo "scale.sh: agent pid $p killed: no exit 10 s after SIGTERM" >&2; done ) &
  reaper=$!
  for p in "${agents[@]}"; do wait "$p" 2>/dev/null || true; done
  kill "$reaper" 2>/dev/null || true
  if [ "$DS" = 1 ]; then kill -TERM "${pids[0]}" 2>/dev/null || true; wait "${pids[0]}" 2>/dev/null || true; fi
  pids=()
  python3 - "$n" "$run" "$start" "$gs_t0" "$last_start" "$t0" "$t1" "$(getconf CLK_TCK)" "$TRANSPORT$([ "$DS" = 1 ] && echo +ds)$([ "$STATIC" = 1 ] && echo +static)@${STATE_RATE}Hz/$FULL_RATE" \
    "$lo_b0" "$lo_p0" "$e_b0" "$e_p0" "$lo_b1" "$lo_p1" "$e_b1" "$e_p1" \
    "${cpus[*]}" "${rsss[*]}" >>"$results" <<'PY'
import glob, json, re, sys
(n, run, start, gs_t0, last_start, t0, t1, hz, transport, lb0, lp0, eb0, ep0, lb1, lp1, eb1, ep1, cpus, rsss) = sys.argv[1:]
n, start, t0, t1, hz = int(n), float(start), float(t0), float(t1), float(hz)
# The ground station's clock starts with it, before the agents: "heard all" counts from the
# last agent's start.
gs_offset = float(last_start) - float(gs_t0)
w = t1 - t0
cpu = [int(c) / hz / w * 100 for c in cpus.split()]
rss = [int(r) / 1024 for r in rsss.split()]
matched = []
for path in glob.glob(f"{run}/agent_*.log"):
    m = re.search(r"peers' state writers matched ([0-9.]+) s after start", open(path).read())
    matched.append(float(m.group(1)) if m else None)
summary = json.load(open(f"{run}/gs/summary.json"))
joined = [e["t_s"] for e in summary.get("member_events", []) if e["event"] == "joined"]
state = summary["readers"]["swarm/state"]
# States the ground station logged in the window, on its clock.
lo_t, hi_t = t0 - float(gs_t0), t1 - float(gs_t0)
# Deadlines missed in the window: each gap between two states of an agent longer than the
# deadline (2 periods, the period scaled above full_rate_agents) misses one per deadline.
rate, full = (float(x) for x in transport.split("@")[1].split("Hz/"))
deadline = 2.0 / rate * max(1.0, n / full)
heard, missed_window, last = 0, 0, {}
for line in open(f"{run}/gs/gs_log.jsonl"):
    if '"swarm/state"' in line:
        r = json.loads(line)
        if r.get("topic") != "swarm/state" or r.get("kind") != "sample":
            continue
        a, t = r["sample"]["agent_id"], r["t_s"]
        if lo_t <= t <= hi_t:
            heard += 1
            gap = t - last.get(a, t)
            if gap > deadline:
                missed_window += int((gap - deadline) // deadline) + 1
        last[a] = t
per = lambda a, b: (int(b) - int(a)) / w / n
print(json.dumps({
    "agents": n, "transport": transport, "window_s": round(w, 1),
    "gs_heard_all_s": round(max(joined) - gs_offset, 2) if len(joined) >= n else None,
    "agents_matched_all_s": round(max(matched), 2) if None not in matched else None,
    "agents_not_matched": sum(m is None for m in matched),
    "cpu_pct_mean": round(sum(cpu) / n, 1), "cpu_pct_max": round(max(cpu), 1),
    "rss_mib_mean": round(sum(rss) / n, 1), "rss_mib_max": round(max(rss), 1),
    "state_rx_per_agent_s": round(heard / w / n, 2),
    "deadline_missed": state["deadline_missed"], "deadline_missed_window": missed_window,
    "lo_pkts_per_agent_s": round(per(lp0, lp1), 1), "lo_kB_per_agent_s": round(per(lb0, lb1) / 1e3, 1),
    "wire_pkts_per_agent_s": round(per(ep0, ep1), 1), "wire_kB_per_agent_s": round(per(eb0, eb1) / 1e3, 1),
}))
PY
  tail -n 1 "$results"
done
python3 - "$results" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
cols = [("transport", "profile"), ("agents", "N"), ("gs_heard_all_s", "gs heard all s"), ("agents_matched_all_s", "all matched s"),
        ("cpu_pct_mean", "cpu %/agent"), ("rss_mib_mean", "RSS MiB"), ("state_rx_per_agent_s", "state Hz"),
        ("deadline_missed", "deadlines missed (run)"), ("deadline_missed_window", "in the window"), ("lo_pkts_per_agent_s", "lo pkt/s/agent"),
        ("wire_pkts_per_agent_s", "wire pkt/s/agent"), ("wire_kB_per_agent_s", "wire kB/s/agent")]
print("| " + " | ".join(c[1] for c in cols) + " |")
print("|" + " --- |" * len(cols))
for r in rows:
    print("| " + " | ".join(str(r.get(c[0])) for c in cols) + " |")
PY
echo "raw results: $results"
