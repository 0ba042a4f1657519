#!/usr/bin/env python3
"""How long a store's users take on a summary store of a million results, and what share of it
SQLite's `PRAGMA quick_check` is (every Store open of an existing file ran it before issue 27;
now the writer, `run`'s pre-check, `store check` and `store backup` do).

    python3 tests/bench/big_store.py --bin build/release/bin [--previous-bin DIR]
                                     [--results 1000000] [--store PATH [--keep]] [--repeat 5]

The store is real: `crashsweep run` makes it (a seed job of four head drops, so the schema and
the rows are the program's own), then Python's sqlite3 adds, in one transaction, jobs of 10,000
cases each (and one of 10 cases) until --results results are there: every case done with its one
result keyed by its case key (the key computed as the program computes it, FNV-1a of the case's
canonical text), the result rows copies of the seed's real ones. `crashsweep store check` must
pass on it. A copy of the store as the seed left it (four results) gives the same operations on
a tiny store: the difference is what the store's size costs.

Timed, the median of --repeat runs of the whole process (time.perf_counter around subprocess),
after one untimed run of each (a warm page cache: the figures say nothing of a cold disk):
  query few rows     crashsweep query --job bench-small --format csv (10 rows; on the seed
                     store its job's 4)
  query N rows       crashsweep query --job bench-000 --format csv (10,000 rows)
  query, no --job    crashsweep query --format csv: the last job, which Store::jobs finds
  coordinator start  crashsweep-coordinator --store S --domain 201 until its log's "coordinator
                     on store" line; then SIGTERM and the time to its exit
  run 2 cases        crashsweep run of two new head drops, --workers 1 --domain 202
  store check        once per build (SQLite's integrity check and the invariants)
  quick_check(5)     SQLite's check alone through Python's sqlite3 (open included), and a bare
                     open + SELECT count(*) FROM sqlite_master, to attribute the cost
  py: ... SQL        the SQL of Store::job + Store::summary (query's job selection),
                     Store::unfinished_jobs (the coordinator's start) and Store::jobs in Python

With --previous-bin the two builds alternate run by run, and the table shows both and the ratio
(this / previous). Every program is on DDS over loopback: CYCLONEDDS_URI is removed from their
environment, so they take their built-in loopback configuration, on domains 201 and 202.
A figure for a report, never asserted on by a test.

Exit 0 when everything ran; 2 when something could not run or the store check failed.
"""
import argparse
import json
import os
import random
import selectors
import shutil
import signal
import sqlite3
import statistics
import subprocess
import sys
import tempfile
import time

COORDINATOR_DOMAIN = 201
RUN_DOMAIN = 202
JOB_CASES = 10000  # the cases of each bulk job (a job holds at most 100,000)
SMALL_CASES = 10
SEED_JOB = """# big_store.py's seed: the store's schema and four real head drops
name = "bench-seed"
scenario = "head-drop"
[sweep]
impact_speed_mps = [2.0, 3.0]
orientation = ["frontal", "crown"]
"""
RUN_JOB = """# big_store.py: two new head drops on the store
name = "{name}"
scenario = "head-drop"
[sweep]
impact_speed_mps = [{speed_a!r}, {speed_b!r}]
"""


class BenchError(Exception):
    pass


def fnv1a(text):
    value = 14695981039346656037
    for byte in text.encode():
        value ^= byte
        value = (value * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return f"{value:016x}"


def child_env():
    env = dict(os.environ)
    # the programs' built-in loopback configuration, and an open pool on our own domains
    for name in ("CYCLONEDDS_URI", "CRASHSWEEP_DOMAIN", "CRASHSWEEP_SECRET_FILE"):
        env.pop(name, None)
    return env


def run_checked(argv, what, timeout=1800, stdout=subprocess.PIPE):
    done = subprocess.run(argv, stdout=stdout, stderr=subprocess.PIPE, text=True,
                          env=child_env(), timeout=timeout, check=False)
    if done.returncode != 0:
        raise BenchError(f"{what}: exit {done.returncode}: {' '.join(argv)}\n{done.stderr[-2000:]}")
    return done


def timed(argv, what, timeout=1800):
    start = time.perf_counter()
    run_checked(argv, what, timeout, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


# --- the store ---


def seed(crashsweep, path, work):
    job = os.path.join(work, "seed.toml")
    with open(job, "w", encoding="utf-8") as out:
        out.write(SEED_JOB)
    run_checked([crashsweep, "run", job, "--store", path, "--workers", "1", "--domain",
                 str(RUN_DOMAIN), "--format", "csv"], "the seed run", timeout=600)


def key_text_with(template, replace):
    """The template's canonical key text with some parameters' canonical values replaced."""
    parts = template.split(";")
    for i, part in enumerate(parts):
        name, _, _ = part.partition("=")
        if name in replace:
            parts[i] = f"{name}={replace[name]}"
    return ";".join(parts)


def bulk_insert(path, results):
    """Adds jobs of done cases and their results until the store holds `results` results."""
    db = sqlite3.connect(path, isolation_level=None)
    try:
        db.execute("PRAGMA cache_size=-1000000")
        # a rollback journal for the bulk transaction (appended pages are not journalled), WAL
        # again after, as the programs leave it
        db.execute("PRAGMA journal_mode=DELETE")
        db.execute("PRAGMA synchronous=OFF")
        job_row = db.execute("SELECT scenario, model_version FROM jobs WHERE name = "
                             "'bench-seed'").fetchone()
        if job_row is None:
            raise BenchError("the seed job is not in the store")
        scenario, model_version = job_row
        result_columns = [row[1] for row in db.execute("PRAGMA table_info(results)")]
        templates = []
        for key, key_text, parameters_json, worker in db.execute(
                "SELECT c.key, c.key_text, c.parameters_json, c.worker FROM cases c JOIN jobs j "
                "ON j.id = c.job_id WHERE j.name = 'bench-seed' ORDER BY c.case_index"):
            if fnv1a(key_text) != key:
                raise BenchError(f"the case key is not FNV-1a of its text: {key} {key_text!r}")
            result = db.execute(f"SELECT {', '.join(result_columns)} FROM results WHERE key = ?",
                                (key,)).fetchone()
            if result is None or result[result_columns.index("status")] != "ok":
                raise BenchError(f"the seed case {key_text!r} has no ok result")
            templates.append((key_text, json.loads(parameters_json), worker, list(result)))
        have = db.execute("SELECT count(*) FROM results").fetchone()[0]
        wanted = results - have
        if wanted <= 0:
            return
        key_at = result_columns.index("key")
        placeholders = ", ".join("?" * len(result_columns))
        insert_result = (f"INSERT INTO results ({', '.join(result_columns)}) "
                         f"VALUES ({placeholders})")
        insert_case = ("INSERT INTO cases (job_id, case_index, key, key_text, parameters_json, "
                       "state, attempt, worker) VALUES (?, ?, ?, ?, ?, 'done', 1, ?)")
        sizes = [min(SMALL_CASES, wanted)]
        left = wanted - sizes[0]
        while left > 0:
            sizes.append(min(JOB_CASES, left))
            left -= sizes[-1]
        db.execute("BEGIN")
        serial = 0  # every case of the store its own speed: its own key
        for number, size in enumerate(sizes):
            name = "bench-small" if number == 0 else f"bench-{number - 1:03d}"
            spec = (f"# big_store.py: a synthetic job of {size} head drops\nname = \"{name}\"\n"
                    f"scenario = \"{scenario}\"\n")
            db.execute("INSERT INTO jobs (name, scenario, spec_text, model_version, swept_json, "
                       "state, reused) VALUES (?, ?, ?, ?, ?, 'done', 0)",
                       (name, scenario, spec, model_version,
                        json.dumps(["impact_speed_mps", "orientation"], separators=(",", ":"))))
            job_id = db.execute("SELECT last_insert_rowid()").fetchone()[0]
            cases, rows = [], []
            for index in range(size):
                key_text, parameters, worker, result = templates[index % len(templates)]
                serial += 1
                # 1 to 11 m/s, within the parameter's range, never the seed's 2 and 3 m/s
                speed = 1.0 + serial * 1e-5 + 3e-7
                text = key_text_with(key_text, {"impact_speed_mps": format(speed, ".17g")})
                key = fnv1a(text)
                parameters = dict(parameters)
                parameters["impact_speed_mps"] = speed
                cases.append((job_id, index, key, text, json.dumps(parameters,
                                                                   separators=(",", ":")), worker))
                row = list(result)
                row[key_at] = key
                rows.append(row)
            db.executemany(insert_case, cases)
            db.executemany(insert_result, rows)
        db.execute("COMMIT")
        db.execute("PRAGMA journal_mode=WAL")
    finally:
        db.close()


def results_in(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        return db.execute("SELECT count(*) FROM results").fetchone()[0]
    finally:
        db.close()


def many_rows(store):
    """The cases of bench-000, the job of many rows."""
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    try:
        return db.execute("SELECT count(*) FROM cases c JOIN jobs j ON j.id = c.job_id WHERE "
                          "j.name = 'bench-000'").fetchone()[0]
    finally:
        db.close()


def copy_store(source, destination):
    src = sqlite3.connect(f"file:{source}?mode=ro", uri=True)
    dst = sqlite3.connect(destination)
    try:
        src.backup(dst)
        dst.execute("PRAGMA journal_mode=WAL")
    finally:
        dst.close()
        src.close()


# --- the operations ---


def op_query(bindir, store, job):
    return timed([os.path.join(bindir, "crashsweep"), "query", "--store", store, "--job", job,
                  "--format", "csv"], f"query --job {job}")


def op_coordinator(bindir, store):
    """Seconds to the log's "coordinator on store" line, and from SIGTERM to the exit."""
    argv = [os.path.join(bindir, "crashsweep-coordinator"), "--store", store, "--domain",
            str(COORDINATOR_DOMAIN)]
    start = time.perf_counter()
    process = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               env=child_env())
    try:
        selector = selectors.DefaultSelector()
        selector.register(process.stdout, selectors.EVENT_READ)
        buffered, seen = b"", []
        deadline = start + 300
        while True:
            left = deadline - time.perf_counter()
            if left <= 0:
                raise BenchError(f"the coordinator said nothing in 300 s: {seen[-3:]}")
            if not selector.select(left):
                continue
            chunk = os.read(process.stdout.fileno(), 65536)
            if not chunk:
                raise BenchError(f"the coordinator ended (exit {process.wait()}): {seen[-3:]}")
            buffered += chunk
            *lines, buffered = buffered.split(b"\n")
            seen += [line.decode(errors="replace") for line in lines]
            if any("coordinator on store" in line for line in seen):
                break
        up = time.perf_counter() - start
        process.send_signal(signal.SIGTERM)
        stopping = time.perf_counter()
        # drained so a chatty stop cannot block on a full pipe
        while os.read(process.stdout.fileno(), 65536):
            pass
        code = process.wait(timeout=60)
        down = time.perf_counter() - stopping
        if code != 0:
            raise BenchError(f"the coordinator exited {code} on SIGTERM")
        return up, down
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def op_run(bindir, store, work, label, rep):
    # new cases each time (a case in the store already is reused, not run)
    tag = f"{os.getpid()}-{label}-{rep}-{random.randrange(10 ** 9)}"
    speed = round(11.5 + random.random() * 3.0, 9)
    job = os.path.join(work, f"run-{tag}.toml")
    with open(job, "w", encoding="utf-8") as out:
        out.write(RUN_JOB.format(name=f"bench-run-{tag}", speed_a=speed, speed_b=speed + 0.25))
    try:
        return timed([os.path.join(bindir, "crashsweep"), "run", job, "--store", store,
                      "--workers", "1", "--domain", str(RUN_DOMAIN), "--format", "csv"],
                     "run", timeout=600)
    finally:
        os.remove(job)


def timed_read(store, read):
    """Seconds to open `store` read only through Python's sqlite3, run `read(db)` and close it."""
    start = time.perf_counter()
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    try:
        read(db)
    finally:
        db.close()
    return time.perf_counter() - start


def py_pragma_check(store, pragma):
    """SQLite's own check (`quick_check(5)`, `integrity_check(20)`), the open included."""
    def check(db):
        found = [row[0] for row in db.execute(f"PRAGMA {pragma}")]
        if found != ["ok"]:
            raise BenchError(f"{pragma}: {found}")
    return timed_read(store, check)


def py_bare_open(store):
    return timed_read(store, lambda db: db.execute("SELECT count(*) FROM sqlite_master").fetchone())


SUMMARY_SELECT = (
    "SELECT j.id, j.name, j.scenario, j.state, j.reused, j.swept_json, "
    "(SELECT COUNT(*) FROM cases WHERE job_id = j.id), "
    "(SELECT COUNT(*) FROM cases c JOIN results r ON r.key = c.key WHERE c.job_id "
    "= j.id AND c.state = 'done' AND r.status = 'ok'), "
    "(SELECT COUNT(*) FROM cases c JOIN results r ON r.key = c.key WHERE c.job_id "
    "= j.id AND c.state = 'done' AND r.status != 'ok') FROM jobs j ")


def py_job_lookup(store, job):
    """Store::job(name) and its Store::summary, as query selects a job."""
    def lookup(db):
        found = db.execute("SELECT id FROM jobs WHERE name = ? OR CAST(id AS TEXT) = ?",
                           (job, job)).fetchone()
        if found is None:
            raise BenchError(f"no job {job}")
        db.execute(SUMMARY_SELECT + "WHERE j.id = ?", found).fetchone()
    return timed_read(store, lookup)


def py_unfinished_jobs(store):
    """Store::unfinished_jobs, what the coordinator reads first (after its log line)."""
    return timed_read(store, lambda db: db.execute(
        SUMMARY_SELECT + "WHERE j.state = 'running' ORDER BY j.id").fetchall())


def py_all_jobs(store):
    """Store::jobs, every job's summary (what query, report, export, sensitivity and diff read
    without --job before issue 27; they now read Store::latest_job's one)."""
    return timed_read(store, lambda db: db.execute(SUMMARY_SELECT + "ORDER BY j.id").fetchall())


# --- measuring ---


def measure(bins, stores, repeat, work):
    """{(operation, store label): {build label: [seconds, ...]}} in the order measured."""
    figures = {}

    def record(operation, store_label, build, seconds):
        figures.setdefault((operation, store_label), {}).setdefault(build, []).append(seconds)

    def each(operation, store_label, function, untimed=True):
        # one untimed run of each build first, then the builds alternate, the order swapped
        # every round
        if untimed:
            for _, bindir in bins:
                function(bindir, -1)
        for rep in range(repeat):
            order = bins if rep % 2 == 0 else list(reversed(bins))
            for build, bindir in order:
                record(operation, store_label, build, function(bindir, rep))

    for store_label, store in stores:
        print(f"measuring on the {store_label} store ...", file=sys.stderr, flush=True)
        for build, bindir in bins:
            record("store check (once)", store_label, build,
                   timed([os.path.join(bindir, "crashsweep"), "store", "check", "--store", store],
                         "store check"))
        each("query few rows", store_label,
             lambda bindir, _rep: op_query(bindir, store, "bench-small"
                                           if store_label != "seed" else "bench-seed"))
        if store_label != "seed":
            each(f"query {many_rows(store)} rows", store_label,
                 lambda bindir, _rep: op_query(bindir, store, "bench-000"))
        # no --job: the last job, found through Store::jobs (every job's summary counted)
        each("query, no --job (last job)", store_label,
             lambda bindir, _rep: timed([os.path.join(bindir, "crashsweep"), "query", "--store",
                                         store, "--format", "csv"], "query"))
        downs = {}

        def coordinator(bindir, rep, _downs=downs):
            up, down = op_coordinator(bindir, store)
            if rep >= 0:
                _downs.setdefault(bindir, []).append(down)
            return up

        each("coordinator to its log line", store_label, coordinator)
        for build, bindir in bins:
            for down in downs.get(bindir, []):
                record("coordinator SIGTERM to exit", store_label, build, down)
        each("run 2 new cases, 1 worker", store_label,
             lambda bindir, rep: op_run(bindir, store, work, store_label, rep), untimed=False)
        python = [("py: PRAGMA quick_check(5)", lambda: py_pragma_check(store, "quick_check(5)")),
                  ("py: open + count(sqlite_master)", lambda: py_bare_open(store)),
                  ("py: Store::job + summary SQL", lambda: py_job_lookup(
                      store, "bench-small" if store_label != "seed" else "bench-seed")),
                  ("py: Store::unfinished_jobs SQL", lambda: py_unfinished_jobs(store)),
                  ("py: Store::jobs SQL (every summary)", lambda: py_all_jobs(store))]
        for operation, function in python:
            function()
            for _ in range(repeat):
                record(operation, store_label, "sqlite3", function())
        record("py: PRAGMA integrity_check(20) (once)", store_label, "sqlite3",
               py_pragma_check(store, "integrity_check(20)"))
    return figures


def table(figures, bins):
    builds = [build for build, _ in bins]
    headers = ["operation", "store"] + [f"{b} s" for b in builds]
    if len(builds) == 2:
        headers.append("ratio")
    rows = []
    for (operation, store_label), by_build in figures.items():
        if "sqlite3" in by_build:
            cells = [f"{statistics.median(by_build['sqlite3']):.3f}"] + [""] * (len(builds) - 1)
            ratio = ""
        else:
            medians = [statistics.median(by_build[b]) for b in builds]
            cells = [f"{m:.3f}" for m in medians]
            ratio = f"{medians[0] / medians[1]:.3f}" if len(builds) == 2 and medians[1] else ""
        row = [operation, store_label] + cells
        if len(builds) == 2:
            row.append(ratio)
        rows.append(row)
    widths = [max(len(str(r[c])) for r in rows + [headers]) for c in range(len(headers))]
    lines = ["  ".join(str(cell).ljust(widths[c]) for c, cell in enumerate(row)).rstrip()
             for row in [headers] + rows]
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--bin", required=True,
                        help="directory with crashsweep and crashsweep-coordinator (this build)")
    parser.add_argument("--previous-bin", help="a second build's bin directory, side by side")
    parser.add_argument("--results", type=int, default=1000000)
    parser.add_argument("--store", help="the big store's file (default: in a new temp dir)")
    parser.add_argument("--keep", action="store_true",
                        help="keep the stores afterwards; reuse --store if it is there")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()

    bins = [("this", os.path.abspath(args.bin))]
    if args.previous_bin:
        bins.append(("previous", os.path.abspath(args.previous_bin)))
    for _, bindir in bins:
        for program in ("crashsweep", "crashsweep-coordinator", "crashsweep-worker"):
            if not os.access(os.path.join(bindir, program), os.X_OK):
                print(f"big_store.py: no {program} in {bindir}", file=sys.stderr)
                return 2
    if args.results < SMALL_CASES + 4:
        print("big_store.py: --results must be at least 14", file=sys.stderr)
        return 2

    work = tempfile.mkdtemp(prefix="crashsweep-big-store-")
    store = os.path.abspath(args.store) if args.store else os.path.join(work, "big.db")
    seed_store = store + ".seed.db"
    made = False
    try:
        if os.path.exists(store):
            if not args.keep:
                print(f"big_store.py: {store} exists (--keep reuses it)", file=sys.stderr)
                return 2
            print(f"reusing {store}: {results_in(store)} results", file=sys.stderr)
        else:
            os.makedirs(os.path.dirname(store), exist_ok=True)
            made = True
            crashsweep = os.path.join(bins[0][1], "crashsweep")
            start = time.perf_counter()
            seed(crashsweep, store, work)
            if not os.path.exists(seed_store):
                copy_store(store, seed_store)
            seeded = time.perf_counter()
            bulk_insert(store, args.results)
            print(f"store made: seed run {seeded - start:.1f} s, bulk insert of "
                  f"{results_in(store)} results {time.perf_counter() - seeded:.1f} s",
                  file=sys.stderr)
        if not os.path.exists(seed_store):
            copy_store(store, seed_store)  # a reused store made elsewhere: a poor seed, but one
        size = os.path.getsize(store)
        count = results_in(store)
        # the store's invariants, as the program checks them (an unsound store measures nothing)
        check = run_checked([os.path.join(bins[0][1], "crashsweep"), "store", "check", "--store",
                             store], "store check")
        print(check.stdout.strip(), file=sys.stderr)
        figures = measure(bins, [("seed", seed_store), ("big", store)], args.repeat, work)
        print(f"store {store}: {count} results, {size / 2 ** 20:.0f} MiB "
              f"({os.path.getsize(seed_store) / 2 ** 20:.2f} MiB seed); median of {args.repeat} "
              f"runs, warm page cache; builds: "
              + ", ".join(f"{b} = {d}" for b, d in bins))
        print(table(figures, bins))
    except (BenchError, subprocess.TimeoutExpired, sqlite3.Error, OSError) as error:
        print(f"big_store.py: {error}", file=sys.stderr)
        return 2
    finally:
        # only what this run made goes (a store given and there already is never touched)
        if made and not args.keep:
            for path in (store, seed_store):
                for suffix in ("", "-wal", "-shm", ".log"):
                    if os.path.exists(path + suffix):
                        os.remove(path + suffix)
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
