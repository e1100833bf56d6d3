"""The svx command line: help, convert, info --json keys, resample, and clear errors."""

import json
import os
import pathlib
import re
import sqlite3

import pytest

from svxcli import svx


@pytest.fixture(scope="module")
def shapes(tmp_path_factory):
    path = tmp_path_factory.mktemp("cli") / "shapes.vti"
    svx("generate", "shapes", path, "--size", "40")
    return path


def test_help_documents_every_command_and_option():
    top = svx("--help").stdout
    for command in ("convert", "info", "resample", "generate", "demo"):
        assert command in top
    convert = svx("convert", "--help").stdout
    for option in ("--kind", "--block", "--overlap", "--threads", "--separation", "--intensity-threshold",
                   "--max-iterations", "--fit", "--coarse-fit", "--intensity-value", "--plane-placement", "--brick", "--baselines", "--array", "--verify",
                   "--force", "--json"):
        assert option in convert, option
    assert "--json" in svx("info", "--help").stdout


def test_version_is_the_projects():
    """svx --version prints the version that the top CMakeLists.txt gives the project."""
    top = pathlib.Path(__file__).resolve().parents[2] / "CMakeLists.txt"
    version = re.search(r"project\(SplitVoxel VERSION ([0-9.]+)", top.read_text()).group(1)
    assert svx("--version").stdout.strip() == "svx " + version


def bricks_of(store):
    """Every brick row of a store, in order: what two stores must share to be identical."""
    with sqlite3.connect(store) as db:
        return db.execute("SELECT representation, level, bx, by, bz, min_code, max_code, empty, uniform_code, "
                          "split_voxels, data FROM bricks ORDER BY 1, 2, 3, 4, 5").fetchall()


def test_convert_then_info_json(shapes, tmp_path):
    store = tmp_path / "shapes.svx"
    converted = json.loads(svx("convert", shapes, store, "--kind", "labels", "--threads", "2", "--verify",
                               "--json").stdout)
    info = json.loads(svx("info", store, "--json").stdout)
    assert info["dims"] == [40, 40, 40]
    assert info["kind"] == "labels"
    assert info["complete"] is True
    assert info["file_bytes"] == os.path.getsize(store)
    # 20^3 cells at level 1 fit one brick of 32: level 1 is the root.
    assert len(info["levels"]) == 1
    level = info["levels"][0]
    assert level["level"] == 1 and level["block"] == 2
    assert level["dims"] == [20, 20, 20]
    assert 0.0 < level["split_fraction"] < 1.0
    assert level["bytes"] == 20 ** 3 * 6
    assert level["bricks"] == 1 and level["uniform_bricks"] == 0
    assert info["baselines"] is None
    assert info["octree"]["stored_bytes"] == level["stored_bytes"]
    assert info["octree"]["compression_ratio"] == pytest.approx(40 ** 3 / level["stored_bytes"])
    assert converted["levels"] == info["levels"]
    assert converted["conversion"]["outcome"] == "converted"
    assert converted["conversion"]["threads"] == 2
    assert converted["conversion"]["agreement"] > 0.97
    # The store is plain SQLite: its bricks agree with info.
    with sqlite3.connect(store) as db:
        (split,) = db.execute("SELECT SUM(split_voxels) FROM bricks WHERE representation = 'split'").fetchone()
    assert split / level["voxels"] == pytest.approx(level["split_fraction"])
    # The same command again finds the store up to date.
    again = json.loads(svx("convert", shapes, store, "--kind", "labels", "--json").stdout)
    assert again["conversion"]["outcome"] == "up to date"


def test_hierarchy_with_baselines(shapes, tmp_path):
    store = tmp_path / "tree.svx"
    info = json.loads(svx("convert", shapes, store, "--kind", "labels", "--brick", "4", "--baselines",
                          "--json").stdout)
    assert [l["level"] for l in info["levels"]] == [1, 2, 3, 4]
    assert [l["dims"] for l in info["levels"]] == [[20] * 3, [10] * 3, [5] * 3, [3] * 3]
    assert info["levels"][0]["bricks"] == 125 and info["levels"][-1]["bricks"] == 1
    for name in ("nearest", "linear"):
        pyramid = info["baselines"][name]
        assert [l["level"] for l in pyramid["levels"]] == [0, 1, 2, 3, 4]
        assert pyramid["levels"][0]["dims"] == [40, 40, 40]
        assert pyramid["levels"][0]["bytes"] == 40 ** 3
        assert pyramid["stored_bytes"] == sum(l["stored_bytes"] for l in pyramid["levels"])
    # The octree's bytes are reported apart from the pyramids'.
    assert info["octree"]["stored_bytes"] == sum(l["stored_bytes"] for l in info["levels"])
    assert info["file_bytes"] > info["octree"]["stored_bytes"] + info["baselines"]["nearest"]["stored_bytes"]


def test_coarse_fit_is_chosen_and_recorded(shapes, tmp_path):
    fits = {}
    for fit in ("direct", "hierarchy"):
        store = tmp_path / (fit + ".svx")
        svx("convert", shapes, store, "--kind", "labels", "--brick", "4", "--coarse-fit", fit)
        assert json.loads(svx("info", store, "--json").stdout)["fit"]["coarse_fit"] == fit
        fits[fit] = bricks_of(store)
        # The direct fit's label statistics are a build's scratch: the store has none left.
        with sqlite3.connect(store) as db:
            assert db.execute("SELECT name FROM sqlite_master WHERE name = 'label_statistics'").fetchall() == []
    # Level 1 is the same fit; the levels above differ.
    assert [b for b in fits["direct"] if b[1] == 1] == [b for b in fits["hierarchy"] if b[1] == 1]
    assert fits["direct"] != fits["hierarchy"]
    # The default is direct; intensities always use the hierarchy.
    default = tmp_path / "default.svx"
    svx("convert", shapes, default, "--kind", "labels", "--brick", "4")
    assert bricks_of(default) == fits["direct"]
    svx("convert", shapes, tmp_path / "intensity.svx", "--kind", "intensity", "--brick", "4", "--coarse-fit", "direct")
    info = json.loads(svx("info", tmp_path / "intensity.svx", "--json").stdout)
    assert info["fit"]["coarse_fit"] == "hierarchy"


def check_fit_choice(tmp_path, option, key, choices, said, refused_choice):
    """A fit choice of convert: each of `choices` (the default first) is recorded in the store
    under fit[key] and said as `said % choice`; the default is what no option gives; the choices
    give different bricks; anything else is refused, and writes nothing."""
    volume = tmp_path / "phantom.vti"
    svx("generate", "phantom", volume, "--size", "48")
    stores = {}
    for choice in choices:
        store = stores[choice] = tmp_path / (choice + ".svx")
        out = svx("convert", volume, store, "--kind", "intensity", option, choice).stdout
        assert said % choice in out
        assert json.loads(svx("info", store, "--json").stdout)["fit"][key] == choice
    default = tmp_path / "default.svx"
    svx("convert", volume, default, "--kind", "intensity")
    assert bricks_of(default) == bricks_of(stores[choices[0]])
    assert bricks_of(stores[choices[0]]) != bricks_of(stores[choices[1]])
    refused = svx("convert", volume, tmp_path / "refused.svx", "--kind", "intensity", option, refused_choice,
                  check=False)
    assert refused.returncode != 0 and option in refused.stderr
    assert not (tmp_path / "refused.svx").exists()


def test_plane_placement_is_chosen_and_recorded(tmp_path):
    """--plane-placement: volume (the default) or the paper's barycentres; the planes differ."""
    check_fit_choice(tmp_path, "--plane-placement", "plane_placement", ("volume", "barycentres"),
                     "planes placed by %s", "middle")


def test_intensity_value_is_chosen_and_recorded(tmp_path):
    """--intensity-value: the clusters' means (the default) or medians; the values differ."""
    check_fit_choice(tmp_path, "--intensity-value", "intensity_value", ("mean", "median"),
                     "values the clusters' %ss", "mode")


def test_streamed_metaimage_equals_the_whole_volume(tmp_path):
    # An uncompressed .mhd streams through vtkImageReader; the .vti is read whole.
    svx("generate", "phantom", tmp_path / "head.mhd", "--size", "48")
    svx("generate", "phantom", tmp_path / "head.vti", "--size", "48")
    assert (tmp_path / "head.raw").stat().st_size == 48 ** 3
    for name in ("head.mhd", "head.vti"):
        svx("convert", tmp_path / name, tmp_path / (name + ".svx"), "--kind", "intensity", "--brick", "8",
            "--baselines")
    assert bricks_of(tmp_path / "head.mhd.svx") == bricks_of(tmp_path / "head.vti.svx")
    # Labels, whose coarse levels come from statistics kept between the slabs.
    svx("generate", "shapes", tmp_path / "shapes.mhd", "--size", "48")
    svx("generate", "shapes", tmp_path / "shapes.vti", "--size", "48")
    for name in ("shapes.mhd", "shapes.vti"):
        svx("convert", tmp_path / name, tmp_path / (name + ".svx"), "--kind", "labels", "--brick", "4")
    assert bricks_of(tmp_path / "shapes.mhd.svx") == bricks_of(tmp_path / "shapes.vti.svx")


def test_block_size_and_resample(shapes, tmp_path):
    store = tmp_path / "coarse.svx"
    svx("convert", shapes, store, "--kind", "labels", "--block", "4", "--overlap", "1", "--brick", "4",
        "--baselines")
    info = json.loads(svx("info", store, "--json").stdout)
    assert info["levels"][0]["dims"] == [10, 10, 10]
    assert info["levels"][0]["level"] == 2
    assert info["levels"][0]["bricks"] == 27
    out = tmp_path / "back.mha"
    svx("resample", store, out, "--rate", "2")
    image = json.loads(svx("info", out, "--json").stdout)
    assert image["format"] == "image" and image["dims"] == [80, 80, 80]
    for mode, level in (("nearest", 0), ("linear", 3), ("split", 4)):
        svx("resample", store, tmp_path / "l.vti", "--mode", mode, "--level", level)
        assert json.loads(svx("info", tmp_path / "l.vti", "--json").stdout)["dims"] == [40, 40, 40]
    missing = svx("resample", store, tmp_path / "x.vti", "--level", "1", check=False)
    assert missing.returncode == 1 and "no split level 1" in missing.stderr
    # The levels there are, named; a pyramid the store was not built with, so said.
    assert "its split levels: 2 to " in missing.stderr, missing.stderr
    above = svx("resample", store, tmp_path / "x.vti", "--mode", "nearest", "--level", "9", check=False)
    assert above.returncode == 1 and "its nearest levels: 0 to " in above.stderr, above.stderr
    plain = tmp_path / "plain.svx"
    svx("convert", shapes, plain, "--kind", "labels", "--brick", "4")
    none = svx("resample", plain, tmp_path / "x.vti", "--mode", "linear", "--level", "0", check=False)
    assert none.returncode == 1 and "Baselines on" in none.stderr, none.stderr


def test_info_of_a_plain_volume(shapes):
    info = json.loads(svx("info", shapes, "--json").stdout)
    assert info["dims"] == [40, 40, 40] and info["kind"] is None and info["levels"] == []


def test_missing_input_is_a_clear_error(tmp_path):
    result = svx("convert", tmp_path / "nope.mha", tmp_path / "x.svx", "--kind", "labels", check=False)
    assert result.returncode == 1
    assert "no such file" in result.stderr
    assert not (tmp_path / "x.svx").exists()


def test_garbage_input_is_a_clear_error(tmp_path):
    bad = tmp_path / "bad.mha"
    bad.write_text("this is not a MetaImage header\n")
    result = svx("convert", bad, tmp_path / "x.svx", "--kind", "intensity", check=False)
    assert result.returncode == 1
    assert "cannot read" in result.stderr and "Traceback" not in result.stderr


def test_bad_option_values_are_usage_errors(shapes, tmp_path):
    assert svx("convert", shapes, tmp_path / "x.svx", "--kind", "colour", check=False).returncode == 2
    assert svx("convert", shapes, tmp_path / "x.svx", "--kind", "labels", "--block", "0",
               check=False).returncode == 2
    assert svx("convert", shapes, tmp_path / "x.svx", check=False).returncode == 2


def test_never_overwrites_a_file_that_is_not_a_store(shapes, tmp_path):
    precious = tmp_path / "notes.txt"
    precious.write_text("keep me")
    result = svx("convert", shapes, precious, "--kind", "labels", check=False)
    assert result.returncode == 1 and "not overwriting" in result.stderr
    assert precious.read_text() == "keep me"
    # --force is the user saying otherwise.
    svx("convert", shapes, precious, "--kind", "labels", "--force")
    assert json.loads(svx("info", precious, "--json").stdout)["complete"] is True


def test_corrupted_store_is_reported(shapes, tmp_path):
    store = tmp_path / "s.svx"
    svx("convert", shapes, store, "--kind", "labels")
    with sqlite3.connect(store) as db:
        db.execute("UPDATE meta SET value = '7' WHERE key = 'schema_version'")
    result = svx("info", store, check=False)
    assert result.returncode == 1 and "schema version 7" in result.stderr
    data = store.read_bytes()
    store.write_bytes(data[: len(data) // 3])
    result = svx("resample", store, tmp_path / "out.vti", check=False)
    assert result.returncode == 1 and str(store) in result.stderr


def test_demo_reports_what_was_kept(tmp_path):
    reports = json.loads(svx("demo", "--size", "32", "--output-dir", tmp_path, "--json").stdout)
    assert [r["name"] for r in reports] == ["shapes", "phantom"]
    assert [r["kind"] for r in reports] == ["labels", "intensity"]
    assert reports[0]["conversion"]["agreement"] > 0.95
    assert (tmp_path / "shapes.svx").exists() and (tmp_path / "phantom.svx").exists()
