#!/usr/bin/env bash
# The README's two report screenshots: the main job run (or its store reused), its report made,
# the job page and the worst case's page photographed by headless Chromium from file://.
#   deploy/report-screenshots.sh [--binary B] [--store S] [--out docs/images]
set -euo pipefail
cd "$(dirname "$0")/.."
binary=build/release/bin/crashsweep
store=""
out=docs/images
while [ $# -gt 0 ]; do
  case "$1" in
    --binary) binary=$2; shift 2 ;;
    --store) store=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "report-screenshots: unknown option $1" >&2; exit 2 ;;
  esac
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ -z "$store" ]; then
  store="$work/main.db"
  "$binary" run --store "$store" > /dev/null
fi
"$binary" report --store "$store" --out "$work/site" --cases worst:9
worst=$("$binary" query --store "$store" --columns case_index,hic15_main --format csv |
  tail -n +2 | sort -t, -k2 -g | tail -1 | cut -d, -f1)
shoot() {  # URL PNG WIDTH HEIGHT
  chromium --headless=new --no-sandbox --disable-gpu --use-angle=swiftshader \
    --enable-unsafe-swiftshader --disable-quic --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --hide-scrollbars --user-data-dir="$work/profile" \
    --window-size="$3,$4" --virtual-time-budget=3000 --screenshot="$2" "$1" 2> /dev/null
}
mkdir -p "$out"
shoot "file://$work/site/index.html" "$out/report-index.png" 1400 1150
shoot "file://$work/site/$(printf 'cases/case-%04d.html' "$worst")" "$out/report-case.png" 1400 1500
echo "report-screenshots: $out/report-index.png, $out/report-case.png (case $worst)"
