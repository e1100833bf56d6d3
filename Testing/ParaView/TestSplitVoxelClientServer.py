"""pvpython, connected to a pvserver on localhost (one process, or several under MPI, each with
its piece): the "Split Voxel" representation renders on the server, with the client's colour map, and draws what ParaView's own Volume representation
draws of the same data and transfer functions; a store opened on the server draws too, the
same picture under one rank and under several (each rank draws its piece of the store: the
baseline is the single server's picture). The server converts a volume into a store too (under
several ranks each converts its piece, and rank 0 merges them): the store a serial `svx convert`
makes, brick for brick.

Arguments: the server's port, the plugin library, then the svx tool.
"""

import os
import subprocess
import sys
import tempfile

import numpy as np
from paraview.simple import (ColorBy, Connect, GetActiveCamera, GetColorTransferFunction, LoadPlugin, OpenDataFile, Show,
                              Wavelet, XMLImageDataReader)
from stores import bricks_of
from views import matches_baseline, screenshot, view_of

port, plugin, svx = int(sys.argv[1]), sys.argv[2], sys.argv[3]
assert Connect("localhost", port), "no server on port %d" % port
LoadPlugin(plugin, remote=False, ns=globals())
LoadPlugin(plugin, remote=True, ns=globals())
tmp = tempfile.mkdtemp()
BACKGROUND = np.array([0.1, 0.1, 0.2])

view = view_of(list(BACKGROUND))
wavelet = Wavelet()
wavelet.WholeExtent = [-40, 40, -40, 40, -40, 40]
display = Show(wavelet, view)
display.SetRepresentationType("Split Voxel")
ColorBy(display, ("POINTS", "RTData"))
GetColorTransferFunction("RTData").ApplyPreset("Grayscale", True)
view.ResetCamera()
ours = screenshot(view, tmp, "ours")
drawn = (np.abs(ours - BACKGROUND * 255).sum(axis=2) > 12).mean()
display.SetRepresentationType("Volume")
theirs = screenshot(view, tmp, "theirs")
against = np.abs(ours - theirs).mean()
print("client/server: %.3f of the pixels drawn; against ParaView's Volume: mean difference %.2f" % (drawn, against))
assert 0.2 < drawn < 0.95, drawn
assert against < 8, against

volume = os.path.join(tmp, "shapes.vti")
store = os.path.join(tmp, "shapes.svx")
# 128 voxels a side: 2 x 2 x 2 bricks at the finest level, so that several ranks split them.
subprocess.run([svx, "generate", "shapes", volume, "--size", "128"], check=True, stdout=subprocess.DEVNULL)
subprocess.run([svx, "convert", volume, store, "--kind", "labels"], check=True, stdout=subprocess.DEVNULL)
display.Visibility = 0
stored = Show(OpenDataFile(store), view)
stored.SetRepresentationType("Split Voxel")
ColorBy(stored, ("FIELD", "labels"))
view.ResetCamera()
GetActiveCamera().Zoom(3.0)  # a voxel over several pixels: a strip left out between pieces would show
labels = screenshot(view, tmp, "store_on_a_server")
lit = (np.abs(labels - BACKGROUND * 255).sum(axis=2) > 12).mean()
print("a store on the server: %.3f of the pixels drawn" % lit)
assert lit > 0.05, lit
assert matches_baseline(svx, tmp, "store_on_a_server"), "the store's picture differs from the single server's"


converted = os.path.join(tmp, "converted_on_the_server.svx")
converter = SplitVoxelConverter(Input=XMLImageDataReader(FileName=[volume]))
converter.Kind = 0  # labels
converter.StoreFile = converted
converter.UpdatePipeline()
serial = bricks_of(store)
print("converted on the server: %d bricks, the serial store's: %s" % (len(serial), bricks_of(converted) == serial))
assert bricks_of(converted) == serial, "the server's conversion differs from the serial one"
assert not [name for name in os.listdir(tmp) if ".piece-" in name], os.listdir(tmp)
