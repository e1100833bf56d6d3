"""pvbatch: the plugin's store reader on a damaged and an incomplete store: VTK errors and an
empty output, never a crash; ReadIncomplete opens the incomplete one.

Arguments: the plugin library, then the svx tool (used to make the stores).
"""

import os
import resource
import subprocess
import sys
import tempfile

from paraview.simple import LoadPlugin

plugin, svx = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

with tempfile.TemporaryDirectory() as tmp:
    volume = os.path.join(tmp, "shapes.mha")
    store = os.path.join(tmp, "shapes.svx")
    subprocess.run([svx, "generate", "shapes", volume, "--size", "96"], check=True, capture_output=True)
    subprocess.run([svx, "convert", volume, store, "--kind", "labels", "--brick", "8"], check=True,
                   capture_output=True)
    good = SplitVoxelStoreReader(FileName=store)
    good.UpdatePipeline()
    assert good.GetDataInformation().GetNumberOfPoints() == 96 ** 3

    damaged = os.path.join(tmp, "damaged.svx")
    with open(store, "rb") as f:
        whole = f.read()
    with open(damaged, "wb") as f:
        f.write(whole[: len(whole) // 2])
    broken = SplitVoxelStoreReader(FileName=damaged)
    broken.UpdatePipeline()
    assert broken.GetDataInformation().GetNumberOfPoints() == 0

    # A conversion stopped by a file-size limit leaves an incomplete store.
    incomplete = os.path.join(tmp, "incomplete.svx")
    limit = len(whole) * 3 // 4
    stopped = subprocess.run([svx, "convert", volume, incomplete, "--kind", "labels", "--brick", "8"],
                             capture_output=True, text=True,
                             preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit)))
    assert stopped.returncode == 1 and "file-size limit" in stopped.stderr, stopped.stderr
    refused = SplitVoxelStoreReader(FileName=incomplete)
    refused.UpdatePipeline()
    assert refused.GetDataInformation().GetNumberOfPoints() == 0
    partial = SplitVoxelStoreReader(FileName=incomplete, ReadIncomplete=1)
    partial.UpdatePipeline()
    assert partial.GetDataInformation().GetNumberOfPoints() == 96 ** 3
print("bad store test passed")
