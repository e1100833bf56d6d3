"""Conversion in pieces: pieces converted at once by separate processes and merged, or by the
ranks of mpirun together, make the store a serial conversion makes, brick for brick; a piece
killed part way resumes; a merge refuses what it cannot use and leaves the pieces as they were."""

import os
import shutil
import signal
import sqlite3
import subprocess
import time

import pytest

from svxcli import SVX, svx

MPIRUN = shutil.which("mpirun")


def bricks_of(store):
    with sqlite3.connect(store) as db:
        return db.execute("SELECT * FROM bricks ORDER BY representation, level, bx, by, bz").fetchall()


def meta_of(store):
    with sqlite3.connect(store) as db:
        return dict(db.execute("SELECT key, value FROM meta").fetchall())


def mpirun(ranks, *args):
    return subprocess.run([MPIRUN, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), SVX, *map(str, args)],
                          capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def volumes(tmp_path_factory):
    """A label volume (MetaImage, 9 slabs of the first level) and an intensity one (.vti), with
    their serial stores."""
    folder = tmp_path_factory.mktemp("pieces")
    made = {}
    for name, kind, size, extension in (("shapes", "labels", "200 180 288", "mhd"),
                                        ("phantom", "intensity", "160", "vti")):
        volume = folder / ("%s.%s" % (name, extension))
        svx("generate", name, volume, "--size", *size.split())
        serial = folder / ("%s_serial.svx" % name)
        svx("convert", volume, serial, "--kind", kind, "--baselines")
        made[name] = (volume, kind, serial)
    return made


def expect_serial(store, serial):
    assert bricks_of(store) == bricks_of(serial)
    assert meta_of(store) == meta_of(serial)
    assert "all %d bricks intact" % len(bricks_of(serial)) in svx("info", store, "--check").stdout
    assert not [p for p in os.listdir(os.path.dirname(store)) if ".piece-" in p and p.startswith(os.path.basename(store))]


@pytest.mark.parametrize("name, pieces", [("shapes", 2), ("shapes", 4), ("phantom", 3)])
def test_pieces_at_once_then_merged_are_the_serial_store(volumes, tmp_path, name, pieces):
    volume, kind, serial = volumes[name]
    store = tmp_path / "merged.svx"
    runs = [subprocess.Popen([SVX, "convert", volume, store, "--kind", kind, "--baselines", "--piece", str(i),
                              "--pieces", str(pieces)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            for i in range(pieces)]
    outputs = [run.communicate(timeout=600) for run in runs]
    assert [run.returncode for run in runs] == [0] * pieces, outputs
    assert "piece 1 of %d converted" % pieces in outputs[1][0]
    assert not store.exists()
    merged = svx("merge", store, "--pieces", pieces)
    assert "merged from %d pieces" % pieces in merged.stdout
    expect_serial(store, serial)
    assert "up to date" in svx("merge", store, "--pieces", pieces).stdout


def test_a_killed_piece_resumes_and_a_merge_refuses_what_it_cannot_use(volumes, tmp_path):
    volume, kind, serial = volumes["shapes"]
    store = tmp_path / "merged.svx"
    piece = lambda i, n=2: [SVX, "convert", volume, store, "--kind", kind, "--baselines", "--piece", str(i),
                            "--pieces", str(n)]
    missing = svx("merge", store, "--pieces", 2, check=False)
    assert missing.returncode == 1 and "piece 0 of 2 of %s is missing" % store in missing.stderr
    # Piece 1, killed once it has a slab, is unfinished: the merge says so and changes nothing.
    run = subprocess.Popen(piece(1), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    path = "%s.piece-1-of-2" % store
    deadline = time.time() + 120
    while time.time() < deadline and run.poll() is None:
        try:
            with sqlite3.connect("file:%s?mode=ro" % path, uri=True, timeout=5) as db:
                if db.execute("SELECT COUNT(*) FROM bricks").fetchone()[0] > 0:
                    break
        except sqlite3.Error:
            pass
        time.sleep(0.05)
    run.send_signal(signal.SIGKILL)
    run.wait()
    subprocess.run(piece(0), check=True, capture_output=True)
    before = {p: open(p, "rb").read() for p in ("%s.piece-0-of-2" % store, path)}
    unfinished = svx("merge", store, "--pieces", 2, check=False)
    if "piece 1 of 2 is unfinished" not in unfinished.stderr:
        pytest.skip("the piece finished before it was killed: %s" % unfinished.stdout[-200:])
    assert unfinished.returncode == 1
    assert {p: open(p, "rb").read() for p in before} == before
    # Pieces of another split are not this one's.
    wrong = svx("merge", store, "--pieces", 3, check=False)
    assert wrong.returncode == 1 and "piece 0 of 3" in wrong.stderr
    resumed = subprocess.run(piece(1), check=True, capture_output=True, text=True)
    assert "resumed" in resumed.stdout or "INCOMPLETE" in resumed.stdout
    svx("merge", store, "--pieces", 2)
    expect_serial(store, serial)


@pytest.mark.skipif(not MPIRUN, reason="no mpirun")
@pytest.mark.parametrize("name, ranks", [("shapes", 2), ("phantom", 3)])
def test_ranks_of_mpirun_convert_together_into_the_serial_store(volumes, tmp_path, name, ranks):
    volume, kind, serial = volumes[name]
    store = tmp_path / "ranks.svx"
    result = mpirun(ranks, "convert", volume, store, "--kind", kind, "--baselines", "--json")
    assert result.returncode == 0, result.stdout + result.stderr
    assert '"ranks": %d' % ranks in result.stdout  # rank 0 reports, once
    assert result.stdout.count('"ranks"') == 1
    expect_serial(store, serial)
    again = mpirun(ranks, "convert", volume, store, "--kind", kind, "--baselines", "--json")
    assert again.returncode == 0 and '"outcome": "up to date"' in again.stdout, again.stdout + again.stderr


@pytest.mark.skipif(not MPIRUN, reason="no mpirun")
def test_a_rank_that_fails_stops_every_rank_with_an_error(volumes, tmp_path):
    volume, kind, serial = volumes["shapes"]
    store = tmp_path / "ranks.svx"
    # Rank 1's piece is in the way: not a store, so that rank cannot begin; no rank waits for it.
    with open("%s.piece-1-of-2" % store, "w") as notes:
        notes.write("notes, not a store\n")
    result = mpirun(2, "convert", volume, store, "--kind", kind)
    assert result.returncode != 0
    assert "is not a split-voxel store" in result.stderr, result.stderr
    assert open("%s.piece-1-of-2" % store).read() == "notes, not a store\n"
    assert not store.exists()


def test_a_generated_volume_converts_in_pieces_as_its_file_does(volumes, tmp_path):
    """generated:shapes:X x Y x Z is made a slab at a time as it is read: the same bricks as the file."""
    volume, kind, serial = volumes["shapes"]
    store = tmp_path / "generated.svx"
    for i in range(3):
        svx("convert", "generated:shapes:200x180x288", store, "--kind", kind, "--baselines", "--piece", i, "--pieces", 3)
    svx("merge", store, "--pieces", 3)
    assert bricks_of(store) == bricks_of(serial)
    bad = svx("convert", "generated:shapes:0", tmp_path / "bad.svx", "--kind", kind, check=False)
    assert bad.returncode == 1 and "expected generated:shapes:SIZE" in bad.stderr


def test_labels_given_skip_the_scan_and_a_label_not_given_is_an_error(volumes, tmp_path):
    volume, kind, serial = volumes["shapes"]
    store = tmp_path / "given.svx"
    for i in range(2):
        svx("convert", volume, store, "--kind", kind, "--baselines", "--labels", "0,1-6", "--piece", i, "--pieces", 2)
    svx("merge", store, "--pieces", 2)
    assert bricks_of(store) == bricks_of(serial)
    short = svx("convert", volume, tmp_path / "short.svx", "--kind", kind, "--labels", "0-5", check=False)
    assert short.returncode == 1 and "value 6 is not in the label palette" in short.stderr, short.stderr
    bad = svx("convert", volume, tmp_path / "bad.svx", "--kind", kind, "--labels", "4-2", check=False)
    assert bad.returncode != 0 and "is not a value or a range" in bad.stderr, bad.stderr


def test_a_piece_of_a_store_already_merged_is_up_to_date(volumes, tmp_path):
    volume, kind, serial = volumes["shapes"]
    store = tmp_path / "done.svx"
    for i in range(2):
        svx("convert", volume, store, "--kind", kind, "--baselines", "--piece", i, "--pieces", 2)
    svx("merge", store, "--pieces", 2)
    again = svx("convert", volume, store, "--kind", kind, "--baselines", "--piece", 1, "--pieces", 2, "--json")
    assert '"outcome": "up to date"' in again.stdout
    assert not os.path.exists("%s.piece-1-of-2" % store)
    alone = svx("convert", volume, store, "--kind", kind, "--pieces", 2, check=False)
    assert alone.returncode == 1 and "--pieces 2 needs --piece I" in alone.stderr, alone.stderr
