"""Rendering evaluation (issues 4 and 8): image quality of split voxels against the nearest and
trilinear pyramids, and a figure like the paper's Fig. 6. The speed tables of the same report
are render_speed.py's, the profile of a frame is written by hand: both are sections of the
report (report_sections.py) that this script keeps.

Run it with the build's environment under an X server (./setup.sh bench does):
    . build/env.sh && xvfb-run -a /usr/bin/python3 Benchmarks/render_benchmark.py [--quick]
It writes docs/benchmarks/rendering.md, rendering.json and the figures next to them.

Quality (issue 8): headless renders (vtkSplitVoxelVolumeMapper.RenderToImage) of every volume
of ../shared/data, converted by `svx convert --baselines` into stores under build/bench-stores.
The reference is the input itself: level 0 of the trilinear pyramid for intensities (drawn as
VTK draws a CT by default) and of the nearest pyramid for labels. For each representation and
level: the PSNR of the shaded RGB image over black, the IoU of the silhouettes (pixels with
opacity >= 0.5) and, for labels, the fraction of pixels whose first-hit label differs from the
reference's. "split" is the default reconstruction (smooth, gradient shading, edge ramp);
"split constant" the rules before it (constant cells, plane shading, sharp planes).
"""

import argparse
import json
import subprocess
import math
import os
import platform
import statistics
import sys
import time

import numpy as np
import vtk
from vtkmodules.util import numpy_support

import splitvoxel

from report_sections import read_section, section

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DATA = os.environ.get("SVX_DATA_DIR", os.path.join(ROOT, "..", "shared", "data"))
OUT = os.path.join(ROOT, "docs", "benchmarks")
SVX = os.environ.get("SVX_BIN", os.path.join(ROOT, "build", "bin", "svx"))
STORES = os.path.join(ROOT, "build", "bench-stores")

MODES = ("split", "split constant", "nearest", "linear")
# The mapper settings of each row of the quality tables.
MODE_SETTINGS = {
    "split": {"ReconstructionMode": "Split"},
    "split constant": {"ReconstructionMode": "Split", "SplitReconstruction": "Constant", "SplitShading": "Planes",
                       "EdgeWidth": 0.0},
    "nearest": {"ReconstructionMode": "Nearest"},
    "linear": {"ReconstructionMode": "Linear"},
}

# Frog tissues: (label, name, rgb, opacity per unit distance).
FROG_TISSUES = [
    (1, "blood", (0.8, 0.1, 0.1), 0.3),
    (2, "brain", (0.9, 0.7, 0.6), 0.3),
    (3, "duodenum", (0.7, 0.6, 0.3), 0.3),
    (4, "eye_retina", (0.3, 0.2, 0.1), 0.5),
    (5, "eye_white", (0.9, 0.9, 0.9), 0.5),
    (6, "heart", (0.7, 0.2, 0.2), 0.3),
    (7, "ileum", (0.8, 0.5, 0.3), 0.3),
    (8, "kidney", (0.7, 0.3, 0.3), 0.3),
    (9, "l_intestine", (0.8, 0.6, 0.4), 0.3),
    (10, "liver", (0.6, 0.3, 0.2), 0.3),
    (11, "lung", (0.9, 0.6, 0.6), 0.3),
    (12, "nerve", (0.9, 0.9, 0.3), 0.3),
    (13, "skeleton", (0.95, 0.92, 0.8), 0.9),
    (14, "spleen", (0.5, 0.2, 0.4), 0.3),
    (15, "stomach", (0.8, 0.5, 0.5), 0.3),
]

# name: (file, kind, opacity points in data units (intensities)).
DATASETS = {
    "labels_frog": ("labels_frog/frogtissue.mhd", "labels", None),
    "labels_digimouse": ("labels_digimouse/digimouse_labels.mha", "labels", None),
    "ct_labels_totalseg_abdomen": ("ct_labels_totalseg_abdomen/labels.nii.gz", "labels", None),
    "mri_labels_brain_freesurfer": ("mri_labels_brain_freesurfer/aparc.a2009s+aseg.nii.gz", "labels", None),
    "microct_trabecular_bone_large": ("microct_trabecular_bone_large/trabecular_bone_Ti_2923_D_1.mha", "intensity",
                                      [(0, 0), (70, 0), (120, 0.4), (255, 0.9)]),
    "microct_trabecular_bone": ("microct_trabecular_bone/trabecular_bone_3155_D_4_bc.mha", "intensity",
                                [(0, 0), (70, 0), (120, 0.4), (255, 0.9)]),
    "ct_engine": ("ct_engine/engine.vti", "intensity", [(0, 0), (90, 0), (150, 0.3), (255, 0.9)]),
    "ct_bonsai": ("ct_bonsai/bonsai.vti", "intensity", [(0, 0), (40, 0), (100, 0.3), (255, 0.9)]),
    "ct_tooth": ("ct_tooth/tooth.mha", "intensity", [(0, 0), (100, 0), (160, 0.3), (255, 0.9)]),
    "ct_chest_lidc": ("ct_chest_lidc/LIDC2.vti", "intensity", [(0, 0), (60, 0), (120, 0.3), (255, 0.9)]),
    "ct_headsq": ("ct_headsq/headsq.mha", "intensity", [(0, 0), (900, 0), (1400, 0.3), (3926, 0.9)]),
    "angio_aneurism": ("angio_aneurism/aneurism.vti", "intensity", [(0, 0), (40, 0), (100, 0.3), (255, 0.9)]),
    "ct_totalseg_abdomen": ("ct_labels_totalseg_abdomen/ct.nii.gz", "intensity",
                            [(-1207, 0), (150, 0), (400, 0.3), (3382, 0.9)]),
    "mri_head_small": ("mri_head_small/HeadMRVolume.mhd", "intensity", [(0, 0), (40, 0), (100, 0.2), (255, 0.8)]),
    "mri_brain_freesurfer": ("mri_labels_brain_freesurfer/norm.nii.gz", "intensity",
                             [(0, 0), (50, 0), (90, 0.15), (130, 0.8)]),
}
# Bricks smaller than the default 32^3 for the smaller volumes, so that every volume has levels
# 1 to 4 to evaluate (a level exists while the one below it spans more than one brick).
BRICKS = {"ct_labels_totalseg_abdomen": 8, "ct_totalseg_abdomen": 8, "ct_headsq": 8, "mri_head_small": 4,
          "ct_tooth": 16, "mri_labels_brain_freesurfer": 16, "mri_brain_freesurfer": 16, "ct_bonsai": 16,
          "ct_engine": 16, "ct_chest_lidc": 16, "angio_aneurism": 16, "microct_trabecular_bone": 16}
# Datasets whose levels figure the report shows.
FIGURES = ("labels_frog", "microct_trabecular_bone_large", "mri_brain_freesurfer", "ct_engine")


def read_with(reader, path, output):
    """The output of a reader of `path`, shallow-copied into `output`."""
    reader.SetFileName(path)
    reader.Update()
    output.ShallowCopy(reader.GetOutput())
    return output


def read(path):
    """A volume VTK's Python readers open (MetaImage, NIfTI; .vti only through svx, whose
    parser works around Debian 12's expat)."""
    reader = vtk.vtkNIFTIImageReader() if path.endswith((".nii", ".nii.gz")) else vtk.vtkMetaImageReader()
    return read_with(reader, path, vtk.vtkImageData())


def label_values(path):
    scalars = read(path).GetPointData().GetScalars()
    return [int(v) for v in np.unique(numpy_support.vtk_to_numpy(scalars))]


def label_colour(i):
    """A distinct colour per label index (golden-angle hues)."""
    import colorsys
    return colorsys.hsv_to_rgb((i * 0.618033988749895) % 1.0, 0.65, 0.95)


def volume_property(name, data, labels):
    """The transfer function of each dataset, as a VTK volume property every mapper uses."""
    prop = vtk.vtkVolumeProperty()
    prop.ShadeOn()
    prop.SetScalarOpacityUnitDistance(min(data.GetSpacing()))
    colour = vtk.vtkColorTransferFunction()
    opacity = vtk.vtkPiecewiseFunction()
    kind, points = DATASETS[name][1], DATASETS[name][2]
    if kind == "labels":
        # Steps between labels, so that interpolation can never blend two of them; VTK samples
        # the labels with nearest interpolation. The frog keeps its tissue colours.
        tissues = {label: (rgb, alpha) for label, _, rgb, alpha in FROG_TISSUES} if name == "labels_frog" else {}
        colour.AddRGBPoint(0, 0, 0, 0)
        opacity.AddPoint(0, 0)
        shown = [l for l in labels if l != 0 and (not tissues or l in tissues)]
        for i, label in enumerate(shown):
            rgb, alpha = tissues.get(label, (label_colour(i), 0.3 + 0.6 * (i % 3) / 2))
            for x in (label - 0.49, label + 0.49):
                colour.AddRGBPoint(x, *rgb)
                opacity.AddPoint(x, alpha)
            if label + 1 not in shown:
                colour.AddRGBPoint(label + 0.51, 0, 0, 0)
                opacity.AddPoint(label + 0.51, 0)
        prop.SetInterpolationTypeToNearest()
    else:
        lo, hi = points[0][0], points[-1][0]
        for f, rgb in ((0.0, (0.3, 0.2, 0.15)), (0.35, (0.75, 0.5, 0.35)), (0.63, (0.95, 0.85, 0.7)),
                       (1.0, (1.0, 1.0, 0.95))):
            colour.AddRGBPoint(lo + f * (hi - lo), *rgb)
        for x, a in points:
            opacity.AddPoint(x, a)
        prop.SetInterpolationTypeToLinear()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    return prop


def set_view(renderer, bounds, azimuth, elevation, zoom):
    """The svx render camera: VTK's reset for the bounds, looking down -Z, then orbit and zoom."""
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 0, 1)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera(bounds)
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    camera.Zoom(zoom)
    renderer.ResetCameraClippingRange(bounds)


def headless(data, prop, view, mode, level, size):
    mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
    mapper.SetInputData(data)
    for key, value in MODE_SETTINGS[mode].items():
        if isinstance(value, str):
            getattr(mapper, "Set%sTo%s" % (key, value))()
        else:
            getattr(mapper, "Set" + key)(value)
    mapper.SetLevel(level)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    set_view(renderer, data.GetBounds(), *view)
    out = vtk.vtkImageData()
    if not mapper.RenderToImage(renderer, volume, size[0], size[1], out):
        raise RuntimeError("RenderToImage failed for %s level %d" % (mode, level))
    width, height = size
    rgba = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("RGBA")).reshape(height, width, 4).copy()
    hits = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("HitValue")).reshape(height, width).copy()
    return rgba, hits


def psnr(a, b):
    mse = float(np.mean((np.clip(a[:, :, :3], 0, 1) - np.clip(b[:, :, :3], 0, 1)) ** 2))
    return float("inf") if mse == 0 else 10.0 * math.log10(1.0 / mse)


def silhouette_iou(a, b):
    sa, sb = a[:, :, 3] >= 0.5, b[:, :, 3] >= 0.5
    union = np.logical_or(sa, sb).sum()
    return float(np.logical_and(sa, sb).sum() / union) if union else 1.0


def label_disagreement(hits, reference):
    """Pixels where the image or the reference hit something, and the hit values differ."""
    either = ~(np.isnan(hits) & np.isnan(reference))
    differ = either & ~((hits == reference) | (np.isnan(hits) & np.isnan(reference)))
    return float(differ.sum() / max(either.sum(), 1))


def level_bytes(data, mode, level, value_bytes):
    if mode.startswith("split"):
        return int(data.GetLevelBytes(level))
    dims = data.GetDimensions()
    return int(np.prod([-(-d // (1 << level)) for d in dims])) * value_bytes


def quality(name, kind, data, prop, views, size):
    levels = [data.GetLevelNumber(i) for i in range(data.GetNumberOfLevels())]
    bytes_per_cell = data.GetLevelBytes(levels[0]) / np.prod(level_dims(data, levels[0]))
    value_bytes = int(round((bytes_per_cell - 4) / 2))  # a split cell: a 4-byte plane and two values
    reference_mode = "nearest" if kind == "labels" else "linear"
    rows = []
    images = {}
    for v, view in enumerate(views):
        reference, reference_hits = headless(data, prop, view, reference_mode, 0, size)
        images[(v, "reference", 0)] = reference
        for mode in MODES:
            for level in ([0] if not mode.startswith("split") else []) + levels:
                if (mode, level) == (reference_mode, 0):
                    rgba, hits = reference, reference_hits
                else:
                    rgba, hits = headless(data, prop, view, mode, level, size)
                images[(v, mode, level)] = rgba
                row = {"view": v, "mode": mode, "level": level, "bytes": level_bytes(data, mode, level, value_bytes),
                       "psnr": psnr(rgba, reference), "silhouette_iou": silhouette_iou(rgba, reference)}
                if kind == "labels":
                    row["label_disagreement"] = label_disagreement(hits, reference_hits)
                rows.append(row)
    # Mean over the views.
    table = {}
    for row in rows:
        key = (row["mode"], row["level"])
        table.setdefault(key, []).append(row)
    summary = []
    for (mode, level), group in sorted(table.items(), key=lambda kv: (MODES.index(kv[0][0]), kv[0][1])):
        entry = {"mode": mode, "level": level, "bytes": group[0]["bytes"]}
        for metric in ("psnr", "silhouette_iou", "label_disagreement"):
            if metric in group[0]:
                entry[metric] = statistics.fmean(r[metric] for r in group)
        summary.append(entry)
    return summary, images, levels


def level_dims(data, level):
    dims = [0, 0, 0]
    data.GetLevelDimensions(level, dims)
    return dims


def figure(name, images, levels, path):
    """Rows per mode, columns levels, view 0 (the paper's Fig. 6 layout)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    columns = [0] + levels
    fig, axes = plt.subplots(len(MODES), len(columns), figsize=(2.4 * len(columns), 2.0 * len(MODES) + 0.3))
    for r, mode in enumerate(MODES):
        for c, level in enumerate(columns):
            ax = axes[r][c]
            ax.set_xticks([])
            ax.set_yticks([])
            key = (0, mode, level) if (0, mode, level) in images else None
            if key is None:
                ax.set_facecolor("white")
                ax.text(0.5, 0.5, "(input level:\nnone for split)", ha="center", va="center", fontsize=8)
            else:
                ax.imshow(np.clip(images[key][::-1, :, :3], 0, 1))
            if r == 0:
                ax.set_title("level %d" % level, fontsize=10)
            if c == 0:
                ax.set_ylabel(mode, fontsize=10)
    fig.suptitle(name, fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def equal_bytes_rows(summary):
    """Split level L beside the pyramids' level L - 1: 6 bytes per 8 cells of the finer level
    against 8 bytes, so split has 0.75x the bytes."""
    by = {(e["mode"], e["level"]): e for e in summary}
    rows = []
    for e in summary:
        if e["mode"] == "split" and ("nearest", e["level"] - 1) in by:
            rows.append([by.get((mode, e["level"] - (0 if mode.startswith("split") else 1))) for mode in MODES])
    return rows


def targets(kind, summary):
    """Issue 8's targets per level: intensities, split's PSNR at least linear's (within 2 dB at
    level 1) and its IoU at least linear's from level 2; labels, from level 2, split's label
    disagreement at most half the better pyramid's and its IoU at least the better one's."""
    by = {(e["mode"], e["level"]): e for e in summary}
    checks = []
    for e in summary:
        if e["mode"] != "split" or ("linear", e["level"]) not in by:
            continue
        level, n, l = e["level"], by[("nearest", e["level"])], by[("linear", e["level"])]
        if kind == "labels":
            if level < 2:
                continue
            best = min(n["label_disagreement"], l["label_disagreement"])
            ratio = e["label_disagreement"] / best if best > 0 else float("inf")
            iou = max(n["silhouette_iou"], l["silhouette_iou"])
            checks.append({"level": level, "disagreement_ratio": ratio, "iou_margin": e["silhouette_iou"] - iou,
                           "met": ratio <= 0.5 and e["silhouette_iou"] >= iou})
        else:
            margin = e["psnr"] - l["psnr"]
            iou_margin = e["silhouette_iou"] - l["silhouette_iou"]
            met = margin >= -2.0 if level == 1 else (margin >= 0.0 and iou_margin >= 0.0)
            checks.append({"level": level, "psnr_margin": margin, "iou_margin": iou_margin, "met": met})
    return checks


def fmt(value, digits=3):
    return "—" if value is None else ("%.*f" % (digits, value))


def summary_table(report):
    """One line per dataset and level: the targets and how far each is from them."""
    lines = ["## Targets (issue 8)", "",
             "Intensities: split PSNR − linear PSNR (at least 0 dB from level 2, −2 dB at level 1) and split IoU − "
             "linear IoU (at least 0 from level 2). Labels: split label disagreement ÷ the better pyramid's (at most "
             "0.5 from level 2) and split IoU − the better pyramid's (at least 0).", "",
             "| dataset | kind | level | PSNR margin dB / disagreement ratio | IoU margin | met |", "|---|---|---|---|---|---|"]
    for name, result in report["datasets"].items():
        for c in result["targets"]:
            first = ("%.3f" % c["disagreement_ratio"]) if result["kind"] == "labels" else ("%+.2f" % c["psnr_margin"])
            lines.append("| %s | %s | %d | %s | %+.4f | %s |" % (
                name, result["kind"], c["level"], first, c["iou_margin"], "yes" if c["met"] else "**no**"))
    return lines + [""]


def markdown(report):
    lines = ["# Rendering benchmark and evaluation", "",
             "Generated by `Benchmarks/render_benchmark.py` (`./setup.sh bench`) on %s, %d cores, "
             "%s. Timings are medians over the views of one run; only the ratios between the "
             "numbers of one run mean anything. Quality: %d views at %dx%d; reference: level 0 of the "
             "trilinear pyramid for intensities, of the nearest pyramid for labels. Rows: %s." % (
                 report["machine"], report["cores"], report["date"], report["quality_views"],
                 report["quality_size"][0], report["quality_size"][1], ", ".join(MODES)), ""]
    lines += summary_table(report)
    # The sections other scripts and people write, kept as they are.
    for name in ("speed", "profile"):
        kept = read_section(os.path.join(OUT, "rendering.md"), name)
        if kept is not None:
            lines += section(name, kept).splitlines() + [""]
    modes = " / ".join(MODES)
    for name, result in report["datasets"].items():
        lines += ["## %s" % name, "", "%s, %s; transfer function in `Benchmarks/render_benchmark.py`; store %.1f %% "
                  "of the raw volume." % ("x".join(map(str, result["dims"])), result["kind"],
                                          100.0 * result["store_fraction"]), ""]
        lines += ["### Quality at equal level", ""]
        labels = result["kind"] == "labels"
        metrics = (("bytes", 0), ("psnr", 2), ("silhouette_iou", 4)) + ((("label_disagreement", 4),) if labels else ())
        header = "| level | bytes %s | PSNR dB %s | silhouette IoU %s |" % (modes, modes, modes)
        if labels:
            header += " label disagreement %s |" % modes
        lines += [header, "|" + "---|" * (header.count("|") - 1)]
        by = {(e["mode"], e["level"]): e for e in result["quality"]}
        for level in sorted({e["level"] for e in result["quality"]}):
            cells = []
            for metric, digits in metrics:
                values = []
                for mode in MODES:
                    e = by.get((mode, level))
                    values.append("—" if e is None else ("%d" % e[metric] if metric == "bytes" else fmt(e[metric], digits)))
                cells.append(" / ".join(values))
            lines.append("| %d | %s |" % (level, " | ".join(cells)))
        lines += ["", "### Quality at equal bytes (split level L against the pyramids' level L − 1)", "",
                  "| split level | bytes %s | PSNR %s | IoU %s |" % (modes, modes, modes)
                  + (" label disagreement %s |" % modes if labels else ""),
                  "|---|---|---|---|" + ("---|" if labels else "")]
        for entries in equal_bytes_rows(result["quality"]):
            row = "| %d |" % entries[0]["level"]
            for metric, digits in metrics:
                row += " %s |" % " / ".join(
                    "—" if e is None else ("%d" % e[metric] if metric == "bytes" else fmt(e[metric], digits))
                    for e in entries)
            lines.append(row)
        if result.get("figure"):
            lines += ["", "![%s: rows %s; columns levels](%s)" % (name, ", ".join(MODES), result["figure"])]
        lines.append("")
    return "\n".join(lines) + "\n"


def convert(path, kind, store, brick):
    """svx convert --baselines into a store (resumed, or up to date, when it exists)."""
    os.makedirs(os.path.dirname(store), exist_ok=True)
    start = time.perf_counter()
    subprocess.run([SVX, "convert", path, store, "--kind", kind, "--baselines", "--brick", str(brick)], check=True,
                   stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def open_store(store):
    return read_with(splitvoxel.vtkSplitVoxelReader(), store, splitvoxel.vtkSplitVoxelImageData())


def store_info(store):
    return json.loads(subprocess.run([SVX, "info", store, "--json"], check=True, capture_output=True,
                                     text=True).stdout)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="two views")
    parser.add_argument("--data", default=DATA, help="the shared data folder")
    parser.add_argument("--datasets", nargs="*", default=list(DATASETS))
    args = parser.parse_args()
    quality_views = [(30.0, 20.0, 1.3), (210.0, 20.0, 1.3)] if args.quick else [
        (30.0, 20.0, 1.3), (120.0, -15.0, 1.6), (210.0, 20.0, 1.3), (300.0, 10.0, 1.3)]
    quality_size = (400, 300)
    report = {"machine": platform.processor() or platform.machine(), "cores": os.cpu_count(),
              "date": time.strftime("%Y-%m-%d"), "quality_views": len(quality_views),
              "quality_size": list(quality_size), "datasets": {}}
    os.makedirs(OUT, exist_ok=True)
    for name in args.datasets:
        relative, kind, _ = DATASETS[name]
        path = os.path.join(args.data, relative)
        if not os.path.exists(path):
            print("skipping %s: %s is absent" % (name, path), file=sys.stderr)
            continue
        store = os.path.join(STORES, name + ".svx")
        seconds = convert(path, kind, store, BRICKS.get(name, 32))
        info = store_info(store)
        data = open_store(store)
        print("%s: store ready in %.1f s" % (name, seconds), file=sys.stderr)
        octree = info["octree"]
        result = {"dims": list(data.GetDimensions()), "kind": kind,
                  "store_fraction": octree["stored_bytes"] / info["raw_bytes"]}
        prop = volume_property(name, data, label_values(path) if kind == "labels" else [])
        summary, images, levels = quality(name, kind, data, prop, quality_views, quality_size)
        result["quality"] = summary
        result["targets"] = targets(kind, summary)
        for c in result["targets"]:
            print("  level %d %s" % (c["level"], c), file=sys.stderr)
        if name in FIGURES:
            figure_name = "rendering_levels_%s.png" % name
            figure(name, images, levels, os.path.join(OUT, figure_name))
            result["figure"] = figure_name
        report["datasets"][name] = result
    with open(os.path.join(OUT, "rendering.json"), "w") as f:
        json.dump(report, f, indent=1)
    text = markdown(report)  # before the report is opened for writing: it reads the kept sections
    with open(os.path.join(OUT, "rendering.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
