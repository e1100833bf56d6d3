"""The splitvoxel Python package: import after vtk, convert, resample, sample a transfer function."""

import math

import numpy as np
import pytest
import vtk
from vtkmodules.util import numpy_support

import splitvoxel


def image_from(values, name="values"):
    """A vtkImageData holding a (z, y, x) numpy array as point scalars."""
    image = vtk.vtkImageData()
    nz, ny, nx = values.shape
    image.SetDimensions(nx, ny, nz)
    array = numpy_support.numpy_to_vtk(values.ravel(), deep=True)
    array.SetName(name)
    image.GetPointData().SetScalars(array)
    return image


def scalars_of(image):
    dims = image.GetDimensions()
    values = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    return values.reshape(dims[2], dims[1], dims[0])


def half_space_labels(shape=(30, 34, 38)):
    z, y, x = np.indices(shape) + 0.5
    return np.where(0.3 * x + 0.5 * y + 0.8 * z > 25.0, 7, 2).astype(np.uint8)


def test_convert_and_resample_labels():
    labels = half_space_labels()
    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputData(image_from(labels))
    converter.SetKindToLabels()
    resampler = splitvoxel.vtkSplitVoxelResampler()
    resampler.SetInputConnection(converter.GetOutputPort())
    resampler.Update()

    out = converter.GetOutput()
    assert isinstance(out, splitvoxel.vtkSplitVoxelImageData)
    assert out.GetKind() == "labels"
    assert out.GetNumberOfLevels() == 1
    assert out.GetLevelNumber(0) == 1
    dims = [0, 0, 0]
    out.GetLevelDimensions(1, dims)
    assert dims == [19, 17, 15]
    # Blocks whose own voxels hold both labels, counted by brute force, are the split ones.
    blocks = labels.reshape(15, 2, 17, 2, 19, 2)
    mixed = (blocks.min(axis=(1, 3, 5)) != blocks.max(axis=(1, 3, 5))).sum()
    assert out.GetSplitFraction(1) * 15 * 17 * 19 == pytest.approx(mixed, abs=0.5)

    back = scalars_of(resampler.GetOutput())
    assert back.dtype == np.uint8
    assert set(np.unique(back)) <= {2, 7}
    assert (back == labels).mean() > 0.99


def test_resampling_rate_and_level_errors():
    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputData(image_from(half_space_labels((8, 8, 8))))
    converter.SetKindToLabels()
    resampler = splitvoxel.vtkSplitVoxelResampler()
    resampler.SetInputConnection(converter.GetOutputPort())
    resampler.SetSamplingRate(2)
    resampler.Update()
    assert resampler.GetOutput().GetDimensions() == (16, 16, 16)
    assert resampler.GetOutput().GetSpacing() == (0.5, 0.5, 0.5)

    errors = []
    resampler.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    resampler.GetExecutive().AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    resampler.SetLevel(2)
    resampler.Update()
    assert errors, "a level that does not exist must be reported"


def test_noisy_intensities_keep_the_two_materials():
    rng = np.random.default_rng(3)
    z, y, x = np.indices((32, 32, 32)) + 0.5
    clean = np.where(x + 0.5 * y > 20.0, 180.0, 60.0)
    noisy = np.clip(clean + rng.normal(0.0, 6.0, clean.shape), 0, 255).astype(np.uint8)

    def error_of(overlap):
        converter = splitvoxel.vtkSplitVoxelConverter()
        converter.SetInputData(image_from(noisy))
        converter.SetKindToIntensity()
        if overlap is not None:
            converter.SetOverlap(overlap)
        converter.SetNumberOfThreads(2)
        resampler = splitvoxel.vtkSplitVoxelResampler()
        resampler.SetInputConnection(converter.GetOutputPort())
        resampler.Update()
        return np.abs(scalars_of(resampler.GetOutput()).astype(float) - clean).mean()

    # The representation denoises: it is closer to the clean volume than the input is, and the
    # paper's wider window (M = 2) averages more voxels than the default (M = 1).
    noise = np.abs(noisy - clean).mean()
    default, wide = error_of(None), error_of(2)
    assert default < 0.7 * noise and default < 6.0
    assert wide < 0.6 * noise and wide < default


def test_copies_carry_the_split_voxels():
    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputData(image_from(half_space_labels((10, 10, 10))))
    converter.SetKindToLabels()
    converter.Update()
    copy = splitvoxel.vtkSplitVoxelImageData()
    copy.ShallowCopy(converter.GetOutput())
    assert copy.HasSplitVoxels()
    assert copy.GetSplitFraction(1) == converter.GetOutput().GetSplitFraction(1)


def test_octree_store_reader_and_writer(tmp_path):
    z, y, x = np.indices((40, 36, 44))
    labels = np.where((x - 20) ** 2 + (y - 18) ** 2 + (z - 22) ** 2 < 150, 5, 1).astype(np.uint8)
    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputData(image_from(labels))
    converter.SetKindToLabels()
    converter.SetBrickSize(4)
    converter.BaselinesOn()
    converter.Update()
    memory = converter.GetOutput()
    assert [memory.GetLevelNumber(i) for i in range(memory.GetNumberOfLevels())] == [1, 2, 3, 4]
    assert memory.HasBaselines() and memory.GetFileName() == ""

    writer = splitvoxel.vtkSplitVoxelWriter()
    writer.SetInputData(memory)
    writer.SetFileName(str(tmp_path / "ball.svx"))
    writer.Write()
    reader = splitvoxel.vtkSplitVoxelReader()
    reader.SetFileName(str(tmp_path / "ball.svx"))
    reader.Update()
    stored = reader.GetOutput()
    assert stored.GetFileName() == str(tmp_path / "ball.svx")
    assert stored.GetDimensions() == (44, 36, 40)
    for level in (1, 2, 3, 4):
        assert stored.GetSplitFraction(level) == memory.GetSplitFraction(level)

    # Every representation and level resamples onto the input grid; the linear pyramid at level
    # 0 is the input itself.
    for representation, level in ((0, 3), (1, 2), (2, 0)):
        resampler = splitvoxel.vtkSplitVoxelResampler()
        resampler.SetInputConnection(reader.GetOutputPort())
        resampler.SetRepresentation(representation)
        resampler.SetLevel(level)
        resampler.Update()
        back = scalars_of(resampler.GetOutput())
        assert back.shape == labels.shape
        if level == 0:
            assert (back == labels).all()
        else:
            assert 0.9 < (back == labels).mean() < 1.0


def test_multicomponent_input_is_refused():
    image = vtk.vtkImageData()
    image.SetDimensions(4, 4, 4)
    array = vtk.vtkFloatArray()
    array.SetNumberOfComponents(3)
    array.SetNumberOfTuples(64)
    array.Fill(0.0)
    image.GetPointData().SetScalars(array)
    converter = splitvoxel.vtkSplitVoxelConverter()
    messages = []
    converter.AddObserver("ErrorEvent", lambda obj, event: messages.append(event))
    converter.GetExecutive().AddObserver("ErrorEvent", lambda obj, event: messages.append(event))
    converter.SetInputData(image)
    converter.Update()
    assert messages
    assert not converter.GetOutput().HasSplitVoxels()


def test_transfer_function_extinction():
    labels = np.full((8, 8, 8), 2, dtype=np.uint8)
    labels[:, :, 4:] = 7
    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputData(image_from(labels))
    converter.SetKindToLabels()
    converter.Update()
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(2, 0.2)
    opacity.AddPoint(7, 0.9)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(0.5)
    table = splitvoxel.vtkSplitVoxelTransferFunction()
    assert table.Sample(prop, converter.GetOutput())
    assert table.GetNumberOfCodes() == 2
    assert [table.GetValue(c) for c in range(2)] == [2.0, 7.0]
    assert table.GetExtinction(0) == pytest.approx(-math.log(0.8) / 0.5, rel=1e-6)
    assert table.GetExtinction(1) == pytest.approx(-math.log(0.1) / 0.5, rel=1e-6)
