"""pvpython store_screenshot.py STORE.svx OUT.png [PLUGIN]: loads the Split Voxel plugin, opens a
store (made by `svx convert` or the Split Voxel Converter), shows it with the Split Voxel
representation and saves a screenshot. PLUGIN: the plugin's library; without it, the plugin
ParaView loaded at start-up from PV_PLUGIN_PATH (the Debian package sets it for login shells).
Run it under xvfb-run -a where there is no display."""

import sys

from paraview.simple import (ColorBy, GetActiveCamera, GetColorTransferFunction, LoadPlugin, OpenDataFile, Render, ResetCamera, SaveScreenshot, Show)

store, out = sys.argv[1], sys.argv[2]
if len(sys.argv) > 3:
    LoadPlugin(sys.argv[3], remote=False, ns=globals())

reader = OpenDataFile(store)  # the .svx extension picks the Split Voxel Store Reader
if reader is None:
    sys.exit("no reader for %s: the Split Voxel plugin is not loaded (give its library, or set PV_PLUGIN_PATH)" % store)
display = Show(reader)  # a store is shown with the Split Voxel representation
# A store carries a field array named after its scalars, which the colour map colours by.
array = reader.FieldData.keys()[0]
ColorBy(display, ("FIELD", array))
GetColorTransferFunction(array).ApplyPreset("Viridis (matplotlib)", True)
display.PixelTolerance = 1.0
ResetCamera()
GetActiveCamera().Azimuth(30)
GetActiveCamera().Elevation(20)
Render()
SaveScreenshot(out, ImageResolution=[400, 300])
print("wrote", out)
