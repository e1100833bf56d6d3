"""vtkSplitVoxelVoxelizer: meshes into labels through OpenVDB. The real scanned meshes of
../shared/data (skipped when absent): each closed one holds, at 256 voxels along its longest
side, the volume vtkMassProperties gives within 1 % (lucy's thin wings: 1.4 % at 160, 0.6 % at
256, 0.3 % at 384), and its labels agree with
vtkSelectEnclosedPoints at random voxel centres away from the surface; the bunny's holes are
sealed by a wide enough closing. On generated spheres: slabs equal the whole, a transform moves the grid, the later mesh
wins, and bad meshes are clear errors."""

import os

import numpy as np
import pytest
import vtk
from vtkmodules.util import numpy_support

import splitvoxel

DATA = os.environ.get("SVX_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))
CLOSED = ["mesh_stanford_dragon/dragon.obj", "mesh_stanford_armadillo/armadillo.obj", "mesh_stanford_lucy/lucy.ply",
          "mesh_cyberware_horse/horse.ply", "mesh_nefertiti/nefertiti.obj"]
WITH_HOLES = ["mesh_stanford_bunny/bunny.ply"]


def read_mesh(relative):
    path = os.path.join(DATA, relative)
    if not os.path.exists(path):
        pytest.skip("%s is absent" % path)
    reader = {".obj": vtk.vtkOBJReader, ".ply": vtk.vtkPLYReader, ".vtp": vtk.vtkXMLPolyDataReader}[
        os.path.splitext(path)[1]]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def voxelize(*meshes, resolution=160, closing=None):
    voxelizer = splitvoxel.vtkSplitVoxelVoxelizer()
    for mesh in meshes:
        voxelizer.AddInputData(mesh)
    voxelizer.SetResolution(resolution)
    if closing:
        voxelizer.SetClosingRadius(closing)
    voxelizer.Update()
    return voxelizer, voxelizer.GetOutput()


def labels_of(image):
    nx, ny, nz = image.GetDimensions()
    return numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)


def mesh_volume(mesh):
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputData(mesh)
    mass = vtk.vtkMassProperties()
    mass.SetInputConnection(triangles.GetOutputPort())
    mass.Update()
    return mass.GetVolume()


@pytest.mark.parametrize("relative", CLOSED)
def test_a_closed_mesh_is_its_volume_and_its_points(relative):
    mesh = read_mesh(relative)
    voxelizer, image = voxelize(mesh, resolution=256)
    labels = labels_of(image)
    spacing = image.GetSpacing()[0]
    assert voxelizer.GetMeshClosed(0) and not voxelizer.GetMeshSurfaceOnly(0)
    ratio = (labels == 1).sum() * spacing**3 / mesh_volume(mesh)
    print("%s: %s voxels, volume %.4f of vtkMassProperties'" % (relative, image.GetDimensions(), ratio))
    assert abs(ratio - 1.0) <= 0.01
    # Voxel centres at random, further than a voxel from the surface.
    rng = np.random.default_rng(3)
    nx, ny, nz = image.GetDimensions()
    ijk = np.stack([rng.integers(0, n, 3000) for n in (nx, ny, nz)], axis=1)
    origin = np.array(image.GetOrigin())
    points = vtk.vtkPoints()
    distance = vtk.vtkImplicitPolyDataDistance()
    distance.SetInput(mesh)
    kept = []
    for i, j, k in ijk:
        p = origin + spacing * np.array([i, j, k])
        if abs(distance.EvaluateFunction(p)) > spacing:
            points.InsertNextPoint(p)
            kept.append((i, j, k))
    cloud = vtk.vtkPolyData()
    cloud.SetPoints(points)
    enclosed = vtk.vtkSelectEnclosedPoints()
    enclosed.SetInputData(cloud)
    enclosed.SetSurfaceData(mesh)
    enclosed.Update()
    inside = [enclosed.IsInside(n) for n in range(len(kept))]
    agree = sum(int(labels[k, j, i] == 1) == s for (i, j, k), s in zip(kept, inside))
    assert len(kept) > 1500 and any(inside)
    assert agree == len(kept), "%d of %d points disagree" % (len(kept) - agree, len(kept))


def test_the_bunny_is_sealed_once_the_closing_spans_its_holes():
    """The bunny's bottom holes: at 160 voxels a closing radius of 4 cannot seal them (surface
    only, with a warning); from 12 on it does, and the solid then barely grows (1.3 % from 12 to
    16), as a closing does once the holes are sealed and before it fills the concavities."""
    mesh = read_mesh(WITH_HOLES[0])
    small, _ = voxelize(mesh, closing=4)
    assert not small.GetMeshClosed(0) and small.GetMeshSurfaceOnly(0)
    sizes = []
    for radius in (12, 16):
        voxelizer, image = voxelize(mesh, closing=radius)
        assert voxelizer.GetMeshSealed(0) and not voxelizer.GetMeshSurfaceOnly(0)
        labels = labels_of(image)
        assert (labels == 1).sum() == voxelizer.GetMeshVoxels(0)
        sizes.append((labels == 1).sum())
    print("bunny: %d voxels at closing 12, %d at 16" % tuple(sizes))
    assert sizes[0] <= sizes[1] <= 1.03 * sizes[0]
    assert sizes[0] > 0.2 * labels.size


def sphere(centre, radius):
    source = vtk.vtkSphereSource()
    source.SetCenter(*centre)
    source.SetRadius(radius)
    source.SetThetaResolution(64)
    source.SetPhiResolution(64)
    source.Update()
    return source.GetOutput()


def test_slabs_transforms_and_overlaps():
    a, b = sphere((0, 0, 0), 10.0), sphere((8, 0, 0), 6.0)
    voxelizer, image = voxelize(a, b, resolution=48)
    whole = labels_of(image).copy()
    assert (whole == 2).sum() == voxelizer.GetMeshVoxels(1), "the later mesh wins where they overlap"
    assert 0 < (whole == 1).sum() < voxelizer.GetMeshVoxels(0)
    nx, ny, nz = image.GetDimensions()
    slabs = splitvoxel.vtkSplitVoxelVoxelizer()
    slabs.AddInputData(a)
    slabs.AddInputData(b)
    slabs.SetResolution(48)
    for z0 in range(0, nz, 7):
        z1 = min(z0 + 6, nz - 1)
        slabs.Modified()  # else a slab already held is not made again
        slabs.UpdateExtent((0, nx - 1, 0, ny - 1, z0, z1))
        assert slabs.GetOutput().GetExtent() == (0, nx - 1, 0, ny - 1, z0, z1)
        assert np.array_equal(labels_of(slabs.GetOutput()), whole[z0:z1 + 1]), "slab %d-%d" % (z0, z1)
    # A transform moves the mesh, and with it the grid.
    move = vtk.vtkTransform()
    move.Translate(100.0, -50.0, 7.0)
    moved = splitvoxel.vtkSplitVoxelVoxelizer()
    moved.AddInputData(a)
    moved.AddInputData(b)
    moved.SetInputTransform(0, move)
    moved.SetInputTransform(1, move)
    moved.SetResolution(48)
    moved.Update()
    assert np.allclose(np.array(moved.GetOutput().GetOrigin()) - image.GetOrigin(), (100.0, -50.0, 7.0), atol=1e-4)
    assert np.array_equal(labels_of(moved.GetOutput()), whole)



def test_meshes_that_share_a_label_are_their_union():
    # Two halves of a box, side by side, labelled 7 both: the whole box's voxels; a sphere keeps
    # its own label, 300 (so the labels are shorts).
    halves = []
    for x0, x1 in ((0.0, 5.05), (5.05, 10.0)):
        cube = vtk.vtkCubeSource()
        cube.SetBounds(x0, x1, 0.0, 4.0, 0.0, 3.1)
        welded = vtk.vtkCleanPolyData()
        welded.SetInputConnection(cube.GetOutputPort())
        welded.Update()
        halves.append(welded.GetOutput())
    voxelizer = splitvoxel.vtkSplitVoxelVoxelizer()
    for mesh in halves + [sphere((-2.0, -2.0, -2.0), 1.5)]:
        voxelizer.AddInputData(mesh)
    voxelizer.SetVoxelSize(0.13)  # no voxel centre on a face
    voxelizer.SetPadding(1)
    voxelizer.SetInputLabel(0, 7)
    voxelizer.SetInputLabel(1, 7)
    voxelizer.SetInputLabel(2, 300)
    assert voxelizer.GetInputLabel(1) == 7 and voxelizer.GetInputLabel(5) == 6
    voxelizer.Update()
    image = voxelizer.GetOutput()
    assert image.GetPointData().GetScalars().GetDataTypeAsString() == "unsigned short"
    labels = labels_of(image)
    # Voxel centres inside the box, counted from the grid itself.
    nx, ny, nz = image.GetDimensions()
    o, h = image.GetOrigin(), image.GetSpacing()[0]
    z, y, x = np.meshgrid(o[2] + h * np.arange(nz), o[1] + h * np.arange(ny), o[0] + h * np.arange(nx), indexing="ij")
    box = (x > 0) & (x < 10) & (y > 0) & (y < 4) & (z > 0) & (z < 3.1)
    assert np.array_equal(labels == 7, box)
    assert voxelizer.GetMeshVoxels(0) + voxelizer.GetMeshVoxels(1) == box.sum()
    assert (labels == 300).sum() == voxelizer.GetMeshVoxels(2) > 0
    assert set(np.unique(labels)) == {0, 7, 300}
    messages = vtk.vtkStringOutputWindow()
    vtk.vtkOutputWindow.SetInstance(messages)
    voxelizer.SetInputLabel(0, 70000)
    assert "labels are 1 to 65535" in messages.GetOutput()
    assert voxelizer.GetInputLabel(0) == 7


def test_bad_meshes_are_clear_errors():
    lines = vtk.vtkLineSource()
    lines.Update()
    sphere = vtk.vtkSphereSource()
    sphere.Update()
    for meshes, words in (([vtk.vtkPolyData()], "mesh 1 has no polygons"),
                          ([lines.GetOutput()], "mesh 1 has no polygons"),
                          ([sphere.GetOutput(), vtk.vtkPolyData()], "mesh 2 has no polygons")):
        messages = vtk.vtkStringOutputWindow()
        vtk.vtkOutputWindow.SetInstance(messages)
        voxelizer = splitvoxel.vtkSplitVoxelVoxelizer()
        for mesh in meshes:
            voxelizer.AddInputData(mesh)
        voxelizer.Update()
        assert words in messages.GetOutput(), messages.GetOutput()
        assert voxelizer.GetOutput().GetNumberOfPoints() == 0
