#!/usr/bin/env python3
"""The nine thesis Table 7-1 cases on this build and on a previous one, side by side in one run.

Prints, per case and over the nine: the CPU each build spends (the process's own user + system
time, model loading included, the median over --rounds), this build's against the previous one's
as a ratio, the cases per second of each; then the main-impact criteria of both builds and how far
each moved. A figure for the README, never asserted on by a test (the machine's speed drifts by
several per cent between minutes, which is why the two builds alternate case by case and only
ratios are quoted).

    python3 tests/bench/crash_against.py --previous REV [--rounds 3] [--binary PATH] [--ensemble]
                                         [--quick]

REV is a commit: it is checked out into a worktree under build/previous/ and built there (the
crashsweep program alone, RelWithDebInfo as build/release, through ccache when it is installed;
`git worktree remove build/previous/<sha>` removes it); a path to a crashsweep binary is taken as
it is. --binary is this build's (build/release/bin/).
--quick (the suite's smoke test) runs the first case once on each build.
--ensemble also runs jobs/floor-impact-ensemble.toml (the nine pairs, 30 perturbed runs each)
on both builds through `crashsweep run` and sets each pair's median floor HIC15 and peak g of this
build against a 95 % bootstrap interval of the previous build's median (2000 resamples, a fixed
seed): a floor criterion of one run is chaotic, its ensemble's median is what must stay put.

Exit 0 when both ran every case and nothing moved; 1 when a main-impact criterion moved by 1 % or
more, or (--ensemble) an ensemble median left its interval; 2 when something could not run.
"""
import argparse
import csv
import io
import json
import os
import random
import resource
import shutil
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# jobs/thesis-table-7-1.toml's pairs (ptw km/h, van km/h), helmet on, the van braking 0.8 g
PAIRS = [(48, 0), (70, 0), (70, 50), (30, 50), (30, 30), (50, 30), (70, 30), (30, 70), (50, 70)]
MAIN_METRICS = ["hic15", "hic36", "peak_g"]
MAIN_TOLERANCE = 0.01
ENSEMBLE_METRICS = ["hic15_floor", "peak_g_floor"]


def build_previous(revision):
    """The crashsweep binary of `revision`, built in a worktree of its own."""
    if os.path.isfile(revision) and os.access(revision, os.X_OK):
        return os.path.abspath(revision)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--verify", revision + "^{commit}"],
                            capture_output=True, text=True)
    if commit.returncode != 0:
        raise SystemExit(f"crash_against.py: {revision} is neither a commit nor a binary")
    sha = commit.stdout.strip()
    tree = os.path.join(ROOT, "build", "previous", sha[:12])
    if not os.path.isdir(tree):
        os.makedirs(os.path.dirname(tree), exist_ok=True)
        subprocess.run(["git", "-C", ROOT, "worktree", "add", "--detach", tree, sha], check=True,
                       stdout=subprocess.DEVNULL)
    build = os.path.join(tree, "build")
    configure = ["cmake", "-S", tree, "-B", build, "-G", "Ninja",
                 "-DCMAKE_BUILD_TYPE=RelWithDebInfo", "-DBUILD_TESTING=OFF"]
    if shutil.which("ccache"):
        configure += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
    subprocess.run(configure, check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build, "--target", "crashsweep"], check=True,
                   stdout=subprocess.DEVNULL)
    for candidate in (os.path.join(build, "bin", "crashsweep"),
                      os.path.join(build, "services", "cli", "crashsweep")):
        if os.path.exists(candidate):
            return candidate
    raise SystemExit(f"crash_against.py: no crashsweep binary in {build}")


def run_case(binary, ptw_kph, vehicle_kph):
    """(CPU s of the whole process, its JSON result) for one Table 7-1 case."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    run = subprocess.run([binary, "simulate", "--scenario", "ptw-frontal",
                          "--ptw-kph", str(ptw_kph), "--vehicle-kph", str(vehicle_kph),
                          "--format", "json"], capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if run.returncode not in (0, 1):
        raise SystemExit(f"crash_against.py: {binary} simulate {ptw_kph}-{vehicle_kph}: "
                         f"{run.stderr.strip()}")
    cpu_s = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu_s, json.loads(run.stdout)


def run_ensemble(binary, store, domain):
    """{(ptw, van): {metric: [values of the ok runs]}} of the floor ensemble on `binary`."""
    if os.path.exists(store):
        os.remove(store)
    run = subprocess.run([binary, "run", os.path.join(ROOT, "jobs/floor-impact-ensemble.toml"),
                          "--store", store, "--format", "csv", "--domain", str(domain)],
                         capture_output=True, text=True)
    if run.returncode not in (0, 1):
        raise SystemExit(f"crash_against.py: {binary} run the ensemble: {run.stderr.strip()}")
    values = {}
    for row in csv.DictReader(io.StringIO(run.stdout)):
        if row["status"] != "ok":
            continue
        pair = (int(float(row["ptw_kph"])), int(float(row["vehicle_kph"])))
        for metric in ENSEMBLE_METRICS:
            if row.get(metric) not in (None, ""):
                values.setdefault(pair, {}).setdefault(metric, []).append(float(row[metric]))
    return values


def bootstrap_median_interval(values, resamples=2000, seed=2013):
    """95 % percentile-bootstrap interval of the median of `values`."""
    generator = random.Random(seed)
    medians = sorted(statistics.median(generator.choices(values, k=len(values)))
                     for _ in range(resamples))
    return medians[int(0.025 * resamples)], medians[int(0.975 * resamples) - 1]


def compare_ensembles(previous, current):
    """Prints the ensemble table; True when every median of this build is inside its interval."""
    directory = os.path.join(ROOT, "build", "crash-against")
    os.makedirs(directory, exist_ok=True)
    before = run_ensemble(previous, os.path.join(directory, "previous.db"), 77)
    now = run_ensemble(current, os.path.join(directory, "this.db"), 77)
    print("\n| PTW-van km/h | metric | previous median [95 % bootstrap] (n) | this median (n) | "
          "inside |")
    print("|---|---|---:|---:|---|")
    inside_all = True
    for pair in PAIRS:
        for metric in ENSEMBLE_METRICS:
            old = before.get(pair, {}).get(metric, [])
            new = now.get(pair, {}).get(metric, [])
            if len(old) < 2 or not new:
                print(f"| {pair[0]}-{pair[1]} | {metric} | n = {len(old)} | n = {len(new)} | no |")
                inside_all = False
                continue
            low, high = bootstrap_median_interval(old)
            median_now = statistics.median(new)
            inside = low <= median_now <= high
            inside_all = inside_all and inside
            print(f"| {pair[0]}-{pair[1]} | {metric} | {statistics.median(old):.1f} "
                  f"[{low:.1f}-{high:.1f}] ({len(old)}) | {median_now:.1f} ({len(new)}) | "
                  f"{'yes' if inside else 'NO'} |")
    return inside_all


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--previous", required=True, help="a commit, or a crashsweep binary")
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/release/bin/crashsweep"))
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="the first case, once")
    parser.add_argument("--ensemble", action="store_true",
                        help="also the floor ensemble's medians against bootstrap intervals")
    args = parser.parse_args()
    if args.rounds < 1:
        raise SystemExit("crash_against.py: --rounds must be 1 or more")
    previous = build_previous(args.previous)
    current = os.path.abspath(args.binary)
    pairs = PAIRS[:1] if args.quick else PAIRS
    rounds = 1 if args.quick else args.rounds

    cpu = {"previous": {pair: [] for pair in pairs}, "this": {pair: [] for pair in pairs}}
    results = {"previous": {}, "this": {}}
    for round_index in range(rounds):
        for pair in pairs:
            # the two builds alternate case by case (and which goes first, round by round), so
            # a drift of the machine's speed falls on both
            order = [("previous", previous), ("this", current)]
            if round_index % 2 == 1:
                order.reverse()
            for name, binary in order:
                cpu_s, result = run_case(binary, *pair)
                cpu[name][pair].append(cpu_s)
                results[name][pair] = result

    print(f"| PTW-van km/h | previous CPU s | this CPU s | this / previous |")
    print("|---|---:|---:|---:|")
    median = {name: {pair: statistics.median(cpu[name][pair]) for pair in pairs} for name in cpu}
    for pair in pairs:
        before, now = median["previous"][pair], median["this"][pair]
        print(f"| {pair[0]}-{pair[1]} | {before:.3f} | {now:.3f} | {now / before:.2f} |")
    per_case = {name: statistics.median(median[name].values()) for name in median}
    rate = {name: len(pairs) / sum(median[name].values()) for name in median}
    print(f"\nmedian CPU per case: previous {per_case['previous']:.3f} s, this "
          f"{per_case['this']:.3f} s, ratio {per_case['this'] / per_case['previous']:.2f}")
    print(f"cases per second (one core): previous {rate['previous']:.2f}, this "
          f"{rate['this']:.2f}, ratio {rate['this'] / rate['previous']:.2f}")

    print("\n| PTW-van km/h | metric | previous | this | moved |")
    print("|---|---|---:|---:|---:|")
    worst = 0.0
    for pair in pairs:
        before = results["previous"][pair].get("main_impact") or {}
        now = results["this"][pair].get("main_impact") or {}
        for metric in MAIN_METRICS:
            value_before = before.get(metric)
            value_now = now.get(metric)
            if isinstance(value_before, dict):
                value_before, value_now = value_before["value"], (value_now or {}).get("value")
            if value_before is None or value_now is None:
                print(f"| {pair[0]}-{pair[1]} | {metric} | {value_before} | {value_now} | - |")
                worst = float("inf")
                continue
            moved = abs(value_now - value_before) / abs(value_before) if value_before else 0.0
            worst = max(worst, moved)
            print(f"| {pair[0]}-{pair[1]} | {metric} | {value_before:.1f} | {value_now:.1f} | "
                  f"{100 * moved:.3f} % |")
    print(f"\nlargest move of a main-impact criterion: {100 * worst:.3f} % "
          f"(allowed: under {100 * MAIN_TOLERANCE:.0f} %)")
    ensembles_inside = compare_ensembles(previous, current) if args.ensemble else True
    return 0 if worst < MAIN_TOLERANCE and ensembles_inside else 1


if __name__ == "__main__":
    sys.exit(main())
