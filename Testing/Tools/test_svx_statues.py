"""svx statues: the scanned meshes of ../shared/data (skipped when absent) standing on a floor,
one label each, streamed into a store: every statue labelled, the closed ones classified
exactly, the store checked brick by brick and resumable, the same labels as an OpenVDB file,
the planes measured against the meshes' triangles;
a folder without the meshes is a clear error that writes nothing."""

import json
import os

import pytest

from svxcli import svx

DATA = os.environ.get("SVX_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))
CLOSED = {"happy buddha", "lucy", "armadillo", "nefertiti", "dragon", "horse"}


@pytest.mark.skipif(not os.path.isdir(os.path.join(DATA, "mesh_stanford_dragon")), reason="no meshes in " + DATA)
def test_the_statue_scene(tmp_path):
    store, vdb = tmp_path / "statues.svx", tmp_path / "statues.vdb"
    report = json.loads(svx("statues", store, "--size", "128", "--meshes", DATA, "--vdb", vdb, "--normal-error",
                            "2000", "--json").stdout)
    statues = report["statues"]
    assert [s["label"] for s in statues] == list(range(1, 15)) and statues[0]["name"] == "floor"
    assert all(s["voxels"] > 0 for s in statues), [s["name"] for s in statues if s["voxels"] == 0]
    assert {s["name"] for s in statues if s.get("closed")} == CLOSED
    assert report["label_count"] == 15  # and the background
    assert report["dims"][0] == 128 and report["dims"][2] <= 128
    assert 0 < report["vdb_bytes"] and vdb.exists()
    assert report["conversion"]["outcome"] == "converted"
    # Planes against the meshes' triangles: every split level measured, at most 90 degrees off
    # (unoriented), and far from random planes (whose mean would be about 57 degrees).
    errors = report["plane_normal_error"]
    assert [e["level"] for e in errors] == [level["level"] for level in report["levels"]]
    for e in errors:
        assert e["sampled"] > 100 and 0 < e["median_degrees"] <= e["p95_degrees"] <= 90, e
        assert e["mean_degrees"] < 40, e
    svx("info", store, "--check")
    again = json.loads(svx("statues", store, "--size", "128", "--meshes", DATA, "--json").stdout)
    assert again["conversion"]["outcome"] == "up to date"
    # The closed meshes' own planes: the same store again, converted anew, its planes nearer the
    # meshes' at the finest level.
    surface = json.loads(svx("statues", store, "--size", "128", "--meshes", DATA, "--planes", "surface",
                             "--normal-error", "2000", "--json").stdout)
    assert surface["conversion"]["outcome"] == "converted"
    assert surface["plane_normal_error"][0]["mean_degrees"] < errors[0]["mean_degrees"]


def test_missing_meshes_are_a_clear_error(tmp_path):
    r = svx("statues", tmp_path / "s.svx", "--size", "32", "--meshes", tmp_path / "nowhere", check=False)
    assert r.returncode == 1 and "is missing" in r.stderr and "--meshes" in r.stderr
    assert not (tmp_path / "s.svx").exists()


@pytest.mark.skipif(not os.path.isdir(os.path.join(DATA, "mesh_stanford_dragon")), reason="no meshes in " + DATA)
@pytest.mark.parametrize("damage", ["garbage", "empty"])
def test_an_unreadable_mesh_is_a_clear_error(tmp_path, damage):
    meshes = tmp_path / "meshes"
    for folder in os.listdir(DATA):
        if folder.startswith("mesh_"):
            (meshes / folder).mkdir(parents=True)
            for name in os.listdir(os.path.join(DATA, folder)):
                (meshes / folder / name).symlink_to(os.path.join(DATA, folder, name))
    dragon = meshes / "mesh_stanford_dragon" / "dragon.obj"
    dragon.unlink()
    dragon.write_text("this is not a mesh\n" if damage == "garbage" else "")
    r = svx("statues", tmp_path / "s.svx", "--size", "32", "--meshes", meshes, check=False)
    assert r.returncode == 1 and "dragon.obj" in r.stderr, r.stderr
    assert not (tmp_path / "s.svx").exists()
