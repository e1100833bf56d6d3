"""Conversion benchmark (issue 3): throughput against VTK's gradient filters, peak memory of a
streamed 1 GiB conversion, and store sizes against the raw input for every volume in
../shared/data.

Run it with the build's environment (./setup.sh bench does):
    . build/env.sh && /usr/bin/python3 Benchmarks/convert_benchmark.py [--quick]
It writes docs/benchmarks/conversion.md and conversion.json. Every timing is a median of
repeated runs in this process, on this machine, so only ratios between numbers of one report
mean anything.
"""

import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

import vtk  # noqa: F401
import splitvoxel

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DATA = os.environ.get("SVX_DATA_DIR", os.path.join(ROOT, "..", "shared", "data"))
SVX = os.environ.get("SVX_BIN", os.path.join(ROOT, "build", "bin", "svx"))
OUT = os.path.join(ROOT, "docs", "benchmarks")

THROUGHPUT = [
    ("microct_trabecular_bone/trabecular_bone_3155_D_4_bc.mha", "intensity"),
    ("microct_trabecular_bone_large/trabecular_bone_Ti_2923_D_1.mha", "intensity"),
    ("labels_frog/frogtissue.mhd", "labels"),
]
# Every volume of ../shared/data and what it holds (meshes are not volumes).
STORES = [
    ("ct_engine/engine.vti", "intensity"),
    ("ct_bonsai/bonsai.vti", "intensity"),
    ("ct_tooth/tooth.mha", "intensity"),
    ("ct_chest_lidc/LIDC2.vti", "intensity"),
    ("ct_headsq/headsq.mha", "intensity"),
    ("angio_aneurism/aneurism.vti", "intensity"),
    ("microct_trabecular_bone/trabecular_bone_3155_D_4_bc.mha", "intensity"),
    ("microct_trabecular_bone_large/trabecular_bone_Ti_2923_D_1.mha", "intensity"),
    ("mri_head_small/HeadMRVolume.mhd", "intensity"),
    ("ct_labels_totalseg_abdomen/ct.nii.gz", "intensity"),
    ("ct_labels_totalseg_abdomen/labels.nii.gz", "labels"),
    ("mri_labels_brain_freesurfer/norm.nii.gz", "intensity"),
    ("mri_labels_brain_freesurfer/aparc.a2009s+aseg.nii.gz", "labels"),
    ("labels_frog/frogtissue.mhd", "labels"),
    ("labels_digimouse/digimouse_labels.mha", "labels"),
]


def read(path):
    reader = vtk.vtkMetaImageReader() if path.endswith((".mha", ".mhd")) else (
        vtk.vtkNIFTIImageReader() if path.endswith((".nii", ".nii.gz")) else vtk.vtkXMLImageDataReader())
    reader.SetFileName(path)
    reader.Update()
    image = vtk.vtkImageData()
    image.DeepCopy(reader.GetOutput())
    return image


def median_seconds(run, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def time_converter(image, kind, threads, repeats):
    def run():
        converter = splitvoxel.vtkSplitVoxelConverter()
        converter.SetInputData(image)
        converter.SetKind(converter.LABELS if kind == "labels" else converter.INTENSITY)
        converter.SetNumberOfThreads(threads)
        converter.Update()
    return median_seconds(run, repeats)


def time_vtk(cls, image, threads, repeats):
    def run():
        f = cls()
        f.SetInputData(image)
        f.SetNumberOfThreads(threads)
        if hasattr(f, "SetDimensionality"):
            f.SetDimensionality(3)
        f.Update()
    return median_seconds(run, repeats)


def throughput(repeats):
    rows = []
    for name, kind in THROUGHPUT:
        path = os.path.join(DATA, name)
        if not os.path.exists(path):
            print("skipped (absent):", name, file=sys.stderr)
            continue
        image = read(path)
        mb = image.GetNumberOfPoints() * image.GetScalarSize() / 1e6
        for threads in (1, 2):
            ours = time_converter(image, kind, threads, repeats)
            sobel = time_vtk(vtk.vtkImageSobel3D, image, threads, repeats)
            gradient = time_vtk(vtk.vtkImageGradient, image, threads, repeats)
            rows.append({"dataset": name.split("/")[0], "kind": kind, "mb": mb, "threads": threads,
                         "svx_s": ours, "sobel_s": sobel, "gradient_s": gradient,
                         "svx_mb_per_s": mb / ours, "sobel_mb_per_s": mb / sobel, "gradient_mb_per_s": mb / gradient,
                         "svx_over_sobel_speed": sobel / ours, "svx_over_gradient_speed": gradient / ours})
            print("%-32s %d thread(s): svx %.2f s (%.1f MB/s), Sobel3D %.2f s, Gradient %.2f s" % (
                name.split("/")[0], threads, ours, mb / ours, sobel, gradient), file=sys.stderr)
    return rows


def svx_convert(path, store, kind, extra=()):
    out = subprocess.run([SVX, "convert", path, store, "--kind", kind, "--json", "--force", *extra],
                         capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError("svx convert %s failed: %s" % (path, out.stderr))
    return json.loads(out.stdout)


def streamed(size, workdir):
    """A generated size^3 8-bit volume streamed from a raw file, under /usr/bin/time -v."""
    header = os.path.join(workdir, "phantom%d.mhd" % size)
    if not os.path.exists(header):
        subprocess.run([SVX, "generate", "phantom", header, "--size", str(size)], check=True, capture_output=True)
    store = os.path.join(workdir, "phantom%d.svx" % size)
    out = subprocess.run(["/usr/bin/time", "-v", SVX, "convert", header, store, "--kind", "intensity", "--json",
                          "--force"], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError("streamed conversion failed: " + out.stderr)
    rss_kib = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", out.stderr).group(1))
    report = json.loads(out.stdout)
    os.remove(store)
    return {"size": size, "raw_bytes": report["raw_bytes"], "peak_rss_mib": rss_kib / 1024.0,
            "seconds": report["conversion"]["seconds"], "mb_per_s": report["conversion"]["input_mb_per_s"],
            "levels": len(report["levels"]), "split_fraction_level1": report["levels"][0]["split_fraction"]}


def store_sizes(workdir):
    rows = []
    for name, kind in STORES:
        path = os.path.join(DATA, name)
        if not os.path.exists(path):
            print("skipped (absent):", name, file=sys.stderr)
            continue
        report = svx_convert(path, os.path.join(workdir, "size.svx"), kind, ("--baselines",))
        raw = report["raw_bytes"]
        rows.append({"dataset": name, "kind": kind, "scalar_type": report["scalar_type"],
                     "dims": report["dims"], "raw_bytes": raw,
                     "octree_bytes": report["octree"]["stored_bytes"],
                     "octree_ratio": report["octree"]["stored_bytes"] / raw,
                     "nearest_bytes": report["baselines"]["nearest"]["stored_bytes"],
                     "linear_bytes": report["baselines"]["linear"]["stored_bytes"],
                     "file_bytes": report["file_bytes"],
                     "split_fraction_level1": report["levels"][0]["split_fraction"],
                     "levels": len(report["levels"]), "seconds": report["conversion"]["seconds"]})
        print("%-56s %.3f of raw, %.1f %% split" % (name, rows[-1]["octree_ratio"],
                                                    100 * rows[-1]["split_fraction_level1"]), file=sys.stderr)
    return rows


def markdown(results):
    lines = ["# Conversion benchmark", "",
             "Machine: %s, %d cores; %s. Made by `Benchmarks/convert_benchmark.py`; raw numbers in "
             "`conversion.json`. Timings are medians of %d runs in one process, so compare them only within "
             "this report." % (platform.processor() or platform.machine(), os.cpu_count(), results["date"],
                               results["repeats"]), "",
             "## Throughput against VTK's gradient filters", "",
             "In-memory conversion (every octree level, no baselines) of the volume already read, against "
             "`vtkImageSobel3D` and `vtkImageGradient` (3-D) on the same `vtkImageData`. Speed ratio > 1 means "
             "svx is faster.", "",
             "| dataset | kind | MB | threads | svx MB/s | Sobel3D MB/s | Gradient MB/s | svx / Sobel3D speed | svx / Gradient speed |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in results["throughput"]:
        lines.append("| %s | %s | %.1f | %d | %.1f | %.1f | %.1f | %.2f | %.2f |" % (
            r["dataset"], r["kind"], r["mb"], r["threads"], r["svx_mb_per_s"], r["sobel_mb_per_s"],
            r["gradient_mb_per_s"], r["svx_over_sobel_speed"], r["svx_over_gradient_speed"]))
    s = results["streamed"]
    if s:
        lines += ["", "## Streaming a volume larger than the slabs", "",
                  "`svx convert phantom%d.mhd (uncompressed, %.2f GiB) ... --kind intensity`, streamed through "
                  "vtkImageReader, under `/usr/bin/time -v`:" % (s["size"], s["raw_bytes"] / 2 ** 30), "",
                  "| voxels | raw | peak RSS | time | MB/s | levels | split at level 1 |", "|---|---|---|---|---|---|---|",
                  "| %d^3 | %.0f MiB | %.0f MiB | %.1f s | %.1f | %d | %.1f %% |" % (
                      s["size"], s["raw_bytes"] / 2 ** 20, s["peak_rss_mib"], s["seconds"], s["mb_per_s"], s["levels"],
                      100 * s["split_fraction_level1"])]
    lines += ["", "## Store sizes against the raw input", "",
              "`svx convert FILE OUT.svx --kind K --baselines`; *octree* is the split-voxel levels' stored bytes "
              "(zstd bricks), *nearest* and *linear* the pyramids' (their level 0 is the input itself). The paper "
              "reports 0.6 for a 100 MB CT (72 % split voxels) and 0.1 for a 100 MB label volume (2 % split).", "",
              "| dataset | kind | type | dims | raw MB | octree MB | octree / raw | split (level 1) | nearest MB | linear MB |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for r in results["stores"]:
        lines.append("| %s | %s | %s | %s | %.2f | %.3f | %.3f | %.1f %% | %.2f | %.2f |" % (
            r["dataset"], r["kind"], r["scalar_type"], "x".join(map(str, r["dims"])), r["raw_bytes"] / 1e6,
            r["octree_bytes"] / 1e6, r["octree_ratio"], 100 * r["split_fraction_level1"], r["nearest_bytes"] / 1e6,
            r["linear_bytes"] / 1e6))
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one repeat, a 256^3 streamed volume")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--stream-size", type=int, default=1024)
    args = parser.parse_args()
    repeats = 1 if args.quick else args.repeats
    size = 256 if args.quick else args.stream_size
    os.makedirs(OUT, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=os.path.join(ROOT, "build")) as work:
        results = {"date": time.strftime("%Y-%m-%d"), "repeats": repeats,
                   "throughput": throughput(repeats), "streamed": streamed(size, work), "stores": store_sizes(work)}
    with open(os.path.join(OUT, "conversion.json"), "w") as f:
        json.dump(results, f, indent=2)
    with open(os.path.join(OUT, "conversion.md"), "w") as f:
        f.write(markdown(results))
    print(markdown(results))


if __name__ == "__main__":
    main()
