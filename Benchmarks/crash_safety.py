"""Crash safety (issue 9): conversions killed with SIGKILL at random moments, many times over.

Each trial starts a conversion into an empty place, kills it at a moment drawn uniformly over an
uninterrupted run's duration, reopens what is left (`svx info --json`: a complete store, an
incomplete one, or nothing yet), resumes it (the same command again), verifies the result
(`svx info --check`) and compares it, brick for brick and entry for entry, with an uninterrupted
conversion. Half the trials convert labels (with the scratch table of label statistics), half
intensities, both with the baselines, in bricks of 8 (many transactions).

Run it with the build's environment (./setup.sh bench does):
    . build/env.sh && /usr/bin/python3 Benchmarks/crash_safety.py [--trials N]
It writes docs/benchmarks/crash_safety.md and crash_safety.json.
"""

import argparse
import json
import os
import platform
import random
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SVX = os.environ.get("SVX_BIN", os.path.join(ROOT, "build", "bin", "svx"))
OUT = os.path.join(ROOT, "docs", "benchmarks")


def contents(store):
    """Every brick and every metadata entry but the input's description (paths differ)."""
    with sqlite3.connect("file:%s?mode=ro" % store, uri=True) as db:
        bricks = db.execute("SELECT * FROM bricks ORDER BY 1, 2, 3, 4, 5").fetchall()
        meta = dict(db.execute("SELECT key, value FROM meta").fetchall())
        tables = sorted(r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'"))
    return bricks, meta, tables


def wait_for_file(path, process):
    """The moment the conversion creates its output (its start up, reading VTK's libraries and
    the input's header, is not what is being tested)."""
    while not os.path.exists(path) and process.poll() is None:
        time.sleep(0.001)
    return time.monotonic()


def convert_args(volume, kind, store):
    return [SVX, "convert", volume, store, "--kind", kind, "--baselines", "--brick", "8", "--threads", "2", "--json"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--trials", type=int, default=60)
    parser.add_argument("--size", type=int, default=160, help="voxels per axis of the generated volumes")
    parser.add_argument("--seed", type=int, default=2026)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    work = tempfile.mkdtemp(prefix="svx-crash-")
    volumes = {}
    for kind, name in (("labels", "shapes"), ("intensity", "phantom")):
        volume = os.path.join(work, name + ".mha")
        subprocess.run([SVX, "generate", name, volume, "--size", str(args.size)], check=True, capture_output=True)
        reference = os.path.join(work, "reference-%s.svx" % kind)
        process = subprocess.Popen(convert_args(volume, kind, reference), stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE)
        appeared = wait_for_file(reference, process)
        process.communicate()
        assert process.returncode == 0
        volumes[kind] = (volume, reference, time.monotonic() - appeared, contents(reference))

    outcomes = {"killed while incomplete": 0, "killed before anything was committed": 0,
                "finished before the kill": 0}
    failures = []
    bricks_compared = 0
    started = time.monotonic()
    for trial in range(args.trials):
        kind = ("labels", "intensity")[trial % 2]
        volume, reference, duration, expected = volumes[kind]
        # The same input path as the reference, so the stored input description matches too.
        store = os.path.join(work, "trial.svx")
        for suffix in ("", "-wal", "-shm", "-journal"):
            if os.path.exists(store + suffix):
                os.remove(store + suffix)
        delay = rng.uniform(0.0, duration)
        process = subprocess.Popen(convert_args(volume, kind, store), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        wait_for_file(store, process)
        time.sleep(delay)
        finished = process.poll() is not None
        if not finished:
            process.send_signal(signal.SIGKILL)
        process.communicate()
        problem = None
        if not os.path.exists(store) or os.path.getsize(store) == 0:
            outcomes["killed before anything was committed"] += 1
        else:
            info = subprocess.run([SVX, "info", store, "--json"], capture_output=True, text=True)
            if info.returncode != 0:
                # Killed while SQLite was creating the schema: nothing was committed yet; the
                # file must still be taken over by the next run.
                outcomes["killed before anything was committed"] += 1
            elif json.loads(info.stdout)["complete"]:
                outcomes["finished before the kill"] += 1
            else:
                outcomes["killed while incomplete"] += 1
        resumed = subprocess.run(convert_args(volume, kind, store), capture_output=True, text=True)
        if resumed.returncode != 0:
            problem = "resuming failed: " + resumed.stderr.strip()
        else:
            check = subprocess.run([SVX, "info", store, "--check"], capture_output=True, text=True)
            if check.returncode != 0:
                problem = "the resumed store fails its check: " + check.stderr.strip()
            else:
                got = contents(store)
                bricks_compared += len(got[0])
                if got[0] != expected[0]:
                    problem = "bricks differ from the uninterrupted conversion"
                elif {k: v for k, v in got[1].items() if k not in ("input", "checksum")} != \
                        {k: v for k, v in expected[1].items() if k not in ("input", "checksum")}:
                    problem = "metadata differs from the uninterrupted conversion"
                elif got[2] != expected[2]:
                    problem = "tables differ: %s" % got[2]
        if problem:
            failures.append({"trial": trial, "kind": kind, "kill_after_s": delay, "problem": problem})
        print("trial %2d %-9s kill after %.3f s: %s" % (trial, kind, delay, problem or "identical"), flush=True)

    report = {
        "machine": platform.platform(), "cores": os.cpu_count(), "trials": args.trials, "size": args.size,
        "uninterrupted_seconds": {k: v[2] for k, v in volumes.items()},
        "bricks_per_store": {k: len(v[3][0]) for k, v in volumes.items()},
        "outcomes": outcomes, "bricks_compared": bricks_compared, "failures": failures,
        "seconds": time.monotonic() - started,
    }
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "crash_safety.json"), "w") as f:
        json.dump(report, f, indent=2)
    lines = [
        "# Crash safety: conversions killed at random moments",
        "",
        "`Benchmarks/crash_safety.py` (issue 9), %d trials on %s (%d cores), generated %d^3 volumes "
        "converted with `--baselines --brick 8`; each kill at a moment drawn uniformly over an "
        "uninterrupted run's writing, from the moment it creates its output (labels %.2f s, intensities %.2f s)."
        % (args.trials, report["machine"], report["cores"], args.size, volumes["labels"][2], volumes["intensity"][2]),
        "",
        "| what the kill left | trials |",
        "|---|---|",
    ]
    lines += ["| %s | %d |" % (k, v) for k, v in outcomes.items()]
    lines += [
        "",
        "Every trial was then resumed, checked with `svx info --check` and compared with the "
        "uninterrupted store: %d bricks compared in all, **%d trial(s) differing or failing**." %
        (bricks_compared, len(failures)),
    ]
    for f in failures:
        lines.append("- trial %d (%s, kill after %.3f s): %s" % (f["trial"], f["kind"], f["kill_after_s"], f["problem"]))
    with open(os.path.join(OUT, "crash_safety.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
