#!/usr/bin/env bash
# The main job on a fresh machine: installs the packages, builds crashsweep, runs it.
# Until the crash service lands this is what exists: the injury criteria of a sample head
# channel (tests/data/sample_head_impact.csv). Extra arguments go to `crashsweep criteria`.
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build/release -j "$(nproc)" --target crashsweep >&2
exec build/release/services/cli/crashsweep criteria tests/data/sample_head_impact.csv --units g "$@"
