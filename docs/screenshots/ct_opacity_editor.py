"""ParaView GUI script (paraview --script=...): the engine CT (../shared/data/ct_engine) with the
Split Voxel representation and a colour map; paraview_gui.sh then opens the Color Map Editor.

Environment: SVX_PLUGIN (the plugin library), SVX_DATA_DIR (the shared data folder)."""

import os

from paraview.simple import (ColorBy, GetActiveCamera, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, OpenDataFile, Render, Show)

LoadPlugin(os.environ["SVX_PLUGIN"], remote=False, ns=globals())
engine = OpenDataFile(os.path.join(os.environ["SVX_DATA_DIR"], "ct_engine", "engine.vti"))
view = GetActiveViewOrCreate("RenderView")
display = Show(engine, view)
display.SetRepresentationType("Split Voxel")
array = engine.PointData.keys()[0]
ColorBy(display, ("POINTS", array))
GetColorTransferFunction(array).ApplyPreset("Inferno (matplotlib)", True)
# Air and the engine's thin outer layer clear; the metal from a third of the range on.
GetOpacityTransferFunction(array).Points = [0, 0, 0.5, 0, 80, 0, 0.5, 0, 140, 0.25, 0.5, 0, 255, 0.9, 0.5, 0]
display.SetScalarBarVisibility(view, True)
view.ResetCamera()
GetActiveCamera().Elevation(35)
GetActiveCamera().Azimuth(30)
view.ResetCamera()
Render(view)
