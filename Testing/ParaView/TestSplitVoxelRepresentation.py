"""pvbatch: the "Split Voxel" representation draws image data with ParaView's colour map and
opacity function, live.

Intensities (the Wavelet source): the image follows the colour map and the opacity function
(all transparent: the background alone), and agrees with ParaView's own Volume representation
of the same data and transfer functions; it is coarser in interactive renders and refined in
still ones, and meets the view's surfaces by depth. Labels (svx generate shapes): categorical colours,
each pixel one label's colour over the black background, never a blend of two. Its properties
change the picture as they should. The wavelet in gray and the categorical shapes match their
baseline images (Testing/Baselines/paraview_*.png; SVX_WRITE_BASELINES=1 writes them).

Arguments: the plugin library, then the svx tool.
"""

import os
import subprocess
import sys
import tempfile

import numpy as np
from paraview.simple import (Calculator, ColorBy, GetColorTransferFunction, GetOpacityTransferFunction, Hide,
                             LoadPlugin, OpenDataFile, Show, Sphere, Wavelet, XMLImageDataReader)
from views import matches_baseline, screenshot, view_of
from vtkmodules.util import numpy_support
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

plugin, svx = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
tmp = tempfile.mkdtemp()

# Intensities.
wavelet = Wavelet()
wavelet.WholeExtent = [-40, 40, -40, 40, -40, 40]
view = view_of([0.1, 0.1, 0.2])
display = Show(wavelet, view)
assert "Split Voxel" in display.Representation.Available, display.Representation.Available
display.SetRepresentationType("Split Voxel")
ColorBy(display, ("POINTS", "RTData"))
lut = GetColorTransferFunction("RTData")
opacity = GetOpacityTransferFunction("RTData")
lut.ApplyPreset("Cool to Warm", True)
view.ResetCamera()
cool = screenshot(view, tmp, "cool")
background = np.array([0.1, 0.1, 0.2]) * 255
drawn = np.abs(cool - background).sum(axis=2) > 12
print("intensities: %.3f of the pixels drawn" % drawn.mean())
assert 0.2 < drawn.mean() < 0.95, drawn.mean()

lut.ApplyPreset("Grayscale", True)
gray = screenshot(view, tmp, "wavelet_gray")
change = np.abs(cool - gray).mean()
print("colour map changed: mean difference %.1f" % change)
assert change > 10, change
assert (np.abs(gray[:, :, 0] - gray[:, :, 1]) <= 2).mean() > 0.99, "grayscale draws gray"
assert matches_baseline(svx, tmp, "wavelet_gray")

# The properties reach the mapper: a coarser cut, the trilinear pyramid (converted again, with
# it) draw other pictures, and the defaults the same one again. At tolerance 1 the wavelet's
# split cells project larger than a pixel, so split voxels draw the input level beneath them:
# what the trilinear pyramid draws there; at tolerance 16 each draws its own coarser levels.
display.PixelTolerance = 64.0
coarse = screenshot(view, tmp, "coarse")
display.PixelTolerance = 1.0
display.SplitVoxelReconstruction = "Linear"
linear = screenshot(view, tmp, "linear")
display.PixelTolerance = 16.0
linear4 = screenshot(view, tmp, "linear4")
display.SplitVoxelReconstruction = "Split"
split4 = screenshot(view, tmp, "split4")
display.PixelTolerance = 1.0
coarser = (np.abs(coarse - gray).max(axis=2) > 2).mean()
input_level = np.abs(linear - gray).max()
trilinear = (np.abs(linear4 - split4).max(axis=2) > 2).mean()
print("pixels changed: %.3f at tolerance 64, %.3f linear at tolerance 16; tolerance 1 split against linear: %d"
      % (coarser, trilinear, input_level))
assert coarser > 0.05 and trilinear > 0.005, (coarser, trilinear)
assert input_level <= 2, input_level
assert np.abs(screenshot(view, tmp, "split") - gray).max() <= 1

# While the user interacts (ParaView's interactive renders ask for 5 frames a second), the cut
# is coarser; the still render that follows is the full picture again.
def frame(view):
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.ShouldRerenderOff()
    grab.ReadFrontBufferOff()
    grab.Update()
    return numpy_support.vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(int)


view.StillRender()
still = frame(view)
view.InteractiveRender()
moving = frame(view)
view.StillRender()
print("interactive render: %.3f of the pixels changed" % (np.abs(moving - still).max(axis=1) > 2).mean())
# (At 4 pixels the wavelet's finest cells are still the input level's, so only the image-space
# sampling differs: a few per cent of the pixels.)
assert (np.abs(moving - still).max(axis=1) > 2).mean() > 0.01
assert np.abs(frame(view) - still).max() <= 1, "the still render refines again"

# ParaView's own volume rendering of the same data and transfer functions.
display.SetRepresentationType("Volume")
theirs = screenshot(view, tmp, "volume")
display.SetRepresentationType("Split Voxel")
ours = screenshot(view, tmp, "ours")
against = np.abs(ours - theirs).mean()
print("against ParaView's Volume representation: mean difference %.2f of 255" % against)
assert against < 8, against

points = list(opacity.Points)
opacity.Points = [points[0], 0.0, 0.5, 0.0, points[-4], 0.0, 0.5, 0.0]
clear = screenshot(view, tmp, "clear")
assert (np.abs(clear - background) <= 1).all(), "fully transparent: only the background"
opacity.Points = points
assert np.abs(screenshot(view, tmp, "again") - ours).max() <= 1, "the opacity function restored, the same image"

# The blend mode and cropping reach the mapper, as vtkVolumeMapper's: maximum intensity and a
# cropped half draw other pictures, and composite uncropped is the
# same picture again.
display.SplitVoxelBlendMode = "Maximum Intensity"
brightest = screenshot(view, tmp, "maximum_intensity")
display.SplitVoxelBlendMode = "Composite"
bounds = wavelet.GetDataInformation().GetBounds()
display.SplitVoxelCroppingRegionPlanes = [bounds[0], 0.5 * (bounds[0] + bounds[1]), bounds[2], bounds[3],
                                          bounds[4], bounds[5]]
display.SplitVoxelCropping = 1
cropped = screenshot(view, tmp, "cropped")
display.SplitVoxelCroppingRegionFlags = "Inverted Cross"
inverted = screenshot(view, tmp, "cropped_inverted_cross")
display.SplitVoxelCroppingRegionFlags = "Sub-volume"
display.SplitVoxelCropping = 0
changed = [(np.abs(p - ours).max(axis=2) > 2).mean() for p in (brightest, cropped, inverted)]
print("maximum intensity, cropped, inverted cross: %.3f, %.3f, %.3f of the pixels changed" % tuple(changed))
assert min(changed) > 0.05, changed
assert (np.abs(cropped - background).sum(axis=2) > 12).mean() < 0.9 * drawn.mean(), "the crop takes half away"
assert np.abs(screenshot(view, tmp, "uncropped") - ours).max() <= 1

# Depth against the other geometry of the view: a sphere in front of the volume hides it, one
# behind it is drawn over.
for z, in_front in ((60.0, True), (-60.0, False)):
    ball = Sphere(Center=[0.0, 0.0, z], Radius=12.0, ThetaResolution=32, PhiResolution=32)
    surface = Show(ball, view)
    display.Visibility = 0
    alone = screenshot(view, tmp, "sphere_alone")
    display.Visibility = 1
    together = screenshot(view, tmp, "sphere_with_volume")
    Hide(ball, view)
    covered = np.abs(alone - background).sum(axis=2) > 30
    same = (np.abs(together - alone).max(axis=2) <= 2)[covered].mean()
    print("sphere %s the volume: %.3f of its pixels as drawn alone" % ("in front of" if in_front else "behind", same))
    assert covered.mean() > 0.005
    assert same > 0.99 if in_front else same < 0.2, same

# The coloured array is the one drawn: a second array, 400 - RTData, coloured with the mirrored
# colour map and opacity, draws the same picture as RTData.
mirrored = Calculator(Input=wavelet, ResultArrayName="mirrored", Function="400 - RTData")
mirror_view = view_of([0.0, 0.0, 0.0])
both = Show(mirrored, mirror_view)
both.SetRepresentationType("Split Voxel")
ColorBy(both, ("POINTS", "RTData"))
lut.RescaleTransferFunction(40.0, 280.0)
opacity.Points = [40.0, 0.0, 0.5, 0.0, 280.0, 0.8, 0.5, 0.0]
mirror_view.ResetCamera()
direct = screenshot(mirror_view, tmp, "direct")
ColorBy(both, ("POINTS", "mirrored"))
flipped = GetColorTransferFunction("mirrored")
flipped.ApplyPreset("Grayscale", True)
flipped.RescaleTransferFunction(120.0, 360.0)
flipped.InvertTransferFunction()
GetOpacityTransferFunction("mirrored").Points = [120.0, 0.8, 0.5, 0.0, 360.0, 0.0, 0.5, 0.0]
through_mirror = screenshot(mirror_view, tmp, "mirrored")
print("the mirrored array against RTData: mean difference %.2f" % np.abs(through_mirror - direct).mean())
assert direct.mean() > 10 and np.abs(through_mirror - direct).mean() < 1.5
opacity.Points = points

# Labels, categorical.
volume = os.path.join(tmp, "shapes.vti")
subprocess.run([svx, "generate", "shapes", volume, "--size", "48"], check=True)
shapes = XMLImageDataReader(FileName=[volume])
labels_view = view_of([0.0, 0.0, 0.0])
labels = Show(shapes, labels_view)
labels.SetRepresentationType("Split Voxel")
labels.SplitVoxelInputKind = "Labels"
ColorBy(labels, ("POINTS", "labels"))
categories = GetColorTransferFunction("labels")
categories.InterpretValuesAsCategories = 1
colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1)]
categories.Annotations = sum([[str(k + 1), "shape %d" % (k + 1)] for k in range(6)], [])
categories.IndexedColors = sum([list(c) for c in colours], [])
GetOpacityTransferFunction("labels").Points = [0, 0, 0.5, 0, 0.5, 1, 0.5, 0, 6, 1, 0.5, 0]
labels_view.ResetCamera()
shown = screenshot(labels_view, tmp, "shapes_categorical")
assert matches_baseline(svx, tmp, "shapes_categorical")
lit = shown.sum(axis=2) > 30
assert lit.mean() > 0.05, lit.mean()
# Each lit pixel is one label's colour, darkened by the black behind its edge: its channels
# are near 0 or near a common level, in that colour's pattern.
patterns = np.array(colours)
level = shown.max(axis=2, keepdims=True)
pattern = (shown > 0.5 * level).astype(int)
matches = (pattern[:, :, None, :] == patterns[None, None, :, :]).all(axis=3).any(axis=2)
pure = (np.abs(shown - pattern * level) <= 0.25 * level).all(axis=2)
one_label = (matches & pure)[lit].mean()
print("labels: %.4f of the lit pixels one label's colour" % one_label)
assert one_label > 0.99, one_label
for k, colour in enumerate(colours[:3]):
    share = (matches & (pattern == np.array(colour)).all(axis=2))[lit].mean()
    assert share > 0.02, "label %d drawn in its colour: %.3f" % (k + 1, share)

# A store, opened by extension: the reader's split-voxel dataset names its values in a field
# array, which the colour map colours by; the same picture as the image data converted above.
store = os.path.join(tmp, "shapes.svx")
subprocess.run([svx, "convert", volume, store, "--kind", "labels"], check=True, stdout=subprocess.DEVNULL)
stored = OpenDataFile(store)
stored.UpdatePipeline()
assert stored.FieldData["labels"].GetRange() == (0.0, 6.0), stored.FieldData["labels"].GetRange()
store_view = view_of([0.0, 0.0, 0.0])
from_store = Show(stored, store_view)
from_store.SetRepresentationType("Split Voxel")
ColorBy(from_store, ("FIELD", "labels"))
store_view.ResetCamera()
same = screenshot(store_view, tmp, "store")
print("the store against the converted image: mean difference %.3f" % np.abs(same - shown).mean())
assert np.abs(same - shown).mean() < 0.5
