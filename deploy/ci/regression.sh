#!/usr/bin/env bash
# The regression gate a CI job runs (deploy/ci/github-actions.yml, deploy/ci/gitlab-ci.yml, and
# the suite's ci.regression): thesis Table 7-1 through `crashsweep run`, then `crashsweep diff`
# against the committed baseline, both with JUnit reports. Exit 0: every case within tolerance;
# 1: something moved (the cases are named); 2 and up: it could not run.
#
#   bash deploy/ci/regression.sh [--binary PATH] [--out DIR] [--store PATH] [--domain D] [--update]
#
# --store keeps the store somewhere a CI cache can restore (a rerun of unchanged cases then takes
# seconds); --update rewrites tests/baselines/thesis-table-7-1.csv from this build instead of
# comparing (after an intended change of the model: commit the new file with the change).
#
# Tolerance: main-impact HIC15, HIC36 and peak g within 2 %. One build gives the same numbers bit
# for bit; another compiler or CPU may round differently, and halving the step moves main HIC15 by
# under 5 % (docs/validation.md), so 2 % lets rounding through and stops any change of the model.
# Floor metrics are left out: past the first impact a crash is chaotic, and a rounding difference
# can move one run's floor HIC15 by an order of magnitude (docs/validation.md reads them as
# ensembles).
set -euo pipefail
cd "$(dirname "$0")/../.."
binary=build/release/bin/crashsweep
out=build/ci-regression
store=""
domain=""
update=false
while [ $# -gt 0 ]; do
  case "$1" in
    --binary) binary="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --store) store="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --update) update=true; shift ;;
    *) echo "regression.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
baseline=tests/baselines/thesis-table-7-1.csv
mkdir -p "$out"
store="${store:-$out/crashsweep.db}"
domain_option=()
if [ -n "$domain" ]; then domain_option=(--domain "$domain"); fi

# the job (every case reused from a restored store when nothing changed)
set +e
"$binary" run jobs/thesis-table-7-1.toml --store "$store" --format csv --junit "$out/run.xml" \
  "${domain_option[@]}" > "$out/run.csv"
run_code=$?
set -e
if [ "$run_code" -ge 2 ]; then
  echo "regression.sh: crashsweep run exited $run_code" >&2
  exit "$run_code"
fi

if $update; then
  "$binary" query --store "$store" --job thesis-table-7-1 --format csv > "$baseline"
  echo "regression.sh: wrote $baseline from this build"
  exit 0
fi

"$binary" diff --baseline "$baseline" --store "$store" --job thesis-table-7-1 \
  --metrics hic15_main,hic36_main,peak_g_main --rtol 0.02 --junit "$out/diff.xml" \
  | tee "$out/diff.txt"
