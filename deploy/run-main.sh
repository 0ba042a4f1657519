#!/usr/bin/env bash
# The main job on a fresh machine: installs the packages, builds crashsweep, runs it.
# Until the crash service lands (issue 5) this is what exists: one crash of thesis Table 7-1 in
# process (the rider on a sport motorcycle at 50 km/h into a van at 30 km/h, helmet on), printed
# as a row of the table. Extra arguments go to `crashsweep simulate` (e.g. --format json).
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build/release -j "$(nproc)" --target crashsweep >&2
exec build/release/services/cli/crashsweep simulate --scenario ptw-frontal --ptw-kph 50 \
  --vehicle-kph 30 --vehicle van --helmet on "$@"
