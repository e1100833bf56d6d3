"""pvpython client of a pvserver on localhost (one process, or several under MPI): opens a store
on the server, shows it as Split Voxel at 800x600 and reports how much each server process grew
while drawing it (VmRSS from /proc, the processes found by name on this machine), and saves the
picture for comparing rank counts.

    Testing/ParaView/client_server.sh RANKS pvserver pvpython Benchmarks/parallel/ranks_memory.py \\
        build/Plugin/.../SplitVoxel.so STORE PICTURE.png

prints one JSON line: ranks, per_rank_growth_mib (largest first), per_rank_peak_mib (each
process's high-water mark, VmHWM, in the same order), frame_ms.
"""

import json
import subprocess
import sys
import time

from paraview.simple import (ColorBy, Connect, CreateRenderView, LoadPlugin, OpenDataFile, Render, SaveScreenshot,
                             Show)

port, plugin, store, picture = int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]
assert Connect("localhost", port), "no server on port %d" % port
LoadPlugin(plugin, remote=False, ns=globals())
LoadPlugin(plugin, remote=True, ns=globals())


def server_rss_mib(key="VmRSS:"):
    """Each pvserver process's resident memory (or its high-water mark: VmHWM:), by pid."""
    pids = subprocess.run(["pgrep", "-x", "pvserver"], capture_output=True, text=True).stdout.split()
    rss = {}
    for pid in pids:
        with open("/proc/%s/status" % pid) as f:
            for line in f:
                if line.startswith(key):
                    rss[pid] = int(line.split()[1]) / 1024.0
    return rss


view = CreateRenderView()
view.ViewSize = [800, 600]
view.OrientationAxesVisibility = 0
view.Background = [0.1, 0.1, 0.2]
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
source = OpenDataFile(store)
display = Show(source, view)
display.SetRepresentationType("Split Voxel")
ColorBy(display, ("FIELD", source.FieldData.keys()[0]))  # the converted scalars' name
view.ResetCamera()
before = server_rss_mib()
start = time.perf_counter()
Render(view)
frame_ms = 1000.0 * (time.perf_counter() - start)
SaveScreenshot(picture, view, ImageResolution=[800, 600])
after = server_rss_mib()
peaks = server_rss_mib("VmHWM:")
order = sorted(after, key=lambda p: after[p] - before.get(p, after[p]), reverse=True)
print(json.dumps({"ranks": len(after),
                  "per_rank_growth_mib": [round(after[p] - before.get(p, after[p]), 1) for p in order],
                  "per_rank_peak_mib": [round(peaks.get(p, 0.0), 1) for p in order],
                  "frame_ms": round(frame_ms, 1)}))
