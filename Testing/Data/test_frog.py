"""labels_frog from ../shared/data: split and uniform fractions, and how many input voxels
come back with their own label (the paper saw about 2 % split voxels on label volumes).
Exits 125 (skipped) when the data is absent."""

import json
import os
import subprocess
import sys
import tempfile

data = os.path.join(os.environ.get("SVX_DATA_DIR", "../shared/data"), "labels_frog", "frogtissue.mhd")
if not os.path.exists(data):
    print("skipped: %s is absent" % data)
    sys.exit(125)

with tempfile.TemporaryDirectory() as tmp:
    store = os.path.join(tmp, "frog.svx")
    out = subprocess.run([os.environ.get("SVX_BIN", "svx"), "convert", data, store, "--kind", "labels",
                          "--verify", "--json"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("svx convert failed: " + out.stderr)
    report = json.loads(out.stdout)

level = report["levels"][0]
conversion = report["conversion"]
print("labels_frog %s: %d labels; split %.2f %%, uniform %.2f %% of %d split voxels; "
      "resampled labels equal to the input at %.2f %% of the voxels; store %.3f MB (raw %.1f MB); %.2f s"
      % ("x".join(map(str, report["dims"])), report["label_count"], 100 * level["split_fraction"],
         100 * level["uniform_fraction"], level["voxels"], 100 * conversion["agreement"],
         report["file_bytes"] / 1e6, report["raw_bytes"] / 1e6, conversion["seconds"]))
assert report["dims"] == [500, 470, 136], report["dims"]
assert report["label_count"] >= 16
# A label volume of large organs: few blocks straddle a boundary, and nearly all voxels survive.
assert 0.005 < level["split_fraction"] < 0.1, level["split_fraction"]
assert conversion["agreement"] > 0.98, conversion["agreement"]
