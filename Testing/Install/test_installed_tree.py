"""The installed tree, used as another project would (run by /usr/bin/python3 under xvfb-run):
cmake --install into a temporary prefix; no installed file's run path, and no installed text
file, names the build folder; a project asking for SplitVoxel alone builds (VTK comes with it);
Examples/Cxx configured with find_package(SplitVoxel) against the
prefix, built and run offscreen; the Python examples run with only the prefix's package folder
on the Python path; the ParaView example in pvpython with the installed plugin. Their pictures
are compared with baselines in Testing/Baselines (SVX_WRITE_BASELINES=1 rewrites them), and the
Python pipeline's with the C++ one's (the same pipeline, so the same picture).

Arguments: the build folder, the source folder.
"""

import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader

build, source = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
baselines = source / "Testing" / "Baselines"
work = pathlib.Path(tempfile.mkdtemp(prefix="svx-install-"))
prefix = work / "prefix"
# Nothing of the build: no LD_LIBRARY_PATH, PYTHONPATH or plugin path into it.
clean = {k: v for k, v in os.environ.items() if k not in ("LD_LIBRARY_PATH", "PYTHONPATH", "PV_PLUGIN_PATH")}


def run(command, **extra):
    print("+", " ".join(str(c) for c in command), flush=True)
    return subprocess.run([str(c) for c in command], check=True, env={**clean, **extra}, stdout=subprocess.PIPE,
                          text=True).stdout


run(["cmake", "--install", build, "--prefix", prefix])
svx = prefix / "bin" / "svx"

# 1. Nothing installed points into the build folder.
for path in prefix.rglob("*"):
    if not path.is_file():
        continue
    data = path.read_bytes()
    if data[:4] == b"\x7fELF":
        dynamic = run(["readelf", "-d", path])
        paths = [line for line in dynamic.splitlines() if "RPATH" in line or "RUNPATH" in line]
        assert all(str(build) not in line for line in paths), (path, paths)
    elif str(build).encode() in data:
        raise AssertionError("%s names the build folder" % path)

# 2. The CMake package alone brings VTK: a project that asks for nothing else builds against it.
alone = work / "alone"
alone.mkdir()
(alone / "CMakeLists.txt").write_text("""cmake_minimum_required(VERSION 3.16)
project(Alone LANGUAGES C CXX)
find_package(SplitVoxel 0.1 REQUIRED)
add_executable(alone alone.cxx)
target_link_libraries(alone PRIVATE SplitVoxel::Rendering)
""")
(alone / "alone.cxx").write_text("""#include <vtkNew.h>
#include <vtkSplitVoxelVolumeMapper.h>
int main() { vtkNew<vtkSplitVoxelVolumeMapper> mapper; return mapper->GetPixelTolerance() > 0 ? 0 : 1; }
""")
run(["cmake", "-S", alone, "-B", alone / "build", "-G", "Ninja", "-DCMAKE_PREFIX_PATH=%s" % prefix])
run(["cmake", "--build", alone / "build"])
run([alone / "build" / "alone"])

# 3. The C++ example, a project of its own.
volume = work / "shapes.vti"
run([svx, "generate", "shapes", volume, "--size", "64"])
example = work / "cxx"
run(["cmake", "-S", source / "Examples" / "Cxx", "-B", example, "-G", "Ninja", "-DCMAKE_PREFIX_PATH=%s" % prefix])
run(["cmake", "--build", example])
cxx_png = work / "cxx.png"
run([example / "RenderVolume", volume, "--labels", "--offscreen", cxx_png])

# 4. The Python examples, with only the prefix's package folder on the path.
packages = [p for p in prefix.glob("lib/python3*/dist-packages") if (p / "splitvoxel").is_dir()]
assert len(packages) == 1, packages
python = {"PYTHONPATH": str(packages[0])}
examples = source / "Examples" / "Python"
python_png = work / "python.png"
run([sys.executable, examples / "render_volume.py", volume, "--labels", "--offscreen", python_png], **python)
labels_png, live_png = work / "label_colours.png", work / "live.png"
run([sys.executable, examples / "label_colours.py", "--offscreen", labels_png], **python)
run([sys.executable, examples / "live_transfer_function.py", "--offscreen", live_png], **python)

# Without an X display the examples say what to do instead of aborting in VTK.
for command, extra in (([example / "RenderVolume", volume, "--offscreen", work / "none.png"], {}),
                       ([sys.executable, examples / "render_volume.py", volume, "--offscreen", work / "none.png"],
                        python)):
    env = {k: v for k, v in {**clean, **extra}.items() if k != "DISPLAY"}
    refused = subprocess.run([str(c) for c in command], env=env, capture_output=True, text=True)
    assert refused.returncode == 1 and "xvfb-run" in refused.stderr, (command, refused.returncode, refused.stderr)
    assert not (work / "none.png").exists()
print("without a display: refused with a message")

# 5. The ParaView example, with the installed plugin.
store = work / "shapes.svx"
run([svx, "convert", volume, store, "--kind", "labels"])
plugin = next(prefix.glob("lib/*/paraview-*/plugins/SplitVoxel/SplitVoxel.so"))
paraview_png = work / "paraview.png"
# Through the ParaView tests' retry of Debian's occasional "bad X server connection".
run(["/bin/sh", source / "Testing" / "ParaView" / "pvbatch_retrying.sh", shutil.which("pvpython"),
     source / "Examples" / "ParaView" / "store_screenshot.py", store, paraview_png, plugin])


def compare(a, b):
    """svx compare's figures (the installed svx): at most 0.2 % of the pixels off by more than 8."""
    figures = json.loads(run([svx, "compare", a, b, "--json"]))
    print("%s against %s: %s" % (a.name, b.name, figures), flush=True)
    return figures


def lit(png):
    """The fraction of pixels unlike the corner's (the background)."""
    reader = vtkPNGReader()
    reader.SetFileName(str(png))
    reader.Update()
    pixels = numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    return float((np.abs(pixels - pixels[0]).sum(axis=1) > 24).mean())


same = compare(python_png, cxx_png)
assert same["fraction_over"] <= 0.002, same
for png, baseline in ((cxx_png, "example_cxx_labels.png"), (labels_png, "example_label_colours.png"),
                      (live_png, "example_live_transfer_function.png"), (paraview_png, "example_paraview_store.png")):
    drawn = lit(png)
    print("%s: %.3f of the pixels drawn" % (png.name, drawn))
    assert 0.03 < drawn < 0.9, (png, drawn)
    if os.environ.get("SVX_WRITE_BASELINES") == "1":
        shutil.copyfile(png, baselines / baseline)
        continue
    figures = compare(png, baselines / baseline)
    assert figures["fraction_over"] <= 0.002 and (figures["psnr_db"] is None or figures["psnr_db"] > 40), figures
shutil.rmtree(work)
print("the installed tree works")
