"""render_volume.py VOLUME [--labels] [--offscreen OUT.png]: reads a volume (.vti, .mha, .mhd),
converts it into split voxels and renders it with vtkSplitVoxelVolumeMapper, in a window you
can turn with the mouse, or offscreen into a PNG. The same pipeline as Examples/Cxx."""

import argparse

import vtk  # VTK first, then the split-voxel modules

import splitvoxel
from show import show  # Examples/Python/show.py: offscreen into a PNG, or in a window

parser = argparse.ArgumentParser(description=__doc__.split(":")[1])
parser.add_argument("volume")
parser.add_argument("--labels", action="store_true", help="a label volume (0 is the clear background)")
parser.add_argument("--offscreen", metavar="OUT.png", help="render offscreen into this PNG")
args = parser.parse_args()

# 1. Read the volume.
reader = vtk.vtkXMLImageDataReader() if args.volume.endswith(".vti") else vtk.vtkMetaImageReader()
reader.SetFileName(args.volume)
reader.Update()
low, high = reader.GetOutput().GetPointData().GetScalars().GetRange()

# 2. Convert it into a split-voxel octree (in memory; SetFileName streams it into a store).
converter = splitvoxel.vtkSplitVoxelConverter()
converter.SetInputConnection(reader.GetOutputPort())
if args.labels:
    converter.SetKindToLabels()
else:
    converter.SetKindToIntensity()

# 3. Render it with VTK's own transfer functions.
mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
mapper.SetInputConnection(converter.GetOutputPort())
colours, opacity = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
if args.labels:  # a colour of its own for each label
    for label in range(int(low), int(high) + 1):
        colours.AddHSVPoint(label, (label * 0.618034) % 1.0, 0.7, 0.95)
        opacity.AddPoint(label, 0.0 if label == 0 else 0.8)
else:  # semi-transparent shells over the upper part of the range
    span = high - low
    colours.AddRGBPoint(low, 0.2, 0.2, 0.25)
    colours.AddRGBPoint(high, 1.0, 0.95, 0.85)
    for fraction, alpha in ((0.0, 0.0), (0.2, 0.0), (0.5, 0.05), (1.0, 0.6)):
        opacity.AddPoint(low + fraction * span, alpha)
volume = vtk.vtkVolume()
volume.SetMapper(mapper)
volume.GetProperty().SetColor(colours)
volume.GetProperty().SetScalarOpacity(opacity)
volume.GetProperty().SetInterpolationTypeToLinear()
volume.GetProperty().SetShade(not args.labels)

renderer = vtk.vtkRenderer()
renderer.AddVolume(volume)
renderer.SetBackground(0.1, 0.1, 0.15)
renderer.ResetCamera()
renderer.GetActiveCamera().Azimuth(30)
renderer.GetActiveCamera().Elevation(20)
renderer.ResetCameraClippingRange()
window = vtk.vtkRenderWindow()
window.AddRenderer(renderer)
window.SetSize(400, 300)

show(window, args.offscreen)
