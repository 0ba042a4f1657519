#!/usr/bin/env bash
# A crashsweep pool as services in the background (what `crashsweep run` does for one job, kept
# running for many):
#   deploy/pool.sh start [--workers N] [--store PATH]   coordinator + N workers on this machine
#   deploy/pool.sh worker [--slots N]                   one worker more (this or another machine)
#   deploy/pool.sh stop                                 stops what `start`/`worker` started here
# Then: crashsweep submit JOB.toml --wait; crashsweep status; crashsweep query --store PATH.
# Environment: CRASHSWEEP_DOMAIN (default 0) is the pool's DDS domain; without CYCLONEDDS_URI every
# crashsweep program uses the built-in loopback configuration (one machine); for machines on a LAN
# export CYCLONEDDS_URI=file://.../deploy/cyclonedds/lan.xml for the pool and the cli alike.
# Logs and pid files go to ${CRASHSWEEP_POOL_DIR:-./crashsweep-pool}.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# the build tree's bin/, or an install's (CRASHSWEEP_BIN_DIR=/usr/bin)
bin="${CRASHSWEEP_BIN_DIR:-$root/build/release/bin}"
dir="${CRASHSWEEP_POOL_DIR:-$PWD/crashsweep-pool}"
export CRASHSWEEP_DOMAIN="${CRASHSWEEP_DOMAIN:-0}"
mkdir -p "$dir"

program() {
  [ -x "$bin/$1" ] && { echo "$bin/$1"; return; }
  echo "pool.sh: no $1 under $bin (build first: cmake --build build/release)" >&2
  exit 3
}

start_one() {  # name, program, arguments...
  local name="$1"; shift
  "$@" >>"$dir/$name.log" 2>&1 &
  echo $! >>"$dir/pids"
  echo "started $name (pid $!), log $dir/$name.log" >&2
}

command="${1:-}"; shift || true
case "$command" in
  start)
    workers="$(nproc)"; store="$PWD/crashsweep.db"
    while [ $# -gt 0 ]; do
      case "$1" in
        --workers) workers="$2"; shift 2 ;;
        --store) store="$2"; shift 2 ;;
        *) echo "pool.sh start: unknown option $1" >&2; exit 2 ;;
      esac
    done
    start_one coordinator "$(program crashsweep-coordinator)" --store "$store"
    for i in $(seq 1 "$workers"); do
      start_one "worker-$i" "$(program crashsweep-worker)" --slots 1
    done
    ;;
  worker)
    start_one "worker-$$" "$(program crashsweep-worker)" "$@"
    ;;
  stop)
    [ -f "$dir/pids" ] || { echo "pool.sh: nothing started from $dir" >&2; exit 0; }
    while read -r pid; do kill "$pid" 2>/dev/null || true; done <"$dir/pids"
    rm -f "$dir/pids"
    echo "stopped" >&2
    ;;
  *)
    sed -n '2,12p' "$0" >&2
    exit 2
    ;;
esac
