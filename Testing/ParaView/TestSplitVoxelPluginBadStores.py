"""pvbatch: the plugin's store reader on a damaged and an incomplete store and on a text file
named .svx: VTK errors and an empty output, never a crash, also when shown with the Split Voxel
representation; ReadIncomplete opens the incomplete one.

Arguments: the plugin library, then the svx tool (used to make the stores).
"""

import os
import resource
import subprocess
import sys
import tempfile

from paraview.simple import ColorBy, CreateRenderView, Hide, LoadPlugin, OpenDataFile, Render, Show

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

    # A text file named .svx: opened by extension, no reader takes it (the store reader's
    # CanReadFile says no), and ParaView says so; read by the store reader itself, an error and
    # no data.
    text = os.path.join(tmp, "notes.svx")
    with open(text, "w") as f:
        f.write("not a store\n")
    try:
        OpenDataFile(text)
        raise AssertionError("a text file opened as a store")
    except RuntimeError as e:
        assert "No reader found" in str(e), e
    opened = SplitVoxelStoreReader(FileName=text)
    opened.UpdatePipeline()
    assert opened.GetDataInformation().GetNumberOfPoints() == 0

    # Shown with the Split Voxel representation: the empty ones draw nothing, the incomplete
    # store opened anyway draws its levels.
    view = CreateRenderView()
    view.ViewSize = [200, 200]
    for source in (broken, refused, opened, partial):
        display = Show(source, view)
        display.SetRepresentationType("Split Voxel")
        if source is partial:
            ColorBy(display, ("FIELD", "labels"))
        Render(view)
        Hide(source, view)
print("bad store test passed")
