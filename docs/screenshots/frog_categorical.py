"""ParaView GUI script (paraview --script=...): the frog's tissues (../shared/data/labels_frog)
with the Split Voxel representation and categorical colours named from labels.csv.

Environment: SVX_PLUGIN (the plugin library), SVX_DATA_DIR (the shared data folder)."""

import csv
import os

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetOpacityTransferFunction,
                             LoadPlugin, OpenDataFile, Render, Show)

LoadPlugin(os.environ["SVX_PLUGIN"], remote=False, ns=globals())
folder = os.path.join(os.environ["SVX_DATA_DIR"], "labels_frog")
frog = OpenDataFile(os.path.join(folder, "frogtissue.mhd"))
view = GetActiveViewOrCreate("RenderView")
display = Show(frog, view)
display.SetRepresentationType("Split Voxel")
display.SplitVoxelInputKind = "Labels"
ColorBy(display, ("POINTS", "MetaImage"))
lut = GetColorTransferFunction("MetaImage")
lut.InterpretValuesAsCategories = 1
with open(os.path.join(folder, "labels.csv")) as f:
    names = [(row["label"], row["name"]) for row in csv.DictReader(f) if row["label"].isdigit() and row["label"] != "0"]
lut.Annotations = sum([[label, name] for label, name in names], [])
# Fifteen distinct colours (the "tab20" palette's first fifteen, dark and light alternating).
tab20 = ["1f77b4", "aec7e8", "ff7f0e", "ffbb78", "2ca02c", "98df8a", "d62728", "ff9896", "9467bd", "c5b0d5",
         "8c564b", "c49c94", "e377c2", "f7b6d2", "7f7f7f"]
lut.IndexedColors = [int(c[i:i + 2], 16) / 255.0 for c in tab20 for i in (0, 2, 4)]
GetOpacityTransferFunction("MetaImage").Points = [0, 0, 0.5, 0, 0.5, 1, 0.5, 0, 29, 1, 0.5, 0]
display.SetScalarBarVisibility(view, True)
view.CameraPosition = [250, -350, 900]
view.CameraFocalPoint = [250, 235, 100]
view.CameraViewUp = [0, 0.8, 0.6]
view.ResetCamera()
Render(view)
