"""svx render: images, the id map, the JSON keys, frames, and clear errors."""

import json

import numpy as np
import pytest
from PIL import Image

from svxcli import svx


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    root = tmp_path_factory.mktemp("render")
    svx("generate", "shapes", root / "shapes.vti", "--size", "48")
    svx("convert", root / "shapes.vti", root / "shapes.svx", "--kind", "labels", "--brick", "8", "--baselines")
    return root


def test_json_report_and_frames(scene):
    out = scene / "a.png"
    report = json.loads(svx("render", scene / "shapes.svx", "-o", out, "--size", "301x300", "--frames", "4",
                            "--threads", "2", "--json").stdout)
    for key in ("render_ms_median", "cut_ms_median", "frames_ms", "cut_bricks", "cut_voxels", "bricks_touched",
                "threads"):
        assert key in report, key
    assert len(report["frames_ms"]) == 4
    assert report["threads"] == 2
    assert 0 < report["bricks_touched"] <= report["cut_bricks"]
    assert report["cut_voxels"] > 0
    image = np.asarray(Image.open(out))
    assert image.shape == (300, 301, 3)
    assert (image.max(axis=2) > 0).mean() > 0.05, "the shapes must show"


def test_same_image_for_any_thread_count(scene):
    svx("render", scene / "shapes.svx", "-o", scene / "t1.png", "--size", "97x61", "--threads", "1", "--azimuth", "30")
    svx("render", scene / "shapes.svx", "-o", scene / "t2.png", "--size", "97x61", "--threads", "2", "--azimuth", "30")
    assert (np.asarray(Image.open(scene / "t1.png")) == np.asarray(Image.open(scene / "t2.png"))).all()


def test_id_map_holds_the_first_opaque_label(scene):
    tf = scene / "box.json"
    tf.write_text(json.dumps({"unit_distance": 1.0, "labels": {"2": [0.2, 0.4, 1.0, 0.9]}}))
    svx("render", scene / "shapes.svx", "-o", scene / "box.png", "--tf", tf, "--id-map", scene / "box_ids.png",
        "--size", "121x97")
    ids = np.asarray(Image.open(scene / "box_ids.png"))
    assert ids.dtype == np.uint16 or ids.max() <= 65535
    assert set(np.unique(ids)) == {0, 3}, "only label 2 (stored as 3) is opaque"
    colour = np.asarray(Image.open(scene / "box.png")).max(axis=2)
    # Where the id map has a hit, the ray gathered at least half its opacity: the pixel is lit.
    assert (colour[ids == 3] > 0).mean() > 0.99


def test_modes_levels_and_exr(scene):
    for mode, level in (("split", 2), ("nearest", 0), ("linear", 1), ("split", 3)):
        report = json.loads(svx("render", scene / "shapes.svx", "-o", scene / ("%s%d.png" % (mode, level)), "--mode",
                                mode, "--level", level, "--size", "64x48", "--json").stdout)
        assert report["level"] == level
    svx("render", scene / "shapes.svx", "-o", scene / "f.exr", "--size", "32x24")
    assert (scene / "f.exr").read_bytes()[:4] == b"\x76\x2f\x31\x01"


def test_split_voxels_draw_the_input_level_of_a_store_with_baselines(scene, tmp_path):
    # Intensities close up: level-1 cells project larger than the tolerance, so split voxels
    # draw the store's input level as the trilinear pyramid draws its level 0; without it, the
    # split levels alone draw another picture.
    svx("generate", "phantom", tmp_path / "p.mhd", "--size", "48")
    store = tmp_path / "p.svx"
    svx("convert", tmp_path / "p.mhd", store, "--kind", "intensity", "--brick", "8", "--baselines")
    common = ["--size", "160x120", "--zoom", "3"]
    svx("render", store, "-o", tmp_path / "split.png", *common)
    svx("render", store, "-o", tmp_path / "levels.png", "--no-input-level", *common)
    svx("render", store, "-o", tmp_path / "linear.png", "--mode", "linear", "--level", "0", *common)
    split, levels, linear = (np.asarray(Image.open(tmp_path / n)).astype(int)
                             for n in ("split.png", "levels.png", "linear.png"))
    assert (linear.max(axis=2) > 0).mean() > 0.3, "the phantom must fill the view"
    assert np.abs(split - linear).max() <= 1
    assert (np.abs(levels - linear).max(axis=2) > 2).mean() > 0.01


def test_blend_modes(tmp_path):
    # Each blend mode draws its own picture; average and additive are gray levels.
    svx("generate", "phantom", tmp_path / "p.mhd", "--size", "32")
    pictures = {}
    for blend in ("composite", "maximum", "minimum", "average", "additive"):
        out = tmp_path / (blend + ".png")
        svx("render", tmp_path / "p.mhd", "--kind", "intensity", "-o", out, "--size", "64x48", "--blend", blend)
        pictures[blend] = np.asarray(Image.open(out)).astype(int)
    assert (pictures["composite"].max(axis=2) > 0).mean() > 0.1, "the phantom must show"
    for blend in ("maximum", "minimum", "average", "additive"):
        assert np.abs(pictures[blend] - pictures["composite"]).max() > 8, blend
    for blend in ("average", "additive"):
        picture = pictures[blend]
        assert (picture[:, :, 0] == picture[:, :, 1]).all() and (picture[:, :, 1] == picture[:, :, 2]).all(), blend
    r = svx("render", tmp_path / "p.mhd", "--kind", "intensity", "-o", tmp_path / "x.png", "--blend", "isosurface",
            check=False)
    assert r.returncode != 0 and "isosurface" in r.stderr


def test_volume_input_is_converted_in_memory(scene):
    report = json.loads(svx("render", scene / "shapes.vti", "--kind", "labels", "-o", scene / "v.png", "--size",
                            "64x48", "--json").stdout)
    assert report["cut_bricks"] > 0


def test_clear_errors(scene, tmp_path):
    store = scene / "shapes.svx"
    r = svx("render", store, "-o", tmp_path / "x.png", "--level", "0", check=False)
    assert r.returncode == 1 and "level 0" in r.stderr
    r = svx("render", store, "-o", tmp_path / "x.png", "--level", "9", check=False)
    assert r.returncode == 1 and "no split level 9" in r.stderr
    r = svx("render", store, "-o", tmp_path / "x.png", "--tf", tmp_path / "missing.json", check=False)
    assert r.returncode == 1 and "no such file" in r.stderr
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    r = svx("render", store, "-o", tmp_path / "x.png", "--tf", bad, check=False)
    assert r.returncode == 1 and "malformed" in r.stderr
    r = svx("render", store, "-o", tmp_path / "x.png", "--size", "800by600", check=False)
    assert r.returncode == 1 and "WIDTHxHEIGHT" in r.stderr
    svx("convert", scene / "shapes.vti", tmp_path / "plain.svx", "--kind", "labels")
    r = svx("render", tmp_path / "plain.svx", "-o", tmp_path / "x.png", "--mode", "nearest", check=False)
    assert r.returncode == 1 and "--baselines" in r.stderr
    r = svx("render", store, "-o", tmp_path / "nowhere" / "x.png", "--size", "8x8", check=False)
    assert r.returncode == 1 and "cannot write" in r.stderr


def test_budget_progressive_frames_and_coarsening(scene, tmp_path):
    """--budget and --progressive: the brick cache's report, the complete image the same for
    any budget that holds the cut and progressive or not, and a budget too small coarsened
    with a warning."""
    svx("generate", "phantom", tmp_path / "head.mhd", "--size", "96")
    svx("convert", tmp_path / "head.mhd", tmp_path / "head.svx", "--kind", "intensity", "--brick", "4")
    common = ["--size", "160x120", "--zoom", "2.5", "--json"]
    waited = json.loads(svx("render", tmp_path / "head.svx", "-o", tmp_path / "w.png", "--budget", "64",
                            *common).stdout)
    progressive = json.loads(svx("render", tmp_path / "head.svx", "-o", tmp_path / "p.png", "--budget", "64",
                                 "--progressive", *common).stdout)
    for key in ("budget_bytes", "resident_bytes_peak", "bricks_loaded", "bricks_evicted", "frames_until_complete",
                "complete", "first_frame_ms", "coarsened", "peak_rss_bytes"):
        assert key in waited, key
    assert waited["budget_bytes"] == 64 << 20 and 0 < waited["resident_bytes_peak"] <= 64 << 20
    assert waited["complete"] and waited["frames_until_complete"] == 1 and not waited["coarsened"]
    assert progressive["complete"] and progressive["frames_until_complete"] > 1, "a cold cache draws ancestors first"
    assert waited["bricks_loaded"] == progressive["bricks_loaded"] == waited["cut_bricks"] + 1  # and the root
    same = np.asarray(Image.open(tmp_path / "w.png"))
    assert (same == np.asarray(Image.open(tmp_path / "p.png"))).all()
    assert (same.max(axis=2) > 0).mean() > 0.2, "the head must show"

    small = svx("render", tmp_path / "head.svx", "-o", tmp_path / "s.png", "--budget", "1", *common)
    report = json.loads(small.stdout)
    assert report["coarsened"] and report["tolerance_used"] > 1.0 and report["complete"]
    assert report["resident_bytes_peak"] <= 1 << 20 and report["cut_bricks"] < waited["cut_bricks"]
    assert "does not fit the memory budget of 1 MiB" in small.stderr


def test_backends(scene, tmp_path):
    """--backend: cpu and auto draw the same picture and say where they ran; cuda without a
    device (or a build without CUDA) is a clear error that writes nothing, and with one draws
    the CPU's picture within 1/255."""
    store = scene / "shapes.svx"
    common = ["--size", "160x120", "--json"]
    cpu = json.loads(svx("render", store, "-o", tmp_path / "cpu.png", "--backend", "cpu", *common).stdout)
    auto = json.loads(svx("render", store, "-o", tmp_path / "auto.png", *common).stdout)
    assert cpu["backend"] == "cpu" and cpu["bytes_uploaded"] == 0 and cpu["device_name"] == ""
    assert auto["backend"] in ("cpu", "cuda")
    reference = np.asarray(Image.open(tmp_path / "cpu.png")).astype(int)
    r = svx("render", store, "-o", tmp_path / "cuda.png", "--backend", "cuda", *common, check=False)
    if auto["backend"] == "cpu":
        assert r.returncode == 1 and "CUDA" in r.stderr and "\n" == r.stderr[-1]
        assert not (tmp_path / "cuda.png").exists()
        assert (np.asarray(Image.open(tmp_path / "auto.png")).astype(int) == reference).all()
    else:
        assert r.returncode == 0, r.stderr
        report = json.loads(r.stdout)
        assert report["backend"] == "cuda" and report["bytes_uploaded"] > 0 and report["device_name"]
        assert np.abs(np.asarray(Image.open(tmp_path / "cuda.png")).astype(int) - reference).max() <= 1
