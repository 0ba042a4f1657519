#!/usr/bin/env bash
# A pool across three hosts: network namespaces this test creates, joined by a bridge, with
# addresses from 192.0.2.0/24 (TEST-NET-1) only. The coordinator runs in one, a worker in each of
# the others; Cyclone DDS discovers by unicast (deploy/cyclonedds/unicast.xml: no multicast,
# ParticipantIndex auto, every process listing only the coordinator's address), and the pool has
# a secret. A job runs; mid-job one worker's link goes down (ip link set ... down); its cases
# must finish on the other worker, with exactly one result each. Everything the test made is
# removed, and the host is checked for leftovers. Needs root (CI has it); fails, never skips,
# without.
#   pool_test.sh BIN_DIR SOURCE_DIR OUT_DIR DOMAIN
set -euo pipefail
bin=$1
source_dir=$2
out=$3
domain=$4
test_name=multihost
source "$(dirname "$0")/../support/shell_checks.sh"

require_root "to create network namespaces"
require_tools ip:iproute2 sqlite3
rm -rf "$out"
mkdir -p "$out"

# names of this run's own: two runs side by side never share one
tag="cs$$"
hub="${tag}c"
hosts=("$hub" "${tag}w1" "${tag}w2")
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -9 "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
  for host in "${hosts[@]}"; do ip netns del "$host" 2> /dev/null || true; done
}
trap cleanup EXIT

# the hosts: a bridge in the coordinator's namespace, a veth pair to each worker's; nothing
# joins them to the host's own network, so no packet of the test can leave them
ip netns add "$hub" || fail "cannot create a network namespace (ip netns add): run as root, with CAP_SYS_ADMIN"
ip netns add "${tag}w1"
ip netns add "${tag}w2"
ip -n "$hub" link set lo up
ip -n "$hub" link add br0 type bridge
ip -n "$hub" addr add 192.0.2.210/24 dev br0
ip -n "$hub" link set br0 up
for i in 1 2; do
  ip -n "$hub" link add "w$i" type veth peer name eth0 netns "${tag}w$i"
  ip -n "$hub" link set "w$i" master br0 up
  ip -n "${tag}w$i" link set lo up
  ip -n "${tag}w$i" addr add "192.0.2.21$i/24" dev eth0
  ip -n "${tag}w$i" link set eth0 up
done
# the worker hosts reach the coordinator's (the bridge forwards once its ports are up)
for i in 1 2; do
  for _ in $(seq 50); do ip netns exec "${tag}w$i" ping -c1 -W1 192.0.2.210 > /dev/null 2>&1 && break; sleep 0.1; done
  ip netns exec "${tag}w$i" ping -c1 -W1 192.0.2.210 > /dev/null || fail "host w$i cannot reach 192.0.2.210"
done
# no address outside TEST-NET-1 but loopback, in any of them
for host in "${hosts[@]}"; do
  stray=$(ip -n "$host" -o -4 addr show | awk '{print $4}' | grep -v -e '^127\.' -e '^192\.0\.2\.' || true)
  [ -z "$stray" ] || fail "$host has an address outside 192.0.2.0/24: $stray"
done

secret=$out/pool.secret
head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$secret"
chmod 600 "$secret"
export CYCLONEDDS_URI="file://$source_dir/deploy/cyclonedds/unicast.xml"
export CRASHSWEEP_PEER=192.0.2.210 CRASHSWEEP_DOMAIN=$domain CRASHSWEEP_SECRET_FILE=$secret
# 12 drops of about 0.5 s of CPU each: a job of several seconds on two workers
speeds=$(seq -s, 2.0 0.1 3.1)
cat > "$out/spread.toml" <<TOML
name = "spread"
scenario = "head-drop"
[defaults]
duration_s = 0.5
step_s = 1e-6
[sweep]
impact_speed_mps = [$speeds]
TOML
cases=12

store=$out/store.db
ip netns exec "$hub" "$bin/crashsweep-coordinator" --store "$store" --lease-s 3600 \
  > "$out/coordinator.log" 2>&1 &
pids+=($!)
for i in 1 2; do
  ip netns exec "${tag}w$i" "$bin/crashsweep-worker" --slots 1 --id "w$i" --log-level debug \
    > "$out/worker$i.log" 2>&1 &
  pids+=($!)
done
ip netns exec "$hub" "$bin/crashsweep" submit "$out/spread.toml" --wait --timeout-s 60 \
  > "$out/submit.out" 2> "$out/submit.err" &
submit=$!

# read only: never the one to create the store
query() { sqlite3 -readonly "$store" "$1" 2> /dev/null || echo 0; }
deadline=$((SECONDS + 120))
# mid-job: worker 1 runs a case, and both have finished some
until [ "$(query "SELECT count(*) FROM cases WHERE state = 'running' AND worker = 'w1'")" -ge 1 ] &&
      [ "$(query "SELECT count(DISTINCT worker) FROM results")" -ge 2 ]; do
  [ $SECONDS -lt $deadline ] || { cat "$out"/*.log >&2; fail "the pool never ran a case on each worker"; }
  kill -0 "$submit" 2> /dev/null || { cat "$out"/submit.err "$out"/*.log >&2; fail "submit ended early"; }
  sleep 0.1
done
# w1 holds its slot's case and one more, queued: every one of them must move
running=$(query "SELECT group_concat(case_index) FROM cases WHERE state = 'running' AND worker = 'w1'")
before=$(query "SELECT count(*) FROM results")
ip -n "${tag}w1" link set eth0 down
echo "link of w1 down with $before of $cases results stored, w1 running case $running"

set +e
wait "$submit"
code=$?
set -e
[ "$code" -eq 0 ] || { cat "$out/submit.err" "$out"/*.log >&2; fail "submit --wait exited $code"; }
results=$(query "SELECT count(*) FROM results")
ok=$(query "SELECT count(*) FROM results WHERE status = 'ok'")
distinct=$(query "SELECT count(DISTINCT key) FROM cases")
unfinished=$(query "SELECT count(*) FROM cases WHERE state != 'done'")
rerun=$(query "SELECT group_concat(case_index || ' on ' || worker || ' attempt ' || attempt, ', ') FROM cases WHERE case_index IN ($running)")
after_w1=$(query "SELECT count(*) FROM cases WHERE worker = 'w1' AND case_index IN ($running)")
echo "results: $results for $distinct cases ($ok ok, $unfinished unfinished); w1's cases ended: $rerun"
[ "$results" -eq "$cases" ] && [ "$distinct" -eq "$cases" ] && [ "$ok" -eq "$cases" ] ||
  fail "expected exactly one ok result for each of $cases cases"
[ "$unfinished" -eq 0 ] || fail "$unfinished cases unfinished"
[ "$after_w1" -eq 0 ] || fail "cases $running are still w1's: they should have moved to w2"
grep -q "worker w1 lost" "$out/coordinator.log" ||
  grep -q "w1.*lost liveliness\|lost liveliness.*w1" "$out/coordinator.log" ||
  { cat "$out/coordinator.log" >&2; fail "the coordinator never said it lost w1"; }

cleanup
trap - EXIT
left=$(ip netns list | grep "^$tag" || true)
[ -z "$left" ] || fail "namespaces left behind: $left"
for pid in "${pids[@]}"; do
  ! kill -0 "$pid" 2> /dev/null || fail "process $pid left behind"
done
# every link was made inside a namespace: the host's own list has none of them
! ip -o link show | grep -q -e "${tag}" -e ' br0[:@]' -e ' w[12]@' || fail "links left on the host"
echo "multihost: ok (namespaces, links and processes removed)"
