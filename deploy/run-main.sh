#!/usr/bin/env bash
# The main job on a fresh machine: installs the packages, builds crashsweep and runs thesis
# Table 7-1 as a sweep (`crashsweep run`, the job built in from jobs/thesis-table-7-1.toml): a
# coordinator and one worker per core over Cyclone DDS on loopback, results into ./crashsweep.db,
# the table on stdout. Extra arguments go to `crashsweep run` (e.g. --format csv, --workers 4,
# or a job file of your own).
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build/release -j "$(nproc)" --target crashsweep crashsweep-coordinator crashsweep-worker >&2
exec build/release/bin/crashsweep run "$@"
