#!/usr/bin/env bash
# The project's entry point on a fresh Debian 12 machine:
#   tools/run.sh mission   install what is missing, build, run the case-study mission
#   tools/run.sh test      install what is missing, build, run the test suite
#   tools/run.sh deps      only install the Debian packages
#   tools/run.sh build     only configure and build (Release, in build/)
#   tools/run.sh campaign  the long fault campaigns (10 000 simulated seeds, 50 real runs; not CI)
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
  libncurses-dev tmux iproute2 nftables openssl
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
    cd "$BUILD"
    ctest --output-on-failure -j"$(nproc)" "$@"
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
    sed -n '2,8p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
