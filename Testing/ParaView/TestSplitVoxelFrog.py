"""pvbatch: the frog's tissue labels (../shared/data/labels_frog) with ParaView's categorical
colouring, drawn by the "Split Voxel" representation: annotations named from labels.csv, one
indexed colour each; every lit pixel off an edge is exactly one tissue's colour (no colour of values
in between), a pixel on an edge at most a mix of its two sides. Skips (exit 125) when the data is absent.

Arguments: the plugin library, then the svx tool (unused).
"""

import csv
import os
import sys
import tempfile

import numpy as np
from paraview.simple import (ColorBy, GetColorTransferFunction, GetOpacityTransferFunction, LoadPlugin, OpenDataFile,
                             Show)
from views import screenshot, view_of

folder = os.path.join(os.environ.get("SVX_DATA_DIR", ""), "labels_frog")
if not os.path.isfile(os.path.join(folder, "frogtissue.mhd")):
    print("skipped: no labels_frog in SVX_DATA_DIR")
    sys.exit(125)
LoadPlugin(sys.argv[1], remote=False, ns=globals())
tmp = tempfile.mkdtemp()

with open(os.path.join(folder, "labels.csv")) as f:
    names = {int(row["label"]): row["name"] for row in csv.DictReader(f) if row["label"].isdigit()}
tissues = sorted(k for k in names if k > 0)
# Colours of distinct hues, full saturation and value: a blend of two is of another hue or paler.
hues = np.linspace(0.0, 1.0, len(tissues), endpoint=False)


def rgb(h):
    k = (np.array([5.0, 3.0, 1.0]) + h * 6.0) % 6.0
    return 1.0 - np.clip(np.minimum(k, 4.0 - k), 0.0, 1.0)


colours = np.array([rgb(h) for h in hues])

frog = OpenDataFile(os.path.join(folder, "frogtissue.mhd"))
frog.UpdatePipeline()
array = frog.PointData.keys()[0]
view = view_of([0.0, 0.0, 0.0])
display = Show(frog, view)
display.SetRepresentationType("Split Voxel")
display.SplitVoxelInputKind = "Labels"
ColorBy(display, ("POINTS", array))
lut = GetColorTransferFunction(array)
lut.InterpretValuesAsCategories = 1
lut.Annotations = sum([[str(k), names[k]] for k in tissues], [])
lut.IndexedColors = colours.ravel().tolist()
GetOpacityTransferFunction(array).Points = [0, 0, 0.5, 0, 0.5, 1, 0.5, 0, 29, 1, 0.5, 0]
# Opaque within a small part of a voxel: each ray shows the first tissue it meets.
display.SplitVoxelScalarOpacityUnitDistance = 0.05
view.ResetCamera()
view.CameraPosition = [250, -900, 300]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
shown = screenshot(view, tmp, "frog")
lit = shown.sum(axis=2) > 60
directions = shown / np.maximum(np.linalg.norm(shown, axis=2, keepdims=True), 1e-9)
palette = colours / np.linalg.norm(colours, axis=1, keepdims=True)
angles = np.degrees(np.arccos(np.clip(directions @ palette.T, -1.0, 1.0)))
tissue = angles.argmin(axis=2)
pure = angles.min(axis=2) < 4.0
# A pixel on an edge (a face neighbour unlit or of another tissue) may mix the two sides that
# its rays cross within a sample; every other one is exactly one tissue's colour.
edge = np.zeros_like(lit)
for axis in (0, 1):
    for step in (1, -1):
        edge |= (np.roll(tissue, step, axis) != tissue) | ~np.roll(lit, step, axis)
inside = lit & ~edge
drawn = sorted({tissues[k] for k in set(tissue[lit & pure].tolist())})
print("frog: %.3f of the image lit; %.4f of the lit pixels one tissue's colour, %.4f of those off edges; "
      "tissues seen: %s" % (lit.mean(), pure[lit].mean(), pure[inside].mean(), drawn))
assert lit.mean() > 0.05, lit.mean()
assert pure[inside].mean() > 0.999, pure[inside].mean()
assert pure[lit].mean() > 0.9, pure[lit].mean()
assert len(drawn) >= 8, drawn
