"""OpenVDB in and out of svx: a level exported as a .vdb and converted back is the volume that
went in, voxel for voxel (labels as int32, intensities as floats); VTK's view of the .vdb
(vtkSplitVoxelVDBReader) is the same, whole or a sub-extent at a time; bad .vdb input and a
failed export are clear errors that leave no file."""

import numpy as np
import pytest
import splitvoxel
import vtk
from vtk.util import numpy_support

from svxcli import svx


def values(image):
    return numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())


def read_mha(path):
    reader = vtk.vtkMetaImageReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def vdb_reader(path, grid=""):
    reader = splitvoxel.vtkSplitVoxelVDBReader()
    reader.SetFileName(str(path))
    reader.SetGridName(grid)
    return reader


@pytest.mark.parametrize("volume,kind,grid,dtype", [("shapes", "labels", "labels", np.int32),
                                                    ("phantom", "intensity", "density", np.float32)])
def test_a_level_exported_and_converted_back_is_the_input(tmp_path, volume, kind, grid, dtype):
    source, store = tmp_path / "in.mha", tmp_path / "in.svx"
    svx("generate", volume, source, "--size", "40", "36", "28")
    svx("convert", source, store, "--kind", kind, "--brick", "8", "--baselines")
    exported = tmp_path / "level0.vdb"
    out = svx("export", store, exported, "--level", "0", "--mode", "nearest").stdout
    assert "40 x 36 x 28" in out

    original = read_mha(source)
    reader = vdb_reader(exported)  # the first float grid, or none for labels
    if kind == "labels":
        reader.SetGridName(grid)
    reader.Update()
    image = reader.GetOutput()
    assert image.GetDimensions() == original.GetDimensions()
    assert image.GetOrigin() == pytest.approx(original.GetOrigin())
    assert image.GetSpacing() == pytest.approx(original.GetSpacing())
    assert image.GetPointData().GetScalars().GetName() == grid
    assert values(image).dtype == dtype
    assert np.array_equal(values(image), values(original).astype(dtype))

    # A sub-extent (asked of a fresh reader: a loaded one holds the whole) is the same values.
    streamed = vdb_reader(exported, grid)
    streamed.UpdateExtent((3, 30, 5, 9, 11, 20))
    assert streamed.GetOutput().GetExtent() == (3, 30, 5, 9, 11, 20)
    part = values(streamed.GetOutput()).reshape(10, 5, 28)
    whole = values(image).reshape(28, 36, 40)
    assert np.array_equal(part, whole[11:21, 5:10, 3:31])

    # Through the converter and back out of the nearest pyramid's level 0: the input again.
    back, again = tmp_path / "back.svx", tmp_path / "back.mha"
    svx("convert", exported, back, "--kind", kind, "--grid", grid, "--brick", "8", "--baselines")
    svx("resample", back, again, "--mode", "nearest", "--level", "0")
    assert np.array_equal(values(read_mha(again)).astype(dtype), values(original).astype(dtype))


def test_a_split_level_exports_what_resample_gives(tmp_path):
    source, store = tmp_path / "in.mha", tmp_path / "in.svx"
    svx("generate", "shapes", source, "--size", "32")
    svx("convert", source, store, "--kind", "labels", "--brick", "8")
    svx("export", store, tmp_path / "l2.vdb", "--level", "2")
    svx("resample", store, tmp_path / "l2.mha", "--level", "2")
    reader = vdb_reader(tmp_path / "l2.vdb", "labels")
    reader.Update()
    resampled = values(read_mha(tmp_path / "l2.mha"))
    assert np.array_equal(values(reader.GetOutput()), resampled.astype(np.int32))
    assert len(np.unique(resampled)) > 3


def test_bad_vdb_input_is_a_clear_error(tmp_path):
    source, store = tmp_path / "in.mha", tmp_path / "in.svx"
    svx("generate", "shapes", source, "--size", "16")
    svx("convert", source, store, "--kind", "labels", "--brick", "8", "--baselines")
    labels = tmp_path / "labels.vdb"
    svx("export", store, labels, "--level", "0", "--mode", "nearest")

    def fails(*args):
        r = svx(*args, check=False)
        assert r.returncode == 1, r.stdout + r.stderr
        assert not (tmp_path / "out.svx").exists()
        return r.stderr

    assert "no float grid; its grids: 'labels' (int32)" in fails("convert", labels, tmp_path / "out.svx", "--kind", "labels")
    assert "no float grid" in fails("info", labels)
    assert "16 x 16 x 16 int32" in svx("info", labels, "--grid", "labels").stdout
    svx("render", labels, "--grid", "labels", "-o", tmp_path / "labels.png", "--size", "40x30")
    assert (tmp_path / "labels.png").stat().st_size > 0
    assert "no grid named 'nope'" in fails("convert", labels, tmp_path / "out.svx", "--kind", "labels", "--grid", "nope")
    assert "not one" in fails("convert", source, tmp_path / "out.svx", "--kind", "labels", "--grid", "labels")
    fake = tmp_path / "fake.vdb"
    fake.write_text("not a grid\n")
    assert "not an OpenVDB file" in fails("convert", fake, tmp_path / "out.svx", "--kind", "labels")
    assert "no such file" in fails("convert", tmp_path / "missing.vdb", tmp_path / "out.svx", "--kind", "labels")

    reader = vdb_reader(labels, "labels")
    reader.Update()
    known_class = reader.GetGridClass()
    assert known_class != ""  # "fog volume", "level set", "staggered" or "unknown"
    assert reader.CanReadFile(str(fake)) == 0 and reader.CanReadFile(str(labels)) == 1
    errors = vtk.vtkStringOutputWindow()
    vtk.vtkOutputWindow.SetInstance(errors)
    reader.SetFileName(str(fake))
    reader.Update()
    assert "not an OpenVDB file" in errors.GetOutput()
    # A failed read leaves nothing of the grid read before it.
    assert reader.GetGridClass() == "" and reader.GetBackground() == 0.0, known_class

    # An export into a folder that does not exist fails and leaves nothing behind.
    r = svx("export", store, tmp_path / "nowhere" / "out.vdb", "--level", "0", "--mode", "nearest", check=False)
    assert r.returncode == 1 and "cannot write" in r.stderr
    assert not (tmp_path / "nowhere").exists()
    assert [p.name for p in tmp_path.iterdir() if ".partial" in p.name] == []
