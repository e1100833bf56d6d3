"""pvbatch: load the SplitVoxel plugin, convert a labelled volume, resample it, render it.

Arguments: the plugin library, then the svx tool (used to generate the input volume).
"""

import json
import os
import subprocess
import sys
import tempfile

from paraview import servermanager
from paraview.simple import (GetActiveViewOrCreate, LoadPlugin, OpenDataFile, Render, SaveScreenshot, Show,
                             Sphere, XMLImageDataReader)
from vtkmodules.util import numpy_support

plugin, svx = sys.argv[1], sys.argv[2]
# LoadPlugin adds the plugin's proxies (SplitVoxelConverter, SplitVoxelResampler, SplitVoxelStoreReader)
# to globals().
LoadPlugin(plugin, remote=False, ns=globals())

with tempfile.TemporaryDirectory() as tmp:
    volume = os.path.join(tmp, "shapes.vti")
    subprocess.run([svx, "generate", "shapes", volume, "--size", "48"], check=True)
    reader = XMLImageDataReader(FileName=[volume])
    reader.UpdatePipeline()

    converter = SplitVoxelConverter(Input=reader)
    converter.Kind = "Labels"
    converter.UpdatePipeline()
    info = converter.GetDataInformation()
    # The split-voxel data travels as a vtkImageData with the input's geometry.
    assert info.GetDataSetTypeAsString() == "vtkImageData", info.GetDataSetTypeAsString()
    assert tuple(info.GetBounds()) == tuple(reader.GetDataInformation().GetBounds()), info.GetBounds()

    resampler = SplitVoxelResampler(Input=converter)
    resampler.UpdatePipeline()
    original = servermanager.Fetch(reader)
    resampled = servermanager.Fetch(resampler)
    a = numpy_support.vtk_to_numpy(original.GetPointData().GetArray("labels"))
    b = numpy_support.vtk_to_numpy(resampled.GetPointData().GetArray("labels"))
    agreement = float((a == b).mean())
    print("resampled labels equal to the input: %.4f" % agreement)
    assert agreement > 0.97, agreement

    resampler.SamplingRate = 2
    resampler.UpdatePipeline()
    assert resampler.GetDataInformation().GetNumberOfPoints() == 8 * a.size

    # The converter streams into a store, which the reader opens; the pyramids come with it.
    store = os.path.join(tmp, "shapes.svx")
    converter.StoreFile = store
    converter.Baselines = 1
    converter.BrickSize = 8
    converter.UpdatePipeline()
    assert os.path.getsize(store) > 0
    stored = SplitVoxelStoreReader(FileName=store)
    stored.UpdatePipeline()
    # The Information panel's view of the levels: field arrays of a component per split level.
    described = json.loads(subprocess.run([svx, "info", store, "--json"], check=True, capture_output=True,
                                          text=True).stdout)["levels"]
    numbers, fractions = stored.FieldData["SplitVoxelLevels"], stored.FieldData["SplitFractions"]
    assert numbers.GetNumberOfComponents() == len(described) > 1, (numbers.GetNumberOfComponents(), described)
    for c, level in enumerate(described):
        assert numbers.GetRange(c)[0] == level["level"], (c, numbers.GetRange(c), level["level"])
        assert abs(fractions.GetRange(c)[0] - level["split_fraction"]) < 1e-12, (c, fractions.GetRange(c))
    print("levels in the Information panel: %s" % [(l["level"], round(l["split_fraction"], 4)) for l in described])
    coarse = SplitVoxelResampler(Input=stored)
    coarse.Representation = "Nearest"
    coarse.Level = 2
    coarse.UpdatePipeline()
    nearest = numpy_support.vtk_to_numpy(servermanager.Fetch(coarse).GetPointData().GetArray("labels"))
    assert nearest.size == a.size
    print("nearest level 2 equal to the input: %.4f" % float((nearest == a).mean()))
    assert 0.5 < float((nearest == a).mean()) < 1.0

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [301, 300]
    Show(resampler, view)
    Render(view)
    screenshot = os.path.join(tmp, "plugin.png")
    SaveScreenshot(screenshot, view)
    assert os.path.getsize(screenshot) > 0

    # Two spheres voxelized, the later one winning where they overlap; together they hold their
    # union's volume: 4/3 pi (10^3 + 6^3) less the lens they share (d = 8), 569.7.
    big = Sphere(Radius=10.0, ThetaResolution=64, PhiResolution=64)
    small = Sphere(Center=[8.0, 0.0, 0.0], Radius=6.0, ThetaResolution=64, PhiResolution=64)
    voxelizer = SplitVoxelVoxelizer(Input=[big, small])
    voxelizer.Resolution = 64
    voxelizer.UpdatePipeline()
    image = servermanager.Fetch(voxelizer)
    labels = numpy_support.vtk_to_numpy(image.GetPointData().GetArray("Labels"))
    voxel = image.GetSpacing()[0] ** 3
    both = (labels > 0).sum() * voxel
    print("voxelized spheres: labels %s, occupied volume %.1f" % (sorted(set(labels.tolist())), both))
    assert sorted(set(labels.tolist())) == [0, 1, 2]
    union = 4.0 / 3.0 * 3.14159265 * (1000.0 + 216.0) - 3.14159265 * 64.0 * 272.0 / 96.0
    assert abs(both / union - 1.0) < 0.03, both / union

    # The store's level 0 (the input) exported as an OpenVDB file, opened by extension: the input.
    vdb = os.path.join(tmp, "shapes.vdb")
    subprocess.run([svx, "export", store, vdb, "--level", "0", "--mode", "nearest"], check=True)
    opened = OpenDataFile(vdb, GridName="labels")  # it has no float grid, the default
    assert opened.GetXMLName() == "SplitVoxelVDBReader", opened.GetXMLName()
    grid = servermanager.Fetch(opened)
    assert grid.GetDimensions() == original.GetDimensions()
    assert (numpy_support.vtk_to_numpy(grid.GetPointData().GetArray("labels")) == a).all()

    # Cancelled as ParaView's progress bar cancels (AbortExecute from a progress event): the
    # store is left incomplete, never broken, and converting again finishes it, as a conversion
    # never cancelled would.
    large = os.path.join(tmp, "large.vti")
    subprocess.run([svx, "generate", "shapes", large, "--size", "160"], check=True, stdout=subprocess.DEVNULL)
    cancelled = os.path.join(tmp, "cancelled.svx")
    converting = SplitVoxelConverter(Input=XMLImageDataReader(FileName=[large]))
    converting.Kind = "Labels"
    converting.StoreFile = cancelled
    algorithm = converting.GetClientSideObject()
    seen = []

    def cancel(caller, event):
        seen.append(caller.GetProgress())
        if caller.GetProgress() > 0.2:
            caller.SetAbortExecute(1)

    tag = algorithm.AddObserver("ProgressEvent", cancel)
    converting.UpdatePipeline()
    algorithm.RemoveObserver(tag)
    algorithm.SetAbortExecute(0)
    # The pipeline ends every execution with a progress of 1.
    stopped = max(p for p in seen if p < 1.0)
    print("cancelled at progress %.2f after %d progress events" % (stopped, len(seen)))
    assert len(seen) >= 3 and seen == sorted(seen) and stopped < 0.3, seen

    def info(store):
        out = subprocess.run([svx, "info", store, "--json"], check=True, capture_output=True, text=True).stdout
        return json.loads(out)

    assert not info(cancelled)["complete"], "a cancelled conversion's store says it is incomplete"
    converting.SMProxy.MarkModified(converting.SMProxy)
    converting.UpdatePipeline()
    finished = info(cancelled)
    whole = os.path.join(tmp, "whole.svx")
    subprocess.run([svx, "convert", large, whole, "--kind", "labels"], check=True, stdout=subprocess.DEVNULL)
    reference = info(whole)
    assert finished["complete"]
    assert [l["split_voxels"] for l in finished["levels"]] == [l["split_voxels"] for l in reference["levels"]]
print("plugin test passed")
