"""What the representation's pvbatch and pvpython tests share: a square render view over a plain
background, without anti-aliasing, and its screenshots as arrays."""

import os

from paraview.simple import CreateRenderView, Render, SaveScreenshot
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader

SIZE = 300


def view_of(background):
    view = CreateRenderView()
    view.ViewSize = [SIZE, SIZE]
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0  # its edge smoothing would blend neighbouring colours
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = background
    return view


def screenshot(view, folder, name):
    """Renders the view and returns its SIZE x SIZE x 3 RGB pixels (ints), saved as folder/name.png."""
    Render(view)
    path = os.path.join(folder, name + ".png")
    SaveScreenshot(path, view, ImageResolution=[SIZE, SIZE])
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    return pixels.reshape(SIZE, SIZE, -1)[:, :, :3].astype(int)
