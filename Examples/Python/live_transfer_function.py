"""live_transfer_function.py [--offscreen OUT.png]: edits the transfer function while the volume
is on screen. Up and Down move the opacity ramp through the values (press them in the window);
each frame draws with the new function, with no reconversion: the mapper keeps its octree and
only looks the values up again. With --offscreen, ten edits are drawn headless and the last
frame saved."""

import argparse

import vtk

import splitvoxel
from show import show  # Examples/Python/show.py: offscreen into a PNG, or in a window

parser = argparse.ArgumentParser(description=__doc__.split(":")[1])
parser.add_argument("--offscreen", metavar="OUT.png", help="draw ten edits offscreen, save the last")
args = parser.parse_args()

# A smooth test volume from VTK itself: the Wavelet source, values about 40 to 280.
source = vtk.vtkRTAnalyticSource()
source.SetWholeExtent(-40, 40, -40, 40, -40, 40)
converter = splitvoxel.vtkSplitVoxelConverter()
converter.SetInputConnection(source.GetOutputPort())
converter.SetKindToIntensity()
mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
mapper.SetInputConnection(converter.GetOutputPort())

colours, opacity = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
colours.AddRGBPoint(40, 0.1, 0.2, 0.6)
colours.AddRGBPoint(160, 0.9, 0.9, 0.9)
colours.AddRGBPoint(280, 0.8, 0.3, 0.1)
volume = vtk.vtkVolume()
volume.SetMapper(mapper)
volume.GetProperty().SetColor(colours)
volume.GetProperty().SetScalarOpacity(opacity)
volume.GetProperty().ShadeOn()


def set_ramp(start):
    """Clear below START, then a ramp to 0.8 over the next 60 values."""
    opacity.RemoveAllPoints()
    opacity.AddPoint(start, 0.0)
    opacity.AddPoint(start + 60, 0.8)


ramp = {"start": 120.0}
set_ramp(ramp["start"])
renderer = vtk.vtkRenderer()
renderer.AddVolume(volume)
renderer.ResetCamera()
window = vtk.vtkRenderWindow()
window.AddRenderer(renderer)
window.SetSize(400, 300)

if args.offscreen:
    window.SetOffScreenRendering(1)
    for step in range(10):  # ten edits, each drawn
        set_ramp(120.0 + 8 * step)
        window.Render()
    show(window, args.offscreen)
else:
    interactor = vtk.vtkRenderWindowInteractor()

    def on_key(caller, _event):
        key = caller.GetKeySym()
        if key in ("Up", "Down"):
            ramp["start"] += 8 if key == "Up" else -8
            set_ramp(ramp["start"])
            print("opacity ramp from", ramp["start"])
            window.Render()

    interactor.AddObserver("KeyPressEvent", on_key)
    show(window, interactor=interactor)
