"""label_colours.py [--offscreen OUT.png]: a label volume drawn with a colour and an opacity of
its own for each label, as an atlas or a segmentation is: here three organs made with NumPy, a
shell (label 1) drawn faint around two solid labels (2 and 3). Split voxels keep each label's
boundary as a plane inside the voxel, and never blend two labels' colours."""

import argparse

import numpy as np
import vtk
from vtkmodules.util import numpy_support

import splitvoxel
from show import show  # Examples/Python/show.py: offscreen into a PNG, or in a window

parser = argparse.ArgumentParser(description=__doc__.split(":")[1])
parser.add_argument("--offscreen", metavar="OUT.png", help="render offscreen into this PNG")
args = parser.parse_args()

# The label volume: a shell, a ball and a rod inside it, on a 96^3 grid.
z, y, x = np.indices((96, 96, 96), dtype=float) - 47.5
radius = np.sqrt(x**2 + y**2 + z**2)
labels = np.zeros(radius.shape, np.uint8)
labels[(radius > 38) & (radius < 44)] = 1
labels[np.sqrt((x - 12) ** 2 + y**2 + z**2) < 16] = 2
labels[(np.sqrt((x + 14) ** 2 + z**2) < 7) & (np.abs(y) < 30)] = 3
image = vtk.vtkImageData()
image.SetDimensions(96, 96, 96)
array = numpy_support.numpy_to_vtk(labels.ravel(), deep=True)
array.SetName("labels")
image.GetPointData().SetScalars(array)

converter = splitvoxel.vtkSplitVoxelConverter()
converter.SetInputData(image)
converter.SetKindToLabels()
mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
mapper.SetInputConnection(converter.GetOutputPort())

# One colour and one opacity per label; labels are looked up at their exact values.
LABELS = {0: ((0, 0, 0), 0.0), 1: ((0.9, 0.8, 0.7), 0.05), 2: ((0.85, 0.2, 0.2), 1.0), 3: ((0.2, 0.5, 0.9), 1.0)}
colours, opacity = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
for label, (rgb, alpha) in LABELS.items():
    colours.AddRGBPoint(label, *rgb)
    opacity.AddPoint(label, alpha)
volume = vtk.vtkVolume()
volume.SetMapper(mapper)
volume.GetProperty().SetColor(colours)
volume.GetProperty().SetScalarOpacity(opacity)
volume.GetProperty().ShadeOn()

renderer = vtk.vtkRenderer()
renderer.AddVolume(volume)
renderer.SetBackground(1, 1, 1)
renderer.ResetCamera()
renderer.GetActiveCamera().Elevation(25)
renderer.GetActiveCamera().Azimuth(35)
renderer.ResetCameraClippingRange()
window = vtk.vtkRenderWindow()
window.AddRenderer(renderer)
window.SetSize(400, 300)
show(window, args.offscreen)
