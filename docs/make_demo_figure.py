"""The demo's phantom rendered by vtkSplitVoxelVolumeMapper's ray caster (svx render, the
default transfer function) beside VTK's own vtkFixedPointVolumeRayCastMapper on the same volume,
with the same transfer function and camera: docs/demo_phantom.png.

Run it with the build's environment under an X server:
    . build/env.sh && xvfb-run -a /usr/bin/python3 docs/make_demo_figure.py
"""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtkmodules.util import numpy_support

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SVX = os.environ.get("SVX_BIN", os.path.join(ROOT, "build", "bin", "svx"))
WIDTH, HEIGHT = 800, 600
AZIMUTH, ELEVATION = 30.0, 20.0


def property_from_json(tf):
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacityUnitDistance(tf["unit_distance"])
    prop.SetShade(1 if tf.get("shade", True) else 0)
    prop.SetInterpolationTypeToLinear()
    colour = vtk.vtkColorTransferFunction()
    for x, r, g, b in tf["color"]:
        colour.AddRGBPoint(x, r, g, b)
    opacity = vtk.vtkPiecewiseFunction()
    for x, a in tf["opacity"]:
        opacity.AddPoint(x, a)
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    return prop


def render_vtk(volume_file, tf):
    """vtkFixedPointVolumeRayCastMapper, one sample per voxel spacing, as svx render's camera."""
    reader = vtk.vtkMetaImageReader()
    reader.SetFileName(volume_file)
    reader.Update()
    image = reader.GetOutput()
    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(0.5 * min(image.GetSpacing()))
    mapper.SetImageSampleDistance(1.0)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(property_from_json(tf))
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(WIDTH, HEIGHT)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 0, 1)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera(image.GetBounds())
    camera.Azimuth(AZIMUTH)
    camera.Elevation(ELEVATION)
    camera.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange(image.GetBounds())
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    rgb = numpy_support.vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(HEIGHT, WIDTH, -1)
    return rgb[::-1, :, :3]


def read_png(path):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    rgb = numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).reshape(HEIGHT, WIDTH, -1)
    return rgb[::-1, :, :3]


def main():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    work = tempfile.mkdtemp(prefix="svx-demo-figure-")
    phantom = os.path.join(work, "phantom.mha")
    store = os.path.join(work, "phantom.svx")
    ours = os.path.join(work, "ours.png")
    tf_file = os.path.join(work, "tf.json")
    run = lambda *args: subprocess.run([SVX, *args], check=True, stdout=subprocess.DEVNULL)
    run("generate", "phantom", phantom)
    run("convert", phantom, store, "--kind", "intensity")
    run("render", store, "-o", ours, "--size", "%dx%d" % (WIDTH, HEIGHT), "--azimuth", str(AZIMUTH),
        "--elevation", str(ELEVATION), "--save-tf", tf_file)
    with open(tf_file) as f:
        tf = json.load(f)
    theirs = render_vtk(phantom, tf)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
    for ax, rgb, title in ((axes[0], read_png(ours), "vtkSplitVoxelVolumeMapper (split voxels, level 1)"),
                           (axes[1], theirs, "vtkFixedPointVolumeRayCastMapper (the input)")):
        ax.imshow(rgb[60:540, 150:650])
        ax.set_title(title, fontsize=10)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle("The demo's Shepp-Logan phantom, 128^3, default transfer function", fontsize=11)
    fig.tight_layout()
    out = os.path.join(HERE, "demo_phantom.png")
    fig.savefig(out, dpi=80)
    print("wrote", out, file=sys.stderr)


if __name__ == "__main__":
    main()
