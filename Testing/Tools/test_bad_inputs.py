"""The bad-input matrix of svx: every hostile or broken volume, store and destination is answered
by exit status 1 and a message naming the file and the problem; nothing crashes, hangs, writes a
wrong result or damages a file. Edge cases that are valid (one voxel, one slice, sizes that are
not multiples of the block or the brick) convert and check clean."""

import json
import os
import pathlib
import resource
import shutil
import sqlite3
import subprocess
import tempfile
import time

import numpy as np
import pytest

from svxcli import SVX, svx

TIMEOUT = 120  # seconds: a hang is a failure, not a stuck CI


def run(*args, limit_file_bytes=None, user=None):
    def limits():
        if limit_file_bytes is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_file_bytes, limit_file_bytes))
    command = [SVX, *map(str, args)]
    if user is not None:
        command = ["setpriv", "--reuid=%d" % user, "--regid=%d" % user, "--clear-groups", *command]
    return subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT, preexec_fn=limits)


def expect_error(result, *fragments):
    """Exit status 1 (never a signal or a crash), and a message with every fragment."""
    assert result.returncode == 1, "exit status %d\n%s%s" % (result.returncode, result.stdout, result.stderr)
    assert "\x1b" not in result.stderr, "a file's escape sequence reached the terminal"
    for fragment in fragments:
        assert str(fragment) in result.stderr, "'%s' not in: %s" % (fragment, result.stderr)


def mhd(folder, name, dims, element="MET_UCHAR", data=None, data_file=None, extra=""):
    """A MetaImage header (and its raw data unless data is None)."""
    data_file = data_file or name + ".raw"
    if data is not None:
        (folder / data_file).write_bytes(data)
    header = folder / (name + ".mhd")
    header.write_text("ObjectType = Image\nNDims = 3\nDimSize = %s\nElementType = %s\n%sElementDataFile = %s\n"
                      % (dims, element, extra, data_file))
    return header


def nrrd(folder, name, sizes, data, kind="uchar", dimension=3, encoding="raw"):
    path = folder / (name + ".nrrd")
    path.write_bytes(("NRRD0004\ntype: %s\ndimension: %d\nsizes: %s\nencoding: %s\nendian: little\n\n"
                      % (kind, dimension, sizes, encoding)).encode() + data)
    return path


def put(path, data):
    """Writes bytes or text to path and returns the path."""
    (path.write_bytes if isinstance(data, bytes) else path.write_text)(data)
    return path


def folder_at(path):
    path.mkdir()
    return path


def legacy(folder, name, mode, dims, points, data):
    """A legacy VTK structured-points file."""
    return put(folder / (name + ".vtk"), ("# vtk DataFile Version 3.0\n%s\n%s\nDATASET STRUCTURED_POINTS\n"
                                          "DIMENSIONS %s\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA %s\n"
                                          "SCALARS s unsigned_char 1\nLOOKUP_TABLE default\n"
                                          % (name, mode, dims, points)).encode() + data)


BALL = np.fromfunction(lambda z, y, x: ((x - 4) ** 2 + (y - 4) ** 2 + (z - 4) ** 2 < 9), (8, 8, 8)).astype(np.uint8)


# --- volumes ------------------------------------------------------------------------------

VOLUME_CASES = {
    # name: (make(folder) -> path, fragments of the message)
    "dimensions beyond the data": (lambda f: mhd(f, "big", "16 8 8", data=BALL.tobytes()),
                                   ["big.mhd", "1024 bytes", "holds 512 bytes", "truncated"]),
    "truncated data": (lambda f: mhd(f, "cut", "8 8 8", data=BALL.tobytes()[:300]), ["cut.mhd", "holds 300 bytes"]),
    "negative dimension": (lambda f: mhd(f, "neg", "-8 8 8", data=BALL.tobytes()), ["neg.mhd", "at least 1"]),
    "zero dimension": (lambda f: mhd(f, "zero", "8 0 8", data=BALL.tobytes()), ["zero.mhd", "at least 1"]),
    "dimension beyond 32 bits": (lambda f: mhd(f, "wide", "4294967296 8 8", data=BALL.tobytes()),
                                 ["wide.mhd", "exceeds the largest dimension"]),
    "voxel count beyond 64 bits": (lambda f: mhd(f, "vast", "2097152 2097152 2097152", "MET_DOUBLE",
                                                 data=BALL.tobytes()), ["vast.mhd", "2^63"]),
    "voxel bytes beyond memory": (lambda f: mhd(f, "huge", "100000 100000 100000", data=BALL.tobytes()),
                                  ["huge.mhd", "holds 512 bytes"]),
    "terminal escapes in a header": (lambda f: mhd(f, "esc", "8 8 8", "MET_\x1b[2J", data=BALL.tobytes()),
                                     ["esc.mhd", "'MET_?[2J' is not supported"]),
    "not an integer dimension": (lambda f: mhd(f, "half", "8 8.5 8", data=BALL.tobytes()),
                                 ["half.mhd", "not an integer"]),
    "unsupported scalar type": (lambda f: mhd(f, "long", "8 8 8", "MET_LONG_LONG", data=BALL.tobytes()),
                                ["long.mhd", "MET_LONG_LONG", "not supported"]),
    "four dimensions": (lambda f: put(f / "four.mhd",
        "NDims = 4\nDimSize = 2 2 2 2\nElementType = MET_UCHAR\nElementDataFile = x.raw\n"),
        ["four.mhd", "NDims '4'"]),
    "missing data file": (lambda f: mhd(f, "lost", "8 8 8", data_file="nowhere.raw"),
                          ["lost.mhd", "nowhere.raw does not exist"]),
    "a folder as data file": (lambda f: mhd(f, "dir", "8 8 8", data_file="."), ["dir.mhd", "not a regular file"]),
    "a device as data file": (lambda f: mhd(f, "dev", "8 8 8", data_file="/dev/zero"),
                              ["dev.mhd", "/dev/zero is not a regular file"]),
    "garbage header": (lambda f: put(f / "junk.mha", bytes(range(256)) * 4),
                       ["junk.mha", "not a MetaImage header"]),
    "empty file": (lambda f: put(f / "empty.mha", b""), ["empty.mha", "empty"]),
    "NaN": (lambda f: mhd(f, "nan", "8 8 8", "MET_FLOAT",
                          data=np.where(BALL > 0, np.nan, 1.0).astype(np.float32).tobytes()), ["nan.mhd", "a NaN"]),
    "infinity": (lambda f: mhd(f, "inf", "8 8 8", "MET_FLOAT",
                               data=np.where(BALL > 0, np.inf, 1.0).astype(np.float32).tobytes()),
                 ["inf.mhd", "an infinite value", "voxel ("]),
    "more labels than the encoding holds": (lambda f: mhd(f, "labels", "70000 1 1", "MET_UINT",
                                                          data=np.arange(70000, dtype=np.uint32).tobytes()),
                                            ["labels.mhd", "at most 65536 distinct labels"]),
    "multi-component voxels": (lambda f: mhd(f, "rgb", "8 8 4", data=BALL.tobytes(),
                                             extra="ElementNumberOfChannels = 2\n"), ["rgb.mhd", "2 components"]),
    "NRRD sizes beyond the data": (lambda f: nrrd(f, "big", "16 8 8", BALL.tobytes()),
                                   ["big.nrrd", "holds"]),
    "NRRD negative size": (lambda f: nrrd(f, "neg", "8 -8 8", BALL.tobytes()), ["neg.nrrd", "at least 1"]),
    "NRRD unsupported type": (lambda f: nrrd(f, "long", "8 8 8", BALL.tobytes(), kind="int64"),
                              ["long.nrrd", "'int64' is not supported"]),
    "NRRD bad magic": (lambda f: put(f / "bad.nrrd", b"NRRX0004\n"),
                       ["bad.nrrd", "not a NRRD file"]),
    "NRRD truncated": (lambda f: nrrd(f, "cut", "8 8 8", BALL.tobytes()[:100]), ["cut.nrrd", "truncated"]),
    "legacy VTK text shorter than declared": (lambda f: legacy(f, "few", "ASCII", "1000 1000 1000", 10 ** 9,
                                                               b"1 2 3\n"), ["few.vtk", "as text", "truncated"]),
    "legacy VTK binary truncated": (lambda f: legacy(f, "cut", "BINARY", "8 8 8", 512, BALL.tobytes()[:100]),
                                    ["cut.vtk", "holds"]),
    "legacy VTK beyond 64 bits": (lambda f: legacy(f, "vast", "ASCII", "2000000 2000000 2000000", 8 * 10 ** 18,
                                                   b"1\n"), ["vast.vtk", "2^63"]),
    "legacy VTK points disagree": (lambda f: legacy(f, "odd", "ASCII", "8 8 8", 500, b"1 " * 512),
                                   ["odd.vtk", "is not the number of points"]),
    "a folder without slices as input": (lambda f: folder_at(f / "folder.mha"), ["folder.mha", "holds no .tif, .tiff or .png slices"]),
    "a device as input": (lambda f: pathlib.Path("/dev/null"), ["/dev/null", "not a regular file"]),
    "unknown extension": (lambda f: put(f / "scan.xyz", b"x"),
                          ["scan.xyz", "unknown volume extension"]),
    "not a VTK XML file": (lambda f: put(f / "fake.vti", "hello"), ["fake.vti"]),
}


@pytest.mark.parametrize("case", sorted(VOLUME_CASES))
def test_bad_volumes_are_clear_errors(case, tmp_path):
    make, fragments = VOLUME_CASES[case]
    volume = make(tmp_path)
    kind = "intensity" if case in ("NaN", "infinity") else "labels"
    store = tmp_path / "out.svx"
    expect_error(run("convert", volume, store, "--kind", kind), *fragments)
    # Nothing half-made is left where a store was asked for.
    assert not store.exists() or run("info", store).returncode == 1 or \
        json.loads(run("info", store, "--json").stdout)["complete"] is False


def test_vtk_xml_multicomponent_and_wide_types_are_refused(tmp_path):
    vtk = pytest.importorskip("vtk")
    from vtkmodules.util import numpy_support
    for name, values, components, fragment in (
            ("rgb.vti", np.zeros(64 * 3, np.uint8), 3, "3 components"),
            ("int64.vti", np.zeros(64, np.int64), 1, "not supported")):
        image = vtk.vtkImageData()
        image.SetDimensions(4, 4, 4)
        array = numpy_support.numpy_to_vtk(values, deep=True)
        array.SetNumberOfComponents(components)
        array.SetName("v")
        image.GetPointData().SetScalars(array)
        writer = vtk.vtkXMLImageDataWriter()
        writer.SetFileName(str(tmp_path / name))
        writer.SetInputData(image)
        writer.SetDataModeToBinary()
        writer.Write()
        expect_error(run("convert", tmp_path / name, tmp_path / "out.svx", "--kind", "labels"), name, fragment)


def test_legacy_vtk_text_and_binary_convert(tmp_path):
    for mode, data in (("ASCII", " ".join(str(v) for v in BALL.ravel()).encode() + b"\n"),
                       ("BINARY", BALL.tobytes())):
        volume = legacy(tmp_path, "ball" + mode, mode, "8 8 8", 512, data)
        report = json.loads(svx("convert", volume, tmp_path / "ball.svx", "--kind", "labels", "--block", "1",
                                "--verify", "--force", "--json").stdout)
        assert report["dims"] == [8, 8, 8] and report["conversion"]["agreement"] == 1.0


@pytest.mark.parametrize("dims", ["1 1 1", "8 8 1", "1 1 9", "7 9 13", "33 1 35"])
def test_edge_case_extents_convert_and_check(dims, tmp_path):
    shape = [int(d) for d in dims.split()]
    values = (np.random.default_rng(7).integers(0, 3, size=shape[::-1])).astype(np.uint8)
    volume = mhd(tmp_path, "v", dims, data=values.tobytes())
    store = tmp_path / "v.svx"
    report = json.loads(svx("convert", volume, store, "--kind", "labels", "--brick", "4", "--verify",
                            "--json").stdout)
    assert report["dims"] == shape
    assert report["conversion"]["agreement"] > 0.5
    assert "all" in svx("info", store, "--check").stdout


# --- stores -------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def good_store(tmp_path_factory):
    folder = tmp_path_factory.mktemp("stores")
    svx("generate", "shapes", folder / "shapes.mha", "--size", "40")
    store = folder / "good.svx"
    svx("convert", folder / "shapes.mha", store, "--kind", "labels", "--brick", "8", "--baselines")
    return store


def damaged_copy(good_store, tmp_path, change):
    path = tmp_path / "damaged.svx"
    shutil.copyfile(good_store, path)
    change(path)
    return path


def truncate(fraction):
    return lambda p: p.write_bytes(p.read_bytes()[: int(len(p.read_bytes()) * fraction)])


def flip(offset_fraction, bit):
    def change(p):
        data = bytearray(p.read_bytes())
        data[int(len(data) * offset_fraction)] ^= 1 << bit
        p.write_bytes(bytes(data))
    return change


def sql(statement):
    def change(p):
        with sqlite3.connect(p) as db:
            db.executescript(statement)
    return change


STORE_CASES = {
    "missing": (lambda p: p.unlink(), ["no such file"]),
    "zero-length": (lambda p: p.write_bytes(b""), ["the file is empty"]),
    "a text file named .svx": (lambda p: p.write_text("not a store"), ["not an SQLite file"]),
    "another tool's SQLite": (lambda p: (p.unlink(), sql("CREATE TABLE photos(id INTEGER);")(p)),
                              ["not a split-voxel store"]),
    "a folder named .svx": (lambda p: (p.unlink(), p.mkdir()), ["not a regular file"]),
    "truncated to a tenth": (truncate(0.1), []),
    "truncated by half": (truncate(0.5), []),
    "truncated by a byte": (lambda p: p.write_bytes(p.read_bytes()[:-1]), ["truncated"]),
    "wrong schema version": (sql("UPDATE meta SET value = '2' WHERE key = 'schema_version'"),
                             ["schema version 2 is not supported"]),
    "changed metadata": (sql("UPDATE meta SET value = '16' WHERE key = 'brick_size'"), ["metadata is damaged"]),
    "changed brick statistics": (sql("UPDATE bricks SET max_code = max_code + 1 WHERE level = 1 AND bx = 1 "
                                     "AND by = 1 AND bz = 1"), ["split brick (level 1; 1, 1, 1) is damaged"]),
    "missing brick": (sql("DELETE FROM bricks WHERE level = 2 AND representation = 'split' AND bx = 0 AND by = 0 "
                          "AND bz = 0"), ["missing bricks"]),
}


@pytest.mark.parametrize("case", sorted(STORE_CASES))
@pytest.mark.parametrize("command", ["info", "check", "render", "resample"])
def test_bad_stores_are_clear_errors(case, command, good_store, tmp_path):
    change, fragments = STORE_CASES[case]
    store = damaged_copy(good_store, tmp_path, change)
    before = store.read_bytes() if store.is_file() else None
    if command == "info" and case in ("missing brick", "changed brick statistics"):
        pytest.skip("info reads the metadata only; the bricks are what --check and the readers check")
    args = {"info": ["info", store], "check": ["info", store, "--check"],
            "render": ["render", store, "-o", tmp_path / "out.png", "--size", "64x48"],
            "resample": ["resample", store, tmp_path / "out.vti"]}[command]
    expect_error(run(*args), str(store), *fragments)
    assert not (tmp_path / "out.png").exists() and not (tmp_path / "out.vti").exists()
    if before is not None:
        assert store.read_bytes() == before, "a reader changed the damaged file"


def test_bit_flips_are_errors_or_harmless(good_store, tmp_path):
    """Flips over the whole file through the command line: --check refuses, or the render equals
    the undamaged one pixel for pixel."""
    reference = tmp_path / "reference.png"
    svx("render", good_store, "-o", reference, "--size", "64x48")
    refused = 0
    trials = 40
    for n in range(trials):
        store = damaged_copy(good_store, tmp_path, flip((n + 0.5) / trials, n % 8))
        check = run("info", store, "--check")
        image = tmp_path / ("flip%d.png" % n)
        rendered = run("render", store, "-o", image, "--size", "64x48")
        assert check.returncode in (0, 1) and rendered.returncode in (0, 1), check.stderr + rendered.stderr
        if check.returncode == 1:
            refused += 1
            assert rendered.returncode == 1 or image.read_bytes() == reference.read_bytes()
        else:
            assert rendered.returncode == 0 and image.read_bytes() == reference.read_bytes(), \
                "a flip at %d%% passed the check but changed the picture" % (100 * n // trials)
    assert refused > 0


# --- destinations -------------------------------------------------------------------------

@pytest.fixture(scope="module")
def phantom(tmp_path_factory):
    folder = tmp_path_factory.mktemp("phantom")
    folder.chmod(0o755)
    path = folder / "phantom.mha"
    svx("generate", "phantom", path, "--size", "96")
    path.chmod(0o644)
    return path


def bricks_of(store):
    with sqlite3.connect(store) as db:
        return db.execute("SELECT * FROM bricks ORDER BY 1, 2, 3, 4, 5").fetchall()


def test_a_read_only_folder_is_a_clear_error(phantom):
    # Root writes anywhere: the conversion then runs as nobody, in a folder nobody can reach.
    user = 65534 if os.geteuid() == 0 else None
    top = pathlib.Path(tempfile.mkdtemp(prefix="svx-readonly-"))
    try:
        top.chmod(0o755)
        volume = top / phantom.name
        shutil.copyfile(phantom, volume)
        volume.chmod(0o644)
        folder = top / "readonly"
        folder.mkdir()
        folder.chmod(0o555)
        expect_error(run("convert", volume, folder / "out.svx", "--kind", "intensity", user=user),
                     "out.svx", "not writable")
        assert not (folder / "out.svx").exists()
    finally:
        (top / "readonly").chmod(0o755)
        shutil.rmtree(top)


def test_a_full_disk_stops_cleanly_and_resumes(phantom, tmp_path):
    reference = tmp_path / "reference.svx"
    convert = ["convert", phantom, None, "--kind", "intensity", "--baselines", "--brick", "8", "--json"]
    svx(*[reference if a is None else a for a in convert])
    store = tmp_path / "limited.svx"
    args = [store if a is None else a for a in convert]
    # The first limit stops it before its first commit: an empty store, which the next run takes over.
    for limit in (20_000, 200_000, 600_000):
        expect_error(run(*args, limit_file_bytes=limit), "limited.svx", "file-size limit")
        info = run("info", store, "--json")
        if limit == 20_000:
            expect_error(info, "the store is empty")
        else:
            assert json.loads(info.stdout)["complete"] is False
    resumed = json.loads(svx(*args).stdout)
    assert resumed["conversion"]["outcome"] == "resumed"
    assert "all" in svx("info", store, "--check").stdout
    assert bricks_of(store) == bricks_of(reference)


def test_output_is_a_folder_or_in_a_missing_folder(phantom, tmp_path):
    (tmp_path / "folder.svx").mkdir()
    expect_error(run("convert", phantom, tmp_path / "folder.svx", "--kind", "intensity"), "folder.svx", "is a folder")
    expect_error(run("convert", phantom, tmp_path / "nowhere" / "x.svx", "--kind", "intensity"),
                 "nowhere", "does not exist")


def test_a_second_writer_refuses(tmp_path):
    volume = tmp_path / "large.mha"
    svx("generate", "phantom", volume, "--size", "256")
    store = tmp_path / "busy.svx"
    args = [SVX, "convert", str(volume), str(store), "--kind", "intensity", "--baselines", "--brick", "8",
            "--threads", "1"]
    first = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 60
        while not store.exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        second = run(*args[1:])
        forced = run("convert", volume, store, "--kind", "intensity", "--force")
        still_running = first.poll() is None
    finally:
        first.wait(timeout=TIMEOUT)
    assert first.returncode == 0, first.stderr.read().decode()
    assert still_running, "the first conversion finished before the second started: make the volume larger"
    expect_error(second, "busy.svx", "another conversion is writing")
    expect_error(forced, "busy.svx", "another conversion is writing")
    assert "all" in svx("info", store, "--check").stdout


# --- transfer functions -------------------------------------------------------------------

TF_CASES = {
    "not JSON": ("{color: [", "malformed transfer function"),
    "not an object": ("[1, 2]", "a JSON object"),
    "no color": ('{"opacity": [[0, 0]]}', 'no "color"'),
    "empty opacity": ('{"color": [[0, 1, 1, 1]], "opacity": []}', "non-empty array"),
    "short point": ('{"color": [[0, 1, 1]], "opacity": [[0, 1]]}', "[x, r, g, b]"),
    "colour above 1": ('{"color": [[0, 2, 1, 1]], "opacity": [[0, 1]]}', "outside [0.0, 1.0]"),
    "negative opacity": ('{"color": [[0, 1, 1, 1]], "opacity": [[0, -1]]}', "outside"),
    "infinite position": ('{"color": [[1e999, 1, 1, 1]], "opacity": [[0, 1]]}', "number overflow"),
    "string number": ('{"color": [["0", 1, 1, 1]], "opacity": [[0, 1]]}', "finite numbers"),
    "zero unit distance": ('{"unit_distance": 0, "color": [[0, 1, 1, 1]], "opacity": [[0, 1]]}', "positive"),
    "label not a number": ('{"labels": {"bone": [1, 1, 1, 1]}}', 'label "bone" is not a number'),
    "label beyond double": ('{"labels": {"1e999": [1, 1, 1, 1]}}', "is not a number"),
    "shade not boolean": ('{"shade": "yes", "labels": {"1": [1, 1, 1, 1]}}', "true or false"),
}


@pytest.mark.parametrize("case", sorted(TF_CASES))
def test_bad_transfer_functions_are_clear_errors(case, good_store, tmp_path):
    text, fragment = TF_CASES[case]
    tf = put(tmp_path / "tf.json", text)
    expect_error(run("render", good_store, "-o", tmp_path / "out.png", "--size", "32x24", "--tf", tf), "tf.json",
                 fragment)
    assert not (tmp_path / "out.png").exists()
