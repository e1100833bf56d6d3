"""Rendering speed (issue 27): vtkSplitVoxelVolumeMapper at pixel tolerances 1, 2, 4 and 8 and
under an interactor, beside VTK's vtkFixedPointVolumeRayCastMapper (one sample per voxel) and
vtkGPUVolumeRayCastMapper (here on Mesa's software OpenGL), each in its own process of the same
run: frame times, peak memory, and how far each picture is from the fixed-point mapper's and
from the split voxels' own still frame at tolerance 1.

Run it with the build's environment under an X server (./setup.sh bench does):
    . build/env.sh && xvfb-run -a /usr/bin/python3 Benchmarks/render_speed.py [--quick]
It writes the speed section of docs/benchmarks/rendering.md (report_sections.py) and
docs/benchmarks/rendering_speed.json.

The volumes: the issue's (the large micro-CT with an opaque CT ramp, the 128^3 phantom with
svx's default semi-transparent shells, a T1 MRI with a shaded ramp), ct_engine, the 1024^3
phantom and the frog's labels, each with every row; then every other intensity volume of
../shared/data, the fixed-point mapper against tolerance 1 only; and tolerance 1 on one thread
for the thread scaling. The transfer functions are the rendering evaluation's
(render_benchmark.py) where it has the volume, svx render's default for the phantoms.

Each row is a fresh process (python3 render_speed.py --row ...) that opens the volume, draws one
warm-up frame and then 8 views orbiting it in an 800x600 window, with the same
vtkVolumeProperty for every mapper; ms per frame is the median of the 8, the ratio is the
fixed-point mapper's median over the row's. "interactive" draws the same views with the window
asking for 30 frames per second, as an interactor does while the user drags, and then one still
frame. Only ratios between the numbers of one run mean anything: the machines are shared.
"""

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import time

import numpy as np

from report_sections import write_section

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DATA = os.environ.get("SVX_DATA_DIR", os.path.join(ROOT, "..", "shared", "data"))
OUT = os.path.join(ROOT, "docs", "benchmarks")
BUILD = os.environ.get("SVX_BUILD_DIR", os.path.join(ROOT, "build"))
SVX = os.environ.get("SVX_BIN", os.path.join(BUILD, "bin", "svx"))
WORK = os.path.join(BUILD, "bench-speed")
# Debian 12's expat breaks VTK 9.2's .vti reader; svx's fix, preloaded, mends it (README).
EXPAT_FIX = os.path.join(BUILD, "lib", "libsvxexpatfix.so")

WIDTH, HEIGHT = 800, 600
VIEWS = 8
TOLERANCES = (1, 2, 4, 8)
# Generated volumes: name -> (svx generate's volume, edge).
GENERATED = {"phantom128": ("phantom", 128), "phantom1024": ("phantom", 1024)}
MAIN = ("microct_trabecular_bone_large", "phantom128", "mri_brain_freesurfer", "ct_engine", "phantom1024",
        "labels_frog")
QUICK = ("phantom128", "ct_engine")
ROWS = ["vtkFixedPointVolumeRayCastMapper", "vtkGPUVolumeRayCastMapper"] + [
    "split tolerance %d" % t for t in TOLERANCES] + ["split interactive"]
# The same ray caster's peers at tolerance 1, where the volume is small enough for a store with
# the pyramids: the trilinear pyramid (what a smooth field's sample should cost about, issue 27)
# and split voxels with the paper's constant reconstruction (each cell its plane and two values);
# and split voxels over the input level, which the store with the pyramids keeps (as a plain
# vtkImageData input's conversion does): where level-1 cells project larger than the tolerance,
# the input's voxels (issue 28).
PEER_ROWS = ["linear pyramid tolerance 1", "split constant tolerance 1", "split input level tolerance 1"]
PEER_MAX_VOXELS = 512 ** 3
SURVEY_ROWS = ["vtkFixedPointVolumeRayCastMapper", "split tolerance 1"]
THREAD_VOLUMES = ("microct_trabecular_bone_large", "phantom128")
ROW_TIMEOUT_S = 900


# --- one row, in its own process -------------------------------------------------------------

def peak_rss_bytes():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def read_image(path):
    import vtk
    if path.endswith((".nii", ".nii.gz")):
        reader = vtk.vtkNIFTIImageReader()
    elif path.endswith(".vti"):
        reader = vtk.vtkXMLImageDataReader()
    else:
        reader = vtk.vtkMetaImageReader()
    reader.SetFileName(path)
    reader.Update()
    image = vtk.vtkImageData()
    image.ShallowCopy(reader.GetOutput())
    if not image.GetPointData().GetScalars():
        raise RuntimeError("cannot read %s" % path)
    return image


def volume_property(args, image):
    """The rendering evaluation's property for its volumes, svx render's default for the others."""
    if args.tf:
        sys.path.insert(0, os.path.join(ROOT, "docs"))
        import make_demo_figure
        return make_demo_figure.property_from_json(json.load(open(args.tf)))
    sys.path.insert(0, HERE)
    import render_benchmark
    kind = render_benchmark.DATASETS[args.name][1]
    labels = render_benchmark.label_values(args.input) if kind == "labels" else []
    return render_benchmark.volume_property(args.name, image, labels)


def set_view(renderer, bounds, azimuth):
    """svx render's camera (as the rendering evaluation sets it), on the orbit."""
    sys.path.insert(0, HERE)
    import render_benchmark
    render_benchmark.set_view(renderer, bounds, azimuth, 20.0, 1.3)


def window_rgb(window):
    import vtk
    from vtkmodules.util import numpy_support
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    out = grab.GetOutput()
    w, h, _ = out.GetDimensions()
    return numpy_support.vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].copy()


def run_row(args):
    import vtk
    start = time.perf_counter()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(WIDTH, HEIGHT)
    window.SetDesiredUpdateRate(0.0001)  # still frames unless the row says otherwise
    renderer = vtk.vtkRenderer()
    window.AddRenderer(renderer)
    volume = vtk.vtkVolume()
    renderer.AddVolume(volume)
    report = {}
    row = args.row
    if row.startswith("vtk"):
        image = read_image(args.input)
        volume.SetProperty(volume_property(args, image))
        mapper = getattr(vtk, row)()
        mapper.SetInputData(image)
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(min(image.GetSpacing()))
        if row == "vtkFixedPointVolumeRayCastMapper":
            mapper.SetInteractiveSampleDistance(min(image.GetSpacing()))
            mapper.SetImageSampleDistance(1.0)
        bounds = image.GetBounds()
    else:
        import splitvoxel
        reader = splitvoxel.vtkSplitVoxelReader()
        pyramids = row.startswith("linear") or row.startswith("split input level")
        reader.SetFileName(args.store.replace(".svx", ".baselines.svx") if pyramids else args.store)
        reader.Update()
        data = splitvoxel.vtkSplitVoxelImageData()
        data.ShallowCopy(reader.GetOutput())
        if not data.HasSplitVoxels():
            sys.exit("render_speed.py: cannot read the store %s (timing empty frames would mean nothing)"
                     % reader.GetFileName())
        volume.SetProperty(volume_property(args, data))
        mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
        mapper.SetInputData(data)
        mapper.SetPixelTolerance(float(row.split()[2]) if row.startswith("split tolerance") else 1.0)
        if row.startswith("linear pyramid"):
            # One sample per voxel at level 0, as VTK's mappers here (split levels take two a cell,
            # one a voxel at level 1).
            mapper.SetReconstructionModeToLinear()
            mapper.SetSamplesPerCell(1.0)
        if row.startswith("split constant"):
            mapper.SetSplitReconstructionToConstant()
        if not row.startswith("split input level"):
            mapper.SetInputLevel(False)  # a store with the pyramids has one; the other rows' stores not
        if row.endswith("1 thread"):
            mapper.SetNumberOfThreads(1)
        bounds = data.GetBounds()
    volume.SetMapper(mapper)
    views = [360.0 * i / VIEWS for i in range(VIEWS)]
    set_view(renderer, bounds, views[0])
    window.Render()
    report["first_frame_ms"] = 1000.0 * (time.perf_counter() - start)
    interactive = row == "split interactive"
    if interactive:
        # As under an interactor: the window asks for 30 frames per second and, the interactor
        # being there, frames do not wait for bricks (progressive frames, the mapper's default).
        interactor = vtk.vtkGenericRenderWindowInteractor()
        interactor.SetRenderWindow(window)
        interactor.Initialize()
        window.SetDesiredUpdateRate(30.0)
    frames = []
    complete = 0
    for azimuth in views:
        set_view(renderer, bounds, azimuth)
        t = time.perf_counter()
        window.Render()
        frames.append(1000.0 * (time.perf_counter() - t))
        complete += 1 if row.startswith("vtk") or mapper.GetLastComplete() else 0
    report["frames_ms"] = frames
    report["frames_complete"] = complete
    if row.startswith("split"):
        report["cut_cells"] = mapper.GetLastCutCells()
    if interactive:
        # The first view while moving, for its picture, then the still frame after it, drawn
        # again (as the interactor's timer does) until its bricks are all there.
        set_view(renderer, bounds, views[0])
        window.Render()
        np.save(args.image.replace(".npy", "_moving.npy"), window_rgb(window))
    window.SetDesiredUpdateRate(0.0001)
    set_view(renderer, bounds, views[0])
    t = time.perf_counter()
    window.Render()
    still_frames = 1
    while interactive and not mapper.GetLastComplete() and still_frames < 1000:
        window.Render()
        still_frames += 1
    report["still_frame_ms"] = 1000.0 * (time.perf_counter() - t)
    report["still_frames"] = still_frames
    np.save(args.image, window_rgb(window))
    if row.startswith("vtkGPU"):
        caps = window.ReportCapabilities() or ""
        report["opengl"] = next((line.split(":", 1)[1].strip().split(" (")[0] for line in caps.splitlines()
                                 if "OpenGL renderer string" in line), "OpenGL")
    report["peak_rss_bytes"] = peak_rss_bytes()
    print(json.dumps(report))


# --- the run ---------------------------------------------------------------------------------

def run(command, **kwargs):
    return subprocess.run(command, check=True, capture_output=True, text=True, **kwargs)


def prepare(name):
    """The input volume, its store, its kind and, for generated volumes, svx render's default
    transfer function (None: the rendering evaluation's)."""
    sys.path.insert(0, HERE)
    import render_benchmark
    os.makedirs(WORK, exist_ok=True)
    tf = None
    if name in GENERATED:
        volume, edge = GENERATED[name]
        path = os.path.join(WORK, "%s.mhd" % name)
        if not os.path.exists(path):
            run([SVX, "generate", volume, path, "--size", str(edge)])
        kind = "intensity"
    else:
        relative, kind, _ = render_benchmark.DATASETS[name]
        path = os.path.join(DATA, relative)
        if not os.path.exists(path):
            return None
    store = os.path.join(WORK, name + ".svx")
    run([SVX, "convert", path, store, "--kind", kind])
    info = json.loads(run([SVX, "info", store, "--json"]).stdout)
    if kind == "intensity" and np.prod(info["dims"]) <= PEER_MAX_VOXELS:
        # For the linear pyramid's row (the split rows keep the store without pyramids).
        run([SVX, "convert", path, store.replace(".svx", ".baselines.svx"), "--kind", kind, "--baselines"])
    if name in GENERATED:
        tf = os.path.join(WORK, name + ".tf.json")
        run([SVX, "render", store, "-o", os.path.join(WORK, "tf.png"), "--size", "8x6", "--save-tf", tf])
    return path, store, kind, tf


def psnr(a, b):
    mse = float(np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)) / (255.0 ** 2)
    return float("inf") if mse == 0 else 10.0 * np.log10(1.0 / mse)


def measure(name, path, store, tf, rows):
    results = {}
    env = dict(os.environ)
    env["LD_PRELOAD"] = EXPAT_FIX + ((" " + env["LD_PRELOAD"]) if env.get("LD_PRELOAD") else "")
    for row in rows:
        image = os.path.join(WORK, "%s_%s.npy" % (name, row.replace(" ", "_")))
        command = [sys.executable, os.path.abspath(__file__), "--row", row, "--name", name, "--input", path,
                   "--store", store, "--image", image] + (["--tf", tf] if tf else [])
        try:
            result = subprocess.run(command, check=True, capture_output=True, text=True, env=env,
                                    timeout=ROW_TIMEOUT_S)
            entry = json.loads(result.stdout.strip().splitlines()[-1])
            entry["median_ms"] = statistics.median(entry["frames_ms"])
            entry["image"] = image
        except subprocess.TimeoutExpired:
            entry = {"error": "did not finish within %d s" % ROW_TIMEOUT_S}
        except subprocess.CalledProcessError as e:
            entry = {"error": ((e.stderr or "").strip().splitlines() or ["failed"])[-1]}
        results[row] = entry
        print("  %-36s %s" % (row, "%.1f ms" % entry["median_ms"] if "median_ms" in entry else entry["error"]),
              file=sys.stderr)
    images = {row: np.load(e["image"]) for row, e in results.items() if "image" in e}
    reference = results.get("vtkFixedPointVolumeRayCastMapper", {})
    for row, entry in results.items():
        if "median_ms" not in entry:
            continue
        if "median_ms" in reference:
            entry["speedup_over_fixed_point"] = reference["median_ms"] / entry["median_ms"]
            entry["psnr_against_fixed_point"] = psnr(images[row], images["vtkFixedPointVolumeRayCastMapper"])
        if "split tolerance 1" in images:
            entry["psnr_against_tolerance_1"] = psnr(images[row], images["split tolerance 1"])
            moving = entry["image"].replace(".npy", "_moving.npy")
            if os.path.exists(moving):
                entry["moving_psnr_against_tolerance_1"] = psnr(np.load(moving), images["split tolerance 1"])
        entry.pop("image")
    return results


def fmt(value, pattern):
    return "—" if value is None else pattern % value


def speed_table(results):
    lines = ["| mapper | ms per frame | frames per second | speed-up over fixed-point | first frame ms | "
             "peak RSS MiB | PSNR against fixed-point dB | PSNR against split tolerance 1 dB | cells in the cut |",
             "|---|---|---|---|---|---|---|---|---|"]
    for row, e in results.items():
        if "median_ms" not in e:
            lines.append("| %s | %s | | | | | | | |" % (row, e["error"]))
            continue
        label = row if not row.startswith("vtkGPU") else "%s (%s)" % (row, e.get("opengl", "OpenGL"))
        against_still = fmt(e.get("psnr_against_tolerance_1"), "%.1f")
        if "moving_psnr_against_tolerance_1" in e:
            against_still = "%s still (%.1f moving)" % (against_still, e["moving_psnr_against_tolerance_1"])
        lines.append("| %s | %.1f | %.1f | %s | %.0f | %.0f | %s | %s | %s |" % (
            label, e["median_ms"], 1000.0 / e["median_ms"], fmt(e.get("speedup_over_fixed_point"), "%.2fx"),
            e["first_frame_ms"], e["peak_rss_bytes"] / 2.0 ** 20, fmt(e.get("psnr_against_fixed_point"), "%.1f"),
            against_still, e.get("cut_cells", "—")))
    return lines


def markdown(report):
    lines = ["## Speed", "",
             "Generated by `Benchmarks/render_speed.py` (`./setup.sh bench`) on %s, %d cores, %s. Each row is its own "
             "process: %dx%d, a warm-up frame, then %d views orbiting the volume (elevation 20, zoom 1.3); ms per frame "
             "is their median and the speed-up is the fixed-point mapper's median over it. VTK's mappers sample once "
             "per smallest voxel spacing, the fixed-point one at full image resolution; every mapper takes the same "
             "vtkVolumeProperty. \"split interactive\": at tolerance 1, the window asks for 30 frames per second, as an "
             "interactor does while the user drags, and has an interactor, so that frames do not wait for bricks "
             "(the mapper's progressive frames: a missing brick is drawn from its ancestor while it loads); then the "
             "still frame after it, drawn again until complete; its PSNR is the still frame's, then the moving "
             "frame's. \"linear pyramid\" and \"split constant\" (intensity volumes up to 512^3): the same mapper at "
             "tolerance 1 drawing the store's trilinear pyramid (one sample per voxel at level 0), or split voxels with the paper's constant "
             "reconstruction (each cell its plane and two values), the same ray caster's cheaper peers; \"split input level\": "
             "split voxels over the input level of that store, drawn where level-1 cells project larger than the "
             "tolerance (a plain vtkImageData input's default). PSNR is of the "
             "first view's window, 8-bit RGB. Only ratios between numbers of one run mean anything." % (report["machine"], report["cores"], report["date"], WIDTH,
                                                     HEIGHT, VIEWS), ""]
    for name, result in report["volumes"].items():
        lines += ["### %s" % name, "", "%s, %s." % (result["dims"], result["transfer_function"]), ""]
        lines += speed_table(result["rows"]) + [""]
        moving = result["rows"].get("split interactive", {})
        if "still_frames" in moving:
            lines += ["Under the interactor, %d of the %d moving frames had all their bricks; the still frame after them "
                      "was complete after %d frame%s, %.0f ms." % (
                          moving["frames_complete"], len(moving["frames_ms"]), moving["still_frames"],
                          "" if moving["still_frames"] == 1 else "s", moving["still_frame_ms"]), ""]
    if report["survey"]:
        lines += ["### Every other intensity volume, tolerance 1", "",
                  "| volume | fixed-point ms | split tolerance 1 ms | speed-up | PSNR against fixed-point dB |",
                  "|---|---|---|---|---|"]
        for name, rows in report["survey"].items():
            f, s = rows["vtkFixedPointVolumeRayCastMapper"], rows["split tolerance 1"]
            lines.append("| %s | %s | %s | %s | %s |" % (
                name, fmt(f.get("median_ms"), "%.1f"), fmt(s.get("median_ms"), "%.1f"),
                fmt(s.get("speedup_over_fixed_point"), "%.2fx"), fmt(s.get("psnr_against_fixed_point"), "%.1f")))
        lines.append("")
    if report["threads"]:
        lines += ["### Threads", "", "| volume | tolerance 1, 1 thread ms | every core ms | speed-up |", "|---|---|---|---|"]
        for name, (one, every) in report["threads"].items():
            lines.append("| %s | %.1f | %.1f | %.2fx |" % (name, one, every, one / every))
        lines.append("")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="two small volumes, no survey")
    parser.add_argument("--volumes", nargs="*", default=None, help="of the main table")
    parser.add_argument("--no-survey", action="store_true")
    for option in ("--row", "--name", "--input", "--store", "--tf", "--image"):
        parser.add_argument(option)
    args = parser.parse_args()
    if args.row:
        run_row(args)
        return
    sys.path.insert(0, HERE)
    import render_benchmark
    names = args.volumes or (list(QUICK) if args.quick else list(MAIN))
    survey = [] if args.quick or args.no_survey or args.volumes else [
        n for n, d in render_benchmark.DATASETS.items() if d[1] == "intensity" and n not in MAIN]
    report = {"machine": platform.processor() or platform.machine(), "cores": os.cpu_count(),
              "date": time.strftime("%Y-%m-%d"), "volumes": {}, "survey": {}, "threads": {}}
    for name in names + survey:
        prepared = prepare(name)
        if prepared is None:
            print("skipping %s: its data is absent" % name, file=sys.stderr)
            continue
        path, store, kind, tf = prepared
        print(name, file=sys.stderr)
        if name in survey:
            report["survey"][name] = measure(name, path, store, tf, SURVEY_ROWS)
            continue
        info = json.loads(run([SVX, "info", store, "--json"]).stdout)
        peers = os.path.exists(store.replace(".svx", ".baselines.svx"))
        rows = ROWS + (PEER_ROWS if peers else []) + (["split tolerance 1 on 1 thread"] if name in THREAD_VOLUMES else [])
        results = measure(name, path, store, tf, rows)
        if "median_ms" in results.get("split tolerance 1 on 1 thread", {}):
            report["threads"][name] = (results.pop("split tolerance 1 on 1 thread")["median_ms"],
                                       results["split tolerance 1"]["median_ms"])
        described = "svx render's default transfer function (semi-transparent shells)" if tf else (
            "the rendering evaluation's transfer function (%s)" % ("label colours" if kind == "labels" else
                                                                  "a shaded ramp"))
        report["volumes"][name] = {"dims": " x ".join(str(d) for d in info["dims"]) + ", " + kind,
                                   "transfer_function": described, "rows": results}
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "rendering_speed.json"), "w") as f:
        json.dump(report, f, indent=1)
    write_section(os.path.join(OUT, "rendering.md"), "speed", markdown(report))
    print(markdown(report))


if __name__ == "__main__":
    main()
