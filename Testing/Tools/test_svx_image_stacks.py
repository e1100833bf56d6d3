"""Image stacks (TIFF or PNG slices) as volumes: slices written by VTK's own writers read back
through vtkSplitVoxelImageStackReader (OpenImageIO) as the volume VTK wrote, by folder or by
pattern, whole or a few slices at a time; svx converts a stack into the same store as the
volume file, and writes one; gaps and odd slices are clear errors that write no store."""

import numpy as np
import pytest
import splitvoxel
import vtk
from vtk.util import numpy_support

from svxcli import svx


def values(image):
    return numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())


def volume(dims, dtype, seed=3):
    rng = np.random.default_rng(seed)
    info = np.iinfo(dtype)
    data = rng.integers(info.min, info.max, size=dims[::-1], endpoint=True).astype(dtype)
    image = vtk.vtkImageData()
    image.SetDimensions(*dims)
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(data.ravel(), deep=True))
    return image, data.ravel()


def write_slices(writer, image, folder, extension):
    folder.mkdir()
    writer.SetInputData(image)
    writer.SetFileDimensionality(2)
    writer.SetFilePrefix(str(folder / "slice"))
    writer.SetFilePattern("%s_%d." + extension)  # unpadded: slice_10 after slice_9
    writer.Write()


def stack_reader(source):
    reader = splitvoxel.vtkSplitVoxelImageStackReader()
    reader.SetFileName(str(source))
    return reader


def test_png_slices_vtk_wrote_read_back_as_the_volume(tmp_path):
    dims = (21, 13, 12)
    image, expected = volume(dims, np.uint8)
    folder = tmp_path / "slices"
    write_slices(vtk.vtkPNGWriter(), image, folder, "png")
    assert len(list(folder.iterdir())) == 12
    for source in (folder, folder / "slice_%d.png"):
        reader = stack_reader(source)
        reader.SetDataSpacing(0.5, 0.5, 2.0)
        reader.Update()
        out = reader.GetOutput()
        assert out.GetDimensions() == dims and reader.GetNumberOfSlices() == 12
        assert out.GetSpacing() == (0.5, 0.5, 2.0)
        assert values(out).dtype == np.uint8
        assert np.array_equal(values(out), expected)

    # A few slices at a time: only those are read.
    streamed = stack_reader(folder)
    streamed.UpdateExtent((2, 17, 0, 12, 9, 11))
    part = values(streamed.GetOutput()).reshape(3, 13, 16)
    assert np.array_equal(part, expected.reshape(12, 13, 21)[9:12, :, 2:18])


def test_a_multi_page_tiff_vtk_wrote_reads_back_as_the_volume(tmp_path):
    dims = (21, 13, 12)
    image, expected = volume(dims, np.uint16)
    writer = vtk.vtkTIFFWriter()  # a 3-D image: one file, a page per slice
    writer.SetInputData(image)
    writer.SetFileName(str(tmp_path / "volume.tif"))
    writer.Write()
    reader = stack_reader(tmp_path / "volume.tif")
    reader.Update()
    assert reader.GetOutput().GetDimensions() == dims
    assert values(reader.GetOutput()).dtype == np.uint16
    # vtkTIFFWriter stores y = 0 as each page's top row, under a top-left orientation tag: read
    # as an image (as vtkTIFFReader reads a 2-D TIFF, bottom row at y = 0), each page is flipped.
    flipped = expected.reshape(12, 13, 21)[:, ::-1, :].ravel()
    assert np.array_equal(values(reader.GetOutput()), flipped)
    page = vtk.vtkTIFFWriter()
    one = vtk.vtkExtractVOI()
    one.SetInputData(image)
    one.SetVOI(0, 20, 0, 12, 5, 5)
    page.SetInputConnection(one.GetOutputPort())
    page.SetFileName(str(tmp_path / "page5.tif"))
    page.Write()
    vtk_reader = vtk.vtkTIFFReader()
    vtk_reader.SetFileName(str(tmp_path / "page5.tif"))
    vtk_reader.Update()
    assert np.array_equal(values(vtk_reader.GetOutput()), flipped.reshape(12, 13 * 21)[5])


def test_svx_converts_a_stack_as_it_converts_the_volume(tmp_path):
    svx("generate", "phantom", tmp_path / "ph.mha", "--size", "40", "36", "28")
    (tmp_path / "stack").mkdir()
    svx("generate", "phantom", tmp_path / "stack" / "ph_%03d.tif", "--size", "40", "36", "28")
    assert len(list((tmp_path / "stack").iterdir())) == 28
    for source, name in ((tmp_path / "ph.mha", "file"), (tmp_path / "stack", "folder"),
                         (tmp_path / "stack" / "ph_%03d.tif", "pattern")):
        svx("convert", source, tmp_path / (name + ".svx"), "--kind", "intensity", "--brick", "8")
        svx("resample", tmp_path / (name + ".svx"), tmp_path / (name + ".vti"), "--level", "2")
    reader = vtk.vtkXMLImageDataReader()
    resampled = {}
    for name in ("file", "folder", "pattern"):
        reader.SetFileName(str(tmp_path / (name + ".vti")))
        reader.Update()
        resampled[name] = values(reader.GetOutput()).copy()
    assert np.array_equal(resampled["folder"], resampled["file"])
    assert np.array_equal(resampled["pattern"], resampled["file"])
    assert resampled["file"].std() > 0


def test_bad_stacks_are_clear_errors(tmp_path):
    def fails(source, words):
        r = svx("convert", source, tmp_path / "out.svx", "--kind", "labels", check=False)
        assert r.returncode == 1 and words in r.stderr, r.stderr
        assert not (tmp_path / "out.svx").exists()

    image, _ = volume((8, 8, 4), np.uint8)
    folder = tmp_path / "slices"
    write_slices(vtk.vtkPNGWriter(), image, folder, "png")
    (folder / "slice_2.png").unlink()
    fails(folder / "slice_%d.png", "slice 2 of")
    fails(tmp_path / "nothing_%04d.tif", "no file matches")
    (folder / "slice_2.png").write_bytes(b"not a png")
    fails(folder, "cannot read")
    empty = tmp_path / "empty"
    empty.mkdir()
    fails(empty, "holds no .tif")
    r = svx("generate", "phantom", tmp_path / "f_%d.png", "--size", "8", check=False)  # uint8: fine
    assert r.returncode == 0, r.stderr
    r = svx("generate", "shapes", tmp_path / "g_%d.jpg", "--size", "8", check=False)
    assert r.returncode == 1 and "written as .tif, .tiff or .png" in r.stderr
