"""Readers while a conversion writes: several processes check the store as it grows, and a mapper
rendering it (vtkSplitVoxelReader with ReadIncomplete) sees a consistent state each time and
fills in as bricks arrive, ending with the picture of the finished store."""

import os
import subprocess
import threading
import time

import numpy as np
import vtk
from vtkmodules.util import numpy_support

import splitvoxel

SVX = os.environ.get("SVX_BIN", "svx")


def render(path, incomplete):
    reader = splitvoxel.vtkSplitVoxelReader()
    reader.SetFileName(str(path))
    reader.SetReadIncomplete(incomplete)
    mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.SetLevel(1)  # the finest split level, which the conversion writes first
    colour = vtk.vtkColorTransferFunction()
    opacity = vtk.vtkPiecewiseFunction()
    for label in range(7):
        colour.AddRGBPoint(label, 0.3 + 0.1 * label, 0.8, 1.0 - 0.1 * label)
        opacity.AddPoint(label, 0.0 if label == 0 else 0.9)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToNearest()
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    reader.UpdateInformation()
    renderer.ResetCamera()
    renderer.GetActiveCamera().Elevation(30)
    renderer.GetActiveCamera().Azimuth(20)
    image = vtk.vtkImageData()
    assert mapper.RenderToImage(renderer, volume, 80, 60, image), "the render failed"
    rgba = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    return rgba, reader.GetStoreComplete()


def test_readers_and_a_mapper_while_a_conversion_writes(tmp_path):
    volume = tmp_path / "shapes.mha"
    subprocess.run([SVX, "generate", "shapes", volume, "--size", "192"], check=True, capture_output=True)
    store = tmp_path / "growing.svx"
    writer = subprocess.Popen([SVX, "convert", volume, store, "--kind", "labels", "--brick", "8", "--threads", "1"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    checks = []

    def check_repeatedly():
        while writer.poll() is None:
            if store.exists() and store.stat().st_size > 0:
                result = subprocess.run([SVX, "info", store, "--check"], capture_output=True, text=True)
                checks.append((result.returncode, result.stderr))
            time.sleep(0.05)

    readers = [threading.Thread(target=check_repeatedly) for _ in range(3)]
    for r in readers:
        r.start()
    coverage = []
    try:
        while writer.poll() is None:
            if store.exists() and store.stat().st_size > 0:
                try:
                    rgba, complete = render(store, True)
                except AssertionError:
                    continue  # before the schema is committed there is nothing to read yet
                if not complete:
                    coverage.append(int((rgba[:, 3] > 0).sum()))
            time.sleep(0.02)
    finally:
        writer.wait(timeout=600)
        for r in readers:
            r.join()
    assert writer.returncode == 0, writer.stderr.read().decode()
    failures = [c for c in checks if c[0] != 0 and "no split-voxel store" not in c[1]]
    assert checks and not failures, failures[:3]
    # Bricks only arrive: what the mapper covers never shrinks, and grows while it watches.
    print("coverage while writing:", coverage, "checks:", len(checks))
    assert len(coverage) >= 2, "the mapper never saw the store incomplete"
    assert all(a <= b for a, b in zip(coverage, coverage[1:])), coverage
    assert coverage[-1] > coverage[0], coverage
    final, complete = render(store, False)
    assert complete
    assert (final[:, 3] > 0).sum() >= coverage[-1]
    last_incomplete, _ = render(store, True)
    assert np.array_equal(last_incomplete, final), "reading what is there of a complete store is the store"
