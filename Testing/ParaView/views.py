"""What the representation's pvbatch and pvpython tests share: a square render view over a plain
background, without anti-aliasing, and its screenshots as arrays."""

import json
import os
import shutil
import subprocess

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


BASELINES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Baselines")


def matches_baseline(svx, folder, name):
    """Compares folder/name.png with Testing/Baselines/paraview_NAME.png through svx compare
    (OpenImageIO): at most 0.2 % of the pixels more than 8/255 off, and a PSNR above 40 dB. With
    SVX_WRITE_BASELINES set, the screenshot becomes the baseline first."""
    shown = os.path.join(folder, name + ".png")
    baseline = os.path.join(BASELINES, "paraview_%s.png" % name)
    if os.environ.get("SVX_WRITE_BASELINES"):
        shutil.copyfile(shown, baseline)
    compared = subprocess.run([svx, "compare", baseline, shown, "--threshold", "8", "--json"], capture_output=True,
                              text=True)
    assert compared.returncode == 0, compared.stderr
    difference = json.loads(compared.stdout)
    print("%s against its baseline: %.4f of the pixels over 8/255, PSNR %s dB" %
          (name, difference["fraction_over"], difference["psnr_db"]))
    return difference["fraction_over"] < 0.002 and (difference["psnr_db"] is None or difference["psnr_db"] > 40.0)
