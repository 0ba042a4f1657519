#!/usr/bin/env bash
# Runs the crash cases of thesis Tables 7-1 and 7-2 (and Table 7-1 without a helmet) with
# `crashsweep simulate` and prints them beside the thesis's figures as Markdown tables: the
# figures of docs/thesis-comparison.md. Nothing is tuned per case.
set -euo pipefail
cd "$(dirname "$0")/.."
binary="${CRASHSWEEP_BINARY:-build/release/bin/crashsweep}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

cases=()
for pair in 48-0 70-0 70-50 30-50 30-30 50-30 70-30 30-70 50-70; do
  cases+=("$pair van on" "$pair van off")
done
cases+=("30-30 estate on")

for c in "${cases[@]}"; do
  set -- $c
  # a diverged case exits 1 and still writes its JSON
  "$binary" simulate --scenario ptw-frontal --ptw-kph "${1%-*}" --vehicle-kph "${1#*-}" \
    --vehicle "$2" --helmet "$3" --format json >"$out/$1-$2-$3.json" || true
done

python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
# thesis Table 7-1 (helmet on, van): main HIC15, main max(g), floor HIC15, floor max(g)
table_7_1 = {"48-0": (1068, 148, 14, 29), "70-0": (2339, 339, 40, 82), "70-50": (9512, 786, 987, 370),
             "30-50": (3397, 410, 484, 478), "30-30": (1491, 272, 361, 175), "50-30": (3076, 430, 509, 341),
             "70-30": (6998, 605, 410, 453), "30-70": (6967, 637, 4327, 673), "50-70": (9362, 803, 174, 71)}
def load(name):
    with open(os.path.join(out, name + ".json")) as f:
        return json.load(f)
def phase(r, key):
    p = r.get(key)
    return (None, None) if p is None else (p["hic15"]["value"], p["peak_g"])
def fmt(v):
    return "–" if v is None else f"{v:.0f}"
print("| PTW-van km/h | thesis main HIC15 | ours | thesis main max(g) | ours | thesis floor HIC15 | ours | thesis floor max(g) | ours | ours without helmet: main HIC15 / floor HIC15 | status, cpu |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for pair, thesis in table_7_1.items():
    r = load(f"{pair}-van-on"); bare = load(f"{pair}-van-off")
    m = phase(r, "main_impact"); f = phase(r, "floor_impact")
    bm = phase(bare, "main_impact"); bf = phase(bare, "floor_impact")
    print(f"| {pair} | {thesis[0]} | {fmt(m[0])} | {thesis[1]} | {fmt(m[1])} | {thesis[2]} | {fmt(f[0])} | {thesis[3]} | {fmt(f[1])} | {fmt(bm[0])} / {fmt(bf[0])} | {r['status']}, {r['cpu_s']:.2f} s |")
print()
print("| 30-30, helmet on | thesis HIC15 1st impact | ours | thesis HIC15 floor | ours | ours: first on the road, throw distance |")
print("|---|---|---|---|---|---|")
for vehicle, thesis in (("van", (5831, 6007)), ("estate", (6800, 293))):
    r = load(f"30-30-{vehicle}-on")
    m = phase(r, "main_impact"); f = phase(r, "floor_impact")
    print(f"| {vehicle} | {thesis[0]} | {fmt(m[0])} | {thesis[1]} | {fmt(f[0])} | {r['first_road_contact']}, {r['throw_distance_m']:.1f} m |")
PY
