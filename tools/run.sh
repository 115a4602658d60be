#!/usr/bin/env bash
# The project's entry point on a fresh Debian 12 machine:
#   tools/run.sh mission   install what is missing, build, run the case-study mission
#   tools/run.sh test      install what is missing, build, run the test suite and a fuzz smoke run
#   tools/run.sh deps      only install the Debian packages
#   tools/run.sh build     only configure and build (Release, in build/)
#   tools/run.sh campaign  the long fault campaigns (10 000 simulated seeds, 50 + 50 real runs)
#   tools/run.sh fuzz [S]  the fuzz harnesses, S seconds each (default 300; not CI)
# Extra arguments after "mission" go to swarm_launch (e.g. --transport shm).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${SWARM_BUILD_DIR:-$ROOT/build}"
BUILD_TYPE="${SWARM_BUILD_TYPE:-Release}"

PACKAGES=(
  cmake g++ make pkg-config clang-format
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libceres-dev libpagmo-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libncurses-dev tmux iproute2 nftables openssl clang libclang-rt-14-dev
)

log() { printf '\033[1m[swarmsar]\033[0m %s\n' "$*"; }

deps() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    log "all ${#PACKAGES[@]} Debian packages present"
    return
  fi
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
  log "packages installed"
}

build() {
  log "configuring ($BUILD_TYPE) in $BUILD"
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" ${SWARM_CMAKE_ARGS:-} >/dev/null
  log "building with $(nproc) jobs (log: $BUILD/build.log)"
  if ! cmake --build "$BUILD" -j"$(nproc)" >"$BUILD/build.log" 2>&1; then
    tail -n 60 "$BUILD/build.log"
    log "build failed"
    exit 1
  fi
  log "build done"
}

# The libFuzzer harnesses (tests/fuzz): a clang build of their own in build-fuzz/ (coverage,
# ASan, UBSan), seeded with the scenarios and one valid sample of every topic; each harness
# runs for $1 seconds. A crash leaves its input in build-fuzz/crash-* and fails the run.
fuzz() {
  local secs="${1:-300}"
  local fb="$ROOT/build-fuzz"
  log "fuzz build (clang, libFuzzer, ASan, UBSan) in $fb"
  mkdir -p "$fb"
  if ! CC=clang CXX=clang++ cmake -S "$ROOT" -B "$fb" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DSWARM_FUZZ=ON -DSWARM_BUILD_BENCHMARKS=OFF >"$fb/configure.log" 2>&1 ||
     ! cmake --build "$fb" -j"$(nproc)" --target swarm_fuzz_scenario swarm_fuzz_samples \
      swarm_fuzz_campaign swarm_fuzz_receive swarm_fuzz_seeds >"$fb/build.log" 2>&1; then
    tail -n 60 "$fb/configure.log" "$fb/build.log" 2>/dev/null
    log "fuzz build failed"
    exit 1
  fi
  mkdir -p "$fb/corpus/scenario" "$fb/corpus/samples" "$fb/corpus/campaign" "$fb/corpus/receive"
  cp "$ROOT"/tools/scenarios/*.yaml "$ROOT"/tools/scenarios/ch6/*.yaml "$fb/corpus/scenario/"
  # Test fixtures may share a shipped scenario's name: they go in under a prefix.
  for f in "$ROOT"/tests/data/*.yaml; do cp "$f" "$fb/corpus/scenario/test_$(basename "$f")"; done
  cp "$ROOT"/tools/campaigns/*.yaml "$ROOT"/tests/data/*campaign*.yaml "$fb/corpus/campaign/"
  "$fb/bin/swarm_fuzz_seeds" "$fb/corpus/samples" "$fb/corpus/receive" >/dev/null
  # Inputs that once crashed a harness stay in its corpus (tests/fuzz/regressions/).
  cp "$ROOT"/tests/fuzz/regressions/samples/* "$fb/corpus/samples/"
  cp "$ROOT"/tests/fuzz/regressions/campaign/* "$fb/corpus/campaign/"
  local rc=0
  for h in scenario samples campaign receive; do
    log "fuzzing $h for ${secs} s (corpus $fb/corpus/$h)"
    "$fb/bin/swarm_fuzz_$h" -max_total_time="$secs" -max_len=16384 -timeout=10 \
      -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$fb/crash-$h-" \
      "$fb/corpus/$h" >"$fb/fuzz_$h.log" 2>&1 || rc=1
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$fb/fuzz_$h.log" |
      sed "s/^/    $h: /" || true
    [ "$rc" -eq 0 ] || { tail -n 40 "$fb/fuzz_$h.log"; log "fuzz $h found a crash"; exit 1; }
  done
  log "fuzzing done: no crash"
}

cmd="${1:-}"
shift || true
case "$cmd" in
  deps) deps ;;
  build) deps; build ;;
  test)
    deps
    build
    log "running the test suite"
    # Sanitizer builds only: Fast DDS 2.9 itself deletes a 64-byte statistics object through a
    # 56-byte base (StatisticsReaderImpl / RTPSReader), which ASan reports on every reader
    # deletion; it is upstream, not ours. No effect on ordinary builds.
    export ASAN_OPTIONS="${ASAN_OPTIONS:-new_delete_type_mismatch=0}"
    (cd "$BUILD" && ctest --output-on-failure -j"$(nproc)" "$@")
    # A fuzz smoke run of every harness (the long one: tools/run.sh fuzz).
    fuzz "${SWARM_FUZZ_SECONDS:-20}"
    ;;
  fuzz)
    deps
    fuzz "${1:-300}"
    ;;
  mission)
    deps
    build
    cd "$ROOT"
    log "launching the case-study mission (tools/scenarios/case_study.yaml)"
    "$BUILD/bin/swarm_launch" --scenario tools/scenarios/case_study.yaml "$@"
    ;;
  campaign)
    # The long fault campaigns (not CI): 10 000 seeds of mixed faults in deterministic
    # simulation, 50 real-process runs on loopback, then 50 on a laboratory network of
    # namespaces (partitions, loss; needs root, skipped otherwise); verdicts in runs/faults/.
    deps
    build
    cd "$ROOT"
    stamp="$(date +%Y%m%d-%H%M%S)"
    log "long fault campaign 1/3: tools/campaigns/mixed_small.yaml, 10000 simulated seeds"
    sim_rc=0
    "$BUILD/bin/swarm_faults" sim --campaign tools/campaigns/mixed_small.yaml --seeds 10000 \
      --jobs "$(nproc)" --out "runs/faults/long-sim-$stamp" "$@" || sim_rc=$?
    log "long fault campaign 2/3: tools/campaigns/live_small.yaml, 50 real-process runs"
    live_rc=0
    "$BUILD/bin/swarm_faults" run --campaign tools/campaigns/live_small.yaml --runs 50 \
      --domain 76 --out "runs/faults/long-live-$stamp" || live_rc=$?
    log "long fault campaign 3/3: tools/campaigns/live_netns.yaml, 50 runs, a host per process"
    netns_rc=0
    "$BUILD/bin/swarm_faults" run --campaign tools/campaigns/live_netns.yaml --runs 50 --netns \
      --domain 75 --out "runs/faults/long-netns-$stamp" || netns_rc=$?
    [ "$netns_rc" -eq 77 ] && { log "namespaces not permitted here: part 3 skipped"; netns_rc=0; }
    log "verdicts: runs/faults/long-{sim,live,netns}-$stamp/verdict.json"
    [ "$sim_rc" -eq 0 ] && [ "$live_rc" -eq 0 ] && [ "$netns_rc" -eq 0 ]
    ;;
  *)
    sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
