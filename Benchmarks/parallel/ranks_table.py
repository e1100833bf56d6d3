"""Conversion and drawing per rank (issue 29): for each volume, a serial `svx convert` and
`mpirun -np N svx convert` for N ranks (oversubscribed past the cores), each rank's peak memory
and the time, the store checked brick for brick against the serial one; then the store drawn as
Split Voxel by `pvserver` on N ranks (Testing/ParaView/client_server.sh, ranks_memory.py at
800x600): each rank's growth and peak, the first frame's time, and the picture against one
rank's. Writes docs/benchmarks/parallel.md and .json.

    python3 Benchmarks/parallel/ranks_table.py --build build --ranks 1 2 4 \\
        --volume shapes1024 labels shapes1024.mhd --volume statues2048 labels statues2048.mhd
"""

import argparse
import json
import os
import shutil
import sqlite3
import subprocess
import tempfile

import numpy as np
import vtk
from vtkmodules.util import numpy_support

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def bricks_of(store):
    with sqlite3.connect(store) as db:
        return db.execute("SELECT * FROM bricks ORDER BY representation, level, bx, by, bz").fetchall()


def picture(path):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return numpy_support.vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(float)


def convert(svx, ranks, volume, kind, store):
    command = [svx, "convert", volume, store, "--kind", kind, "--force", "--json"]
    if ranks > 1:
        command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + command
    result = subprocess.run(command, check=True, capture_output=True, text=True)
    conversion = json.loads(result.stdout)["conversion"]
    return {"seconds": round(conversion["seconds"], 2), "peak_mib": [round(p) for p in conversion["peak_rss_mib"]]}


def draw(build, ranks, store, png):
    env = dict(os.environ, LD_LIBRARY_PATH=os.path.join(build, "lib"), PV_PLUGIN_PATH="")
    plugin = os.path.join(build, "lib", "paraview-5.11", "plugins", "SplitVoxel", "SplitVoxel.so")
    result = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", "sh",
                             os.path.join(ROOT, "Testing", "ParaView", "client_server.sh"), str(ranks),
                             shutil.which("pvserver"), shutil.which("pvpython"), os.path.join(HERE, "ranks_memory.py"),
                             plugin, store, png], capture_output=True, text=True, env=env)
    lines = [line for line in result.stdout.splitlines() if line.startswith("{")]
    if result.returncode != 0 or not lines:
        raise RuntimeError("drawing on %d ranks failed:\n%s" % (ranks, result.stdout[-3000:]))
    return json.loads(lines[-1])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    parser.add_argument("--volume", nargs=3, action="append", metavar=("NAME", "KIND", "PATH"), required=True)
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "benchmarks", "parallel"))
    args = parser.parse_args()
    svx = os.path.join(args.build, "bin", "svx")
    work = tempfile.mkdtemp(prefix="svx-ranks-")
    report = {}
    for name, kind, path in args.volume:
        rows = []
        serial_bricks, first_picture = None, None
        for ranks in args.ranks:
            store = os.path.join(work, "%s_%d.svx" % (name, ranks))
            row = {"ranks": ranks, "conversion": convert(svx, ranks, path, kind, store)}
            bricks = bricks_of(store)
            serial_bricks = serial_bricks if serial_bricks is not None else bricks
            row["same_bricks_as_serial"] = bricks == serial_bricks
            png = os.path.join(work, "%s_%d.png" % (name, ranks))
            row["drawing"] = draw(args.build, ranks, store, png)
            shown = picture(png)
            first_picture = first_picture if first_picture is not None else shown
            row["picture_mean_difference"] = round(float(np.abs(shown - first_picture).mean()), 4)
            row["store_mb"] = round(os.path.getsize(store) / 1e6, 1)
            rows.append(row)
            print(name, json.dumps(row), flush=True)
            if ranks != args.ranks[0]:
                os.remove(store)
        report[name] = {"path": os.path.basename(path), "kind": kind, "rows": rows}
    shutil.rmtree(work, ignore_errors=True)
    with open(args.out + ".json", "w") as f:
        json.dump(report, f, indent=2)
    with open(args.out + ".md", "w") as f:
        f.write("# Conversion and drawing per rank\n\n")
        f.write("`python3 Benchmarks/parallel/ranks_table.py` on this 2-core machine (ranks past 2 oversubscribed). "
                "Conversion: `svx convert` alone, else `mpirun -np N svx convert` (each rank its piece, rank 0 "
                "merges); peak memory per rank (getrusage). Drawing: `pvserver` on N ranks, a `pvpython` client "
                "showing the store as Split Voxel at 800x600: each rank's growth over the first frame, and its "
                "high-water mark; the picture against one rank's (mean difference, of 255).\n\n")
        for name, entry in report.items():
            single = entry["rows"][0]
            f.write("## %s (%s, %s)\n\n" % (name, entry["path"], entry["kind"]))
            f.write("| ranks | conversion s | vs serial | peak MiB per rank | same bricks | first frame ms | "
                    "growth MiB per rank | vs one rank | high-water MiB per rank | picture diff |\n")
            f.write("|---|---|---|---|---|---|---|---|---|---|\n")
            for row in entry["rows"]:
                c, d = row["conversion"], row["drawing"]
                growth = d["per_rank_growth_mib"]
                f.write("| %d | %.1f | %.2fx | %s | %s | %.0f | %s | %s | %s | %.4f |\n" % (
                    row["ranks"], c["seconds"], c["seconds"] / single["conversion"]["seconds"],
                    " / ".join(str(p) for p in c["peak_mib"]), "yes" if row["same_bricks_as_serial"] else "NO",
                    d["frame_ms"], " / ".join("%.0f" % g for g in growth),
                    " / ".join("%.2fx" % (g / single["drawing"]["per_rank_growth_mib"][0]) for g in growth),
                    " / ".join("%.0f" % p for p in d["per_rank_peak_mib"]), row["picture_mean_difference"]))
            f.write("\n")


if __name__ == "__main__":
    main()
