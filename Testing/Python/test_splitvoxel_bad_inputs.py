"""Bad input at the VTK layer: each filter answers with a VTK error naming the problem and an
empty output, and the mapper with an error and no picture; none crashes or hangs."""

import shutil
import sqlite3

import numpy as np
import pytest
import vtk
from vtkmodules.util import numpy_support

import splitvoxel


def image_of(values, components=1):
    image = vtk.vtkImageData()
    nz, ny, nx = values.shape[:3]
    image.SetDimensions(nx, ny, nz)
    array = numpy_support.numpy_to_vtk(values.reshape(-1, components) if components > 1 else values.ravel(),
                                       deep=True)
    array.SetName("values")
    image.GetPointData().SetScalars(array)
    return image


class Errors:
    """Collects the error messages of an algorithm and of its executive."""

    def __init__(self, *objects):
        self.messages = []
        for o in objects:
            o.AddObserver("ErrorEvent", self.collect)
            if hasattr(o, "GetExecutive"):
                o.GetExecutive().AddObserver("ErrorEvent", self.collect)

    def collect(self, obj, event, text=None):
        self.messages.append(str(text))

    collect.CallDataType = vtk.VTK_STRING

    def text(self):
        return "\n".join(self.messages)


def ball(shape=(16, 16, 16), dtype=np.uint8):
    z, y, x = np.indices(shape)
    return np.where((x - 8) ** 2 + (y - 8) ** 2 + (z - 8) ** 2 < 25, 3, 1).astype(dtype)


CONVERTER_CASES = {
    "three components": (lambda: image_of(np.zeros((4, 4, 4, 3), np.uint8).reshape(4, 4, 4, 3), 3), "3 components"),
    "64-bit integers": (lambda: image_of(ball(dtype=np.int64)), "not supported"),
    "NaN": (lambda: image_of(np.where(ball() > 1, np.nan, 0.0).astype(np.float32)), "a NaN at voxel"),
    "no scalars": (lambda: vtk.vtkImageData(), "empty"),
    "too many labels": (lambda: image_of(np.arange(70000, dtype=np.int32).reshape(1, 1, 70000)), "65536"),
}


@pytest.mark.parametrize("case", sorted(CONVERTER_CASES))
def test_converter_refuses_bad_volumes(case):
    make, fragment = CONVERTER_CASES[case]
    converter = splitvoxel.vtkSplitVoxelConverter()
    errors = Errors(converter)
    converter.SetInputData(make())
    converter.SetKindToLabels() if case != "NaN" else converter.SetKindToIntensity()
    converter.Update()
    assert fragment in errors.text(), errors.text()
    assert not converter.GetOutput().HasSplitVoxels()


def test_edge_case_extents_convert():
    for shape in ((1, 1, 1), (1, 8, 8), (13, 9, 7)):
        converter = splitvoxel.vtkSplitVoxelConverter()
        errors = Errors(converter)
        converter.SetInputData(image_of(ball(shape)))
        converter.SetKindToLabels()
        converter.SetBrickSize(4)
        converter.Update()
        assert not errors.messages, errors.text()
        assert converter.GetOutput().HasSplitVoxels()
        assert converter.GetOutput().GetDimensions() == shape[::-1]


@pytest.fixture(scope="module")
def good_store(tmp_path_factory):
    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputData(image_of(ball((24, 24, 24))))
    converter.SetKindToLabels()
    converter.SetBrickSize(4)
    path = tmp_path_factory.mktemp("stores") / "ball.svx"
    converter.SetFileName(str(path))
    converter.Update()
    assert converter.GetOutput().HasSplitVoxels()
    return path


def damage(path, statement):
    with sqlite3.connect(path) as db:
        db.executescript(statement)


READER_CASES = {
    "missing": (lambda p: p.unlink(), "no such file"),
    "zero-length": (lambda p: p.write_bytes(b""), "empty"),
    "not SQLite": (lambda p: p.write_text("hello"), "not an SQLite file"),
    "truncated": (lambda p: p.write_bytes(p.read_bytes()[:-100]), "truncated"),
    "wrong schema": (lambda p: damage(p, "UPDATE meta SET value = '9' WHERE key = 'schema_version'"),
                     "schema version 9"),
    "damaged metadata": (lambda p: damage(p, "UPDATE meta SET value = '8' WHERE key = 'brick_size'"),
                         "metadata is damaged"),
}


@pytest.mark.parametrize("case", sorted(READER_CASES))
def test_reader_refuses_bad_stores(case, good_store, tmp_path):
    path = tmp_path / "copy.svx"
    shutil.copyfile(good_store, path)
    change, fragment = READER_CASES[case]
    change(path)
    reader = splitvoxel.vtkSplitVoxelReader()
    errors = Errors(reader)
    reader.SetFileName(str(path))
    reader.Update()
    assert fragment in errors.text(), errors.text()
    assert not reader.GetOutput().HasSplitVoxels()
    assert not reader.CanReadFile(str(path))


def test_mapper_reports_a_damaged_brick(good_store, tmp_path):
    """The metadata is intact, so the reader opens the store; the brick is read when drawn."""
    path = tmp_path / "copy.svx"
    shutil.copyfile(good_store, path)
    damage(path, "UPDATE bricks SET max_code = max_code + 1 WHERE level = 1 AND bx = 1 AND by = 1 AND bz = 1")
    reader = splitvoxel.vtkSplitVoxelReader()
    reader.SetFileName(str(path))
    mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(vtk.vtkVolumeProperty())
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    renderer.ResetCamera()
    errors = Errors(mapper)
    image = vtk.vtkImageData()
    assert not mapper.RenderToImage(renderer, volume, 16, 12, image)
    assert "split brick (level 1; 1, 1, 1) is damaged" in errors.text(), errors.text()


def test_writer_refuses_bad_destinations(good_store, tmp_path):
    reader = splitvoxel.vtkSplitVoxelReader()
    reader.SetFileName(str(good_store))
    (tmp_path / "folder.svx").mkdir()
    precious = tmp_path / "notes.svx"
    precious.write_text("keep me")
    for target, fragment in ((tmp_path / "folder.svx", "is a folder"),
                             (tmp_path / "missing" / "x.svx", "does not exist"),
                             (precious, "not a split-voxel store")):
        writer = splitvoxel.vtkSplitVoxelWriter()
        errors = Errors(writer)
        writer.SetInputConnection(reader.GetOutputPort())
        writer.SetFileName(str(target))
        writer.Write()
        assert fragment in errors.text(), (target, errors.text())
    assert precious.read_text() == "keep me"
