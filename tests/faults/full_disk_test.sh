#!/usr/bin/env bash
# A store whose disk fills mid-job, then grows: the coordinator holds its results, hands out
# nothing, says why on JobStatus, and once the disk has room commits what it held and finishes
# the job: every case one result, every case run once (attempt 1). The store sits on a small
# tmpfs mounted in a private mount namespace (unshare -m), so nothing outside the test sees it.
#   full_disk_test.sh CRASHSWEEP OUT_DIR DOMAIN
set -euo pipefail
binary=$1
out=$2
domain=$3
test_name=full_disk_test
source "$(dirname "$0")/../support/shell_checks.sh"

require_root "to mount a tmpfs in a private mount namespace"
require_tools unshare:util-linux sqlite3
rm -rf "$out"
mkdir -p "$out/disk"
# 24 drops of about 0.3 s of CPU each (300000 steps of a microsecond): a job of several seconds
speeds=$(seq -s, 2.0 0.05 3.15)
cat > "$out/full.toml" <<TOML
name = "full"
scenario = "head-drop"
[defaults]
duration_s = 0.4
step_s = 1e-6
[sweep]
impact_speed_mps = [$speeds]
TOML
cases=$(echo "$speeds" | tr ',' '\n' | wc -l)

export CRASHSWEEP_BINARY=$binary OUT=$out DOMAIN=$domain CASES=$cases
unshare -m --propagation private bash -euo pipefail -c '
  disk=$OUT/disk
  mount -t tmpfs -o size=3m crashsweep-test "$disk"
  trap "umount -l \"$disk\" 2> /dev/null || true" EXIT
  "$CRASHSWEEP_BINARY" run "$OUT/full.toml" --workers 2 --store "$disk/store.db" \
    --domain "$DOMAIN" > "$OUT/run.out" 2> "$OUT/run.err" &
  run=$!
  # read only: never the one to create the store
  stored() { sqlite3 -readonly "$disk/store.db" "SELECT count(*) FROM results" 2> /dev/null || echo 0; }
  deadline=$((SECONDS + 120))
  until [ "$(stored)" -ge 3 ]; do
    [ $SECONDS -lt $deadline ] || { echo "no results came" >&2; exit 1; }
    sleep 0.1
  done
  # the disk fills: what the coordinator writes next is refused
  dd if=/dev/zero of="$disk/filler" bs=4k 2> /dev/null || true
  echo "full at $(stored) stored results" > "$OUT/events.txt"
  # the coordinator says so on JobStatus, and status shows it
  until "$CRASHSWEEP_BINARY" status full --domain "$DOMAIN" > "$OUT/status.txt" 2> /dev/null &&
        grep -q "the store cannot be written" "$OUT/status.txt"; do
    [ $SECONDS -lt $deadline ] || { echo "the fault was never reported" >&2; exit 1; }
    sleep 0.2
  done
  cat "$OUT/status.txt" >> "$OUT/events.txt"
  # through a retry or two while full
  sleep 2
  echo "grown at $(stored) stored results" >> "$OUT/events.txt"
  mount -o remount,size=64m "$disk"
  set +e
  wait $run
  echo $? > "$OUT/run.code"
  set -e
  sqlite3 "$disk/store.db" "SELECT count(*) FROM results" > "$OUT/results.txt"
  sqlite3 "$disk/store.db" "SELECT count(*) FROM cases WHERE attempt != 1 OR state != '"'"'done'"'"'" > "$OUT/rerun.txt"
  "$CRASHSWEEP_BINARY" store check --store "$disk/store.db" > "$OUT/check.txt"
'
code=$(cat "$out/run.code")
[ "$code" -eq 0 ] || fail "run exited $code: $(tail -5 "$out/run.err")"
grep -q "the store cannot be written" "$out/run.err" || fail "run never showed the fault: $(tail -5 "$out/run.err")"
[ "$(cat "$out/results.txt")" -eq "$cases" ] || fail "$(cat "$out/results.txt") results for $cases cases"
[ "$(cat "$out/rerun.txt")" -eq 0 ] || fail "$(cat "$out/rerun.txt") case(s) ran more than once or are not done"
grep -q "sound" "$out/check.txt" || fail "store check: $(cat "$out/check.txt")"
# nothing left mounted: the namespace went with its shell
if grep -q "crashsweep-test" /proc/mounts; then fail "the tmpfs is still mounted on the host"; fi
echo "full_disk_test: $cases cases, each one result, each run once; $(head -1 "$out/events.txt"), then grown"
