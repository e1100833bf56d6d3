"""Running the svx command line from the tests (SVX_BIN, else svx on PATH)."""

import os
import subprocess

SVX = os.environ.get("SVX_BIN", "svx")


def svx(*args, check=True):
    result = subprocess.run([SVX, *map(str, args)], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError("svx %s failed (%d):\n%s%s" % (args, result.returncode, result.stdout, result.stderr))
    return result
