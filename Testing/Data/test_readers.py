"""Every reader svx convert promises, on real files of ../shared/data (skipped when absent):
.mha, .mhd/.zraw, .vti, .nrrd, .nii.gz, for labels and intensities of several scalar types."""

import json
import os
import subprocess
import sys
import tempfile

root = os.environ.get("SVX_DATA_DIR", "../shared/data")
SVX = os.environ.get("SVX_BIN", "svx")
cases = [
    ("ct_tooth/tooth.mha", "intensity", [103, 94, 161], "uint8"),
    ("ct_tooth/tooth.nrrd", "intensity", [103, 94, 161], "uint8"),
    ("ct_headsq/headsq.mha", "intensity", [64, 64, 93], "int16"),
    ("mri_head_small/HeadMRVolume.mhd", "intensity", [48, 62, 42], "uint8"),
    ("angio_aneurism/aneurism.vti", "intensity", [256, 256, 256], "uint8"),
    ("ct_engine/engine.vti", "intensity", [256, 256, 128], "uint8"),
    ("ct_labels_totalseg_abdomen/labels.nii.gz", "labels", [122, 101, 112], "uint8"),
    ("ct_labels_totalseg_abdomen/ct.nii.gz", "intensity", [122, 101, 112], "int32"),
    ("mri_labels_brain_freesurfer/aparc.a2009s+aseg.nii.gz", "labels", [256, 256, 256], "int16"),
]
present = [c for c in cases if os.path.exists(os.path.join(root, c[0]))]
if not present:
    print("skipped: no data under %s" % root)
    sys.exit(125)

with tempfile.TemporaryDirectory() as tmp:
    for name, kind, dims, scalar_type in present:
        store = os.path.join(tmp, os.path.basename(name) + ".svx")
        out = subprocess.run([SVX, "convert", os.path.join(root, name), store, "--kind", kind, "--verify",
                              "--json"], capture_output=True, text=True)
        assert out.returncode == 0, "%s: %s" % (name, out.stderr)
        report = json.loads(out.stdout)
        level = report["levels"][0]
        print("%-52s %-9s %-7s split %5.1f %%  equal %5.1f %%  value bytes %d  store/raw %.3f"
              % (name, kind, report["scalar_type"], 100 * level["split_fraction"],
                 100 * report["conversion"]["agreement"], report["value_bytes"],
                 report["file_bytes"] / report["raw_bytes"]))
        assert report["dims"] == dims, (name, report["dims"])
        assert report["scalar_type"] == scalar_type, (name, report["scalar_type"])
        if kind == "labels":
            assert report["conversion"]["agreement"] > 0.9, name
        else:
            # Intensities keep values within the noise; exact agreement is not expected.
            assert report["conversion"]["mean_abs_error"] < 0.05 * (2 ** (8 * report["value_bytes"])), name
