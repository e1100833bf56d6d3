"""Figures for the documentation: what split voxels keep of a volume.

Run with the build's environment:  . build/env.sh && /usr/bin/python3 docs/make_figures.py
Writes docs/split_voxels_shapes.png, and docs/split_voxels_frog.png when ../shared/data is present.
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import vtk  # noqa: E402,F401
from vtkmodules.util import numpy_support  # noqa: E402

import splitvoxel  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))


def to_numpy(image):
    nx, ny, nz = image.GetDimensions()
    return numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)


def convert(image, kind, block):
    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputData(image)
    converter.SetKind(converter.LABELS if kind == "labels" else converter.INTENSITY)
    converter.SetBlockSize(block)
    converter.Update()
    return converter


def resample(converter, rate, extent=None):
    """Sharp values at `rate` samples per voxel; only `extent` (in samples) when given."""
    resampler = splitvoxel.vtkSplitVoxelResampler()
    resampler.SetInputConnection(converter.GetOutputPort())
    resampler.SetSamplingRate(rate)
    if extent:
        resampler.UpdateExtent(extent)
    else:
        resampler.Update()
    return to_numpy(resampler.GetOutput())


def read(path):
    reader = vtk.vtkMetaImageReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def draw_blocks(ax, shape, block, rate, color="white"):
    """Block boundaries, in the pixel units of an image sampled `rate` times per voxel."""
    step = block * rate
    for x in range(0, shape[1] + 1, step):
        ax.axvline(x - 0.5, color=color, lw=0.3, alpha=0.6)
    for y in range(0, shape[0] + 1, step):
        ax.axhline(y - 0.5, color=color, lw=0.3, alpha=0.6)


def figure(volume, kind, block, z, window, title, out):
    converter = convert(volume, kind, block)
    data = converter.GetOutput()
    original = to_numpy(volume)
    at_voxels = resample(converter, 1)
    fine_rate = 8
    (y0, y1), (x0, x1) = window
    zf = z * fine_rate + fine_rate // 2
    fine = resample(converter, fine_rate,
                    (x0 * fine_rate, x1 * fine_rate - 1, y0 * fine_rate, y1 * fine_rate - 1, zf, zf))
    cmap = "tab20" if kind == "labels" else "gray"
    vmin, vmax = original.min(), original.max()
    fig, axes = plt.subplots(1, 3, figsize=(12, 4.8))
    axes[0].imshow(original[z, y0:y1, x0:x1], cmap=cmap, vmin=vmin, vmax=vmax, interpolation="nearest")
    axes[0].set_title("input voxels")
    axes[1].imshow(at_voxels[z, y0:y1, x0:x1], cmap=cmap, vmin=vmin, vmax=vmax, interpolation="nearest")
    equal = (at_voxels == original).mean()
    axes[1].set_title("split voxels, sampled at the voxels\n%.1f %% of all voxels equal" % (100 * equal))
    axes[2].imshow(fine[0], cmap=cmap, vmin=vmin, vmax=vmax, interpolation="nearest")
    draw_blocks(axes[2], ((y1 - y0) * fine_rate, (x1 - x0) * fine_rate), block, fine_rate)
    axes[2].set_title("sampled 8x finer: one plane per %d^3 block\n%.1f %% of the blocks are split"
                      % (block, 100 * data.GetSplitFraction(0)))
    for ax in axes:
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(out, dpi=110)
    print("wrote", out)


def shapes():
    from subprocess import run
    svx = os.environ.get("SVX_BIN", "svx")
    path = os.path.join(here, "..", "build", "shapes-figure.vti")
    run([svx, "generate", "shapes", path, "--size", "96"], check=True)
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    os.remove(path)
    return reader.GetOutput()


figure(shapes(), "labels", 2, 33, ((0, 64), (0, 96)),
       "Shapes scene (96^3 labels), N = 2, M = 2: slice 33 through the sphere, box and cone",
       os.path.join(here, "split_voxels_shapes.png"))

frog = os.path.join(os.environ.get("SVX_DATA_DIR", os.path.join(here, "..", "..", "shared", "data")),
                    "labels_frog", "frogtissue.mhd")
if os.path.exists(frog):
    figure(read(frog), "labels", 2, 70, ((150, 230), (180, 260)),
           "labels_frog (500 x 470 x 136), N = 2, M = 2: slice 70", os.path.join(here, "split_voxels_frog.png"))
else:
    print("skipped the frog figure: %s is absent" % frog, file=sys.stderr)
