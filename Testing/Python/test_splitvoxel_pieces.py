"""A store in pieces for the ranks of a parallel server (issue 29): vtkSplitVoxelReader asked
for piece i of n gives a box of whole bricks, balanced by what the bricks hold; each piece drawn
alone by vtkSplitVoxelVolumeMapper, and the pieces composited front to back, is the picture of
the whole store, without a seam where the pieces meet."""

import functools

import numpy as np
import vtk
from vtkmodules.util import numpy_support

import splitvoxel
from test_splitvoxel_conformance import graded_ball, image_of, ramp_property

SIZE = (160, 120)


def store_of(image, path):
    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputData(image)
    converter.SetKindToIntensity()
    converter.SetBrickSize(8)
    writer = splitvoxel.vtkSplitVoxelWriter()
    writer.SetInputConnection(converter.GetOutputPort())
    writer.SetFileName(str(path))
    writer.Write()
    return str(path)


def piece(path, i=0, n=1):
    reader = splitvoxel.vtkSplitVoxelReader()
    reader.SetFileName(path)
    reader.UpdatePiece(i, n, 0)
    data = splitvoxel.vtkSplitVoxelImageData()
    data.ShallowCopy(reader.GetOutput())
    return data


def box_of(data):
    lo, hi = [0, 0, 0], [0, 0, 0]
    data.GetPiece(lo, hi)
    return lo, hi


class View:
    """One renderer, camera and mapper for the whole store and each of its pieces."""

    def __init__(self, whole, prop):
        self.renderer = vtk.vtkRenderer()
        self.volume = vtk.vtkVolume()
        self.volume.SetProperty(prop)
        self.mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
        self.mapper.SetInputData(whole)  # its bounds set the camera's clipping range
        self.volume.SetMapper(self.mapper)
        self.renderer.AddVolume(self.volume)
        self.renderer.ResetCamera(whole.GetBounds())
        camera = self.renderer.GetActiveCamera()
        camera.Azimuth(35)
        camera.Elevation(25)
        self.renderer.ResetCameraClippingRange()
        origin, spacing = np.array(whole.GetOrigin()), np.array(whole.GetSpacing())
        self.eye = (np.array(camera.GetPosition()) - origin) / spacing  # in voxels

    def rgba(self, data):
        self.mapper.SetInputData(data)
        out = vtk.vtkImageData()
        assert self.mapper.RenderToImage(self.renderer, self.volume, SIZE[0], SIZE[1], out)
        values = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("RGBA"))
        return values.reshape(SIZE[1], SIZE[0], 4).astype(float), self.mapper.GetLastCutBricks()

    def front_to_back(self, boxes):
        """The pieces' order from the eye: of two boxes, the one on the eye's side of a plane
        between them first (the boxes of a k-d split are separated by such planes)."""
        def compare(a, b):
            (alo, ahi), (blo, bhi) = boxes[a], boxes[b]
            for axis in range(3):
                if ahi[axis] <= blo[axis]:
                    return -1 if self.eye[axis] < ahi[axis] - 0.5 else 1
                if bhi[axis] <= alo[axis]:
                    return 1 if self.eye[axis] < bhi[axis] - 0.5 else -1
            return 0
        return sorted(range(len(boxes)), key=functools.cmp_to_key(compare))


def test_pieces_cover_the_store_once_in_whole_bricks(tmp_path):
    path = store_of(graded_ball(), tmp_path / "ball.svx")
    whole = piece(path)
    assert not whole.IsPiece() and box_of(whole) == ([0, 0, 0], list(whole.GetDimensions()))
    dims = whole.GetDimensions()
    for n in (2, 3, 5):
        owners = np.zeros(dims[::-1], dtype=int)
        for i in range(n):
            data = piece(path, i, n)
            assert data.IsPiece()
            lo, hi = box_of(data)
            # Whole bricks of the finest split level (8 cells of 2 voxels), and the piece's extent.
            assert all(v % 16 == 0 for v in lo) and all(v % 16 == 0 or v == d for v, d in zip(hi, dims))
            assert data.GetExtent() == (lo[0], hi[0] - 1, lo[1], hi[1] - 1, lo[2], hi[2] - 1)
            owners[lo[2]:hi[2], lo[1]:hi[1], lo[0]:hi[0]] += 1
        assert (owners == 1).all(), n

    # What a piece's mapper draws, and reports as its bounds to the compositing: out to half-way
    # between its voxels and its neighbour's, so that no pixel between the pieces is left out.
    first, second = piece(path, 0, 2), piece(path, 1, 2)
    (lo, hi), spacing, origin = box_of(first), whole.GetSpacing(), whole.GetOrigin()
    axis = next(a for a in range(3) if hi[a] < dims[a])
    bounds = [0.0] * 6
    first.GetPieceBounds(bounds)
    assert np.isclose(bounds[2 * axis + 1], origin[axis] + (hi[axis] - 0.5) * spacing[axis])
    second.GetPieceBounds(bounds)
    assert np.isclose(bounds[2 * axis], origin[axis] + (hi[axis] - 0.5) * spacing[axis])
    assert np.allclose(bounds[2 * axis + 1], whole.GetBounds()[2 * axis + 1])
    mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
    mapper.SetInputData(second)
    assert np.allclose(mapper.GetBounds(), bounds)


def test_pieces_composited_front_to_back_are_the_whole_picture(tmp_path):
    # The ball crosses every boundary between the pieces; shaded, so that gradients read across
    # the boundaries count too.
    ball = graded_ball()
    path = store_of(ball, tmp_path / "ball.svx")
    whole = piece(path)
    view = View(whole, ramp_property(ball, shade=True))
    reference, whole_bricks = view.rgba(whole)
    assert reference[..., 3].max() > 0.5, "the ball fills much of the view"
    for n in (2, 3, 4):
        pieces = [piece(path, i, n) for i in range(n)]
        boxes = [box_of(p) for p in pieces]
        composite = np.zeros_like(reference)
        for i in view.front_to_back(boxes):
            rgba, bricks = view.rgba(pieces[i])
            assert bricks < whole_bricks, "a piece draws only its part of the octree"
            composite += (1.0 - composite[..., 3:4]) * rgba
        difference = np.abs(composite - reference) * 255.0
        print("%d pieces: mean difference %.4f, largest %.2f of 255" % (n, difference.mean(), difference.max()))
        assert difference.mean() <= 1.0, n
        assert difference.max() <= 4.0, (n, "a seam where the pieces meet")


def test_pieces_share_the_detail_and_an_empty_piece_draws_nothing(tmp_path):
    # All the detail in the upper half along x, nothing in the lower half: both of two pieces
    # take part of the detailed half, rather than one piece all of it.
    z, y, x = np.indices((64, 64, 64)).astype(np.float32)
    r = np.sqrt((x - 48.0) ** 2 + (y - 32.0) ** 2 + (z - 32.0) ** 2)
    detail = np.where((x >= 32) & (r < 15), 120 + 100 * np.sin(x / 2.0) * np.cos(y / 3.0), 0.0)
    path = store_of(image_of(detail), tmp_path / "half.svx")
    boxes = [box_of(piece(path, i, 2)) for i in range(2)]
    assert all(hi[0] > 32 for lo, hi in boxes), boxes
    # A store of one brick in two pieces: the second is empty, and is drawn as nothing.
    small = path = store_of(image_of(np.full((16, 16, 16), 200.0)), tmp_path / "one.svx")
    first, second = piece(small, 0, 2), piece(small, 1, 2)
    assert box_of(first) == ([0, 0, 0], [16, 16, 16])
    lo, hi = box_of(second)
    assert any(h <= l for l, h in zip(lo, hi)) and second.GetNumberOfPoints() == 0
    view = View(first, ramp_property(first, shade=False))
    drawn, _ = view.rgba(first)
    nothing, _ = view.rgba(second)
    assert drawn[..., 3].max() > 0.1 and nothing.max() == 0.0
