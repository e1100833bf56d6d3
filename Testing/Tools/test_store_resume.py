"""The store under interruption and concurrent reading: a conversion killed with SIGKILL at
random moments leaves a file that says it is incomplete, resumes when run again, and ends
identical to an uninterrupted run; readers can read the store while the conversion writes it."""

import contextlib
import json
import os
import shutil
import random
import signal
import sqlite3
import subprocess
import time

import pytest

SVX = os.environ.get("SVX_BIN", "svx")


def bricks_of(store):
    with sqlite3.connect(store) as db:
        return db.execute("SELECT representation, level, bx, by, bz, min_code, max_code, empty, uniform_code, "
                          "split_voxels, data FROM bricks ORDER BY 1, 2, 3, 4, 5").fetchall()


def meta_of(store):
    with sqlite3.connect(store) as db:
        return dict(db.execute("SELECT key, value FROM meta WHERE key != 'progress'").fetchall())


def progress_of(store):
    """The build progress recorded in a store, or None before it exists."""
    if not store.exists():
        return None
    try:
        with contextlib.closing(sqlite3.connect("file:%s?mode=ro" % store, uri=True, timeout=10)) as db:
            row = db.execute("SELECT value FROM meta WHERE key = 'progress'").fetchone()
            return row[0] if row else None
    except sqlite3.Error:
        return None  # the schema is being created


@pytest.fixture(scope="module")
def volume(tmp_path_factory):
    path = tmp_path_factory.mktemp("resume") / "scene.mhd"
    subprocess.run([SVX, "generate", "shapes", path, "--size", "224"], check=True, capture_output=True)
    return path


def convert_command(volume, store):
    return [SVX, "convert", str(volume), str(store), "--kind", "labels", "--brick", "8", "--baselines",
            "--threads", "2", "--json"]


def test_killed_conversions_resume_to_the_same_store(volume, tmp_path):
    reference = tmp_path / "reference.svx"
    start = time.monotonic()
    subprocess.run(convert_command(volume, reference), check=True, capture_output=True)
    duration = time.monotonic() - start

    store = tmp_path / "killed.svx"
    rng = random.Random(1234)
    interrupted = 0
    for attempt in range(8):
        # Each run is killed at a random moment shortly after it has committed something new
        # (so that every run moves the build on), or lands after completion, which is as good.
        before = progress_of(store)
        process = subprocess.Popen(convert_command(volume, store), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        while process.poll() is None and progress_of(store) == before:
            time.sleep(0.005)
        time.sleep(rng.uniform(0.0, 0.05))
        if process.poll() is None:
            process.send_signal(signal.SIGKILL)
        process.communicate()
        info = subprocess.run([SVX, "info", str(store), "--json"], capture_output=True, text=True)
        assert info.returncode == 0, info.stderr
        state = json.loads(info.stdout)
        if state["complete"]:
            break
        interrupted += 1
        assert "progress" in state
        unreadable = subprocess.run([SVX, "resample", str(store), str(tmp_path / "x.vti")], capture_output=True,
                                    text=True)
        assert unreadable.returncode == 1 and "incomplete" in unreadable.stderr
    final = subprocess.run(convert_command(volume, store), capture_output=True, text=True)
    assert final.returncode == 0, final.stderr
    outcome = json.loads(final.stdout)["conversion"]["outcome"]
    print("interrupted %d times, then %s; an uninterrupted run takes %.2f s" % (interrupted, outcome, duration))
    assert interrupted >= 3, "the conversion finished too soon to be interrupted"
    assert outcome in ("resumed", "up to date")
    assert bricks_of(store) == bricks_of(reference)
    assert meta_of(store) == meta_of(reference)


def test_readers_read_while_the_writer_writes(volume, tmp_path):
    store = tmp_path / "busy.svx"
    process = subprocess.Popen(convert_command(volume, store), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    seen_incomplete = 0
    try:
        while process.poll() is None:
            if store.exists():
                info = subprocess.run([SVX, "info", str(store), "--json"], capture_output=True, text=True)
                assert info.returncode == 0, info.stderr
                seen_incomplete += not json.loads(info.stdout)["complete"]
                with contextlib.closing(sqlite3.connect("file:%s?mode=ro" % store, uri=True, timeout=10)) as db:
                    db.execute("SELECT COUNT(*) FROM bricks").fetchone()
            time.sleep(0.02)
    finally:
        process.wait()
    assert process.returncode == 0, process.stderr.read().decode()
    assert seen_incomplete > 0, "no reader ran while the conversion was writing"
    assert json.loads(subprocess.run([SVX, "info", str(store), "--json"], capture_output=True,
                                     text=True).stdout)["complete"] is True
    # The main file alone is the whole store, whatever journal files the readers left beside it.
    alone = tmp_path / "copy" / "busy.svx"
    alone.parent.mkdir()
    shutil.copyfile(store, alone)
    assert json.loads(subprocess.run([SVX, "info", str(alone), "--json"], capture_output=True,
                                     text=True).stdout)["complete"] is True
    assert bricks_of(alone) == bricks_of(store)
