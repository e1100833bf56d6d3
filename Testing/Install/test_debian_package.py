"""The Debian package (cpack -G DEB, as ./setup.sh package makes it), checked by its contents
list and its control fields: svx, the libraries, the headers and the CMake package, the Python
package where /usr/bin/python3 looks, the plugin in ParaView's plugin folder and the login
script that puts it on PV_PLUGIN_PATH; dependencies on Debian's ParaView.

Arguments: the build folder.
"""

import pathlib
import shutil
import subprocess
import sys
import tempfile

build = pathlib.Path(sys.argv[1]).resolve()
work = pathlib.Path(tempfile.mkdtemp(prefix="svx-deb-"))
subprocess.run(["cpack", "-G", "DEB", "--config", str(build / "CPackConfig.cmake"), "-B", str(work)], check=True,
               stdout=subprocess.DEVNULL)
packages = list(work.glob("splitvoxel_*.deb"))
assert len(packages) == 1, packages
deb = packages[0]
listing = subprocess.run(["dpkg-deb", "-c", str(deb)], check=True, stdout=subprocess.PIPE, text=True).stdout
files = {line.split()[-1].lstrip(".") for line in listing.splitlines()}
python = "/usr/lib/python%d.%d/dist-packages/splitvoxel" % sys.version_info[:2]
expected = [
    "/usr/bin/svx",
    "/usr/lib/libsvxcore.so", "/usr/lib/libvtkSplitVoxelFilters.so", "/usr/lib/libvtkSplitVoxelRendering.so",
    "/usr/include/splitvoxel/vtkSplitVoxelVolumeMapper.h", "/usr/include/splitvoxel/svx/ScalarType.h",
    "/usr/lib/cmake/splitvoxel/SplitVoxelConfig.cmake", "/usr/lib/cmake/splitvoxel/SplitVoxelConfigVersion.cmake",
    python + "/__init__.py", python + "/vtkSplitVoxelFilters.so", python + "/vtkSplitVoxelRendering.so",
    "/etc/profile.d/splitvoxel.sh",
]
missing = [f for f in expected if f not in files]
assert not missing, missing
plugins = [f for f in files if f.endswith("/plugins/SplitVoxel/SplitVoxel.so")]
assert len(plugins) == 1 and plugins[0].startswith("/usr/lib/%s/paraview-" % subprocess.run(
    ["dpkg-architecture", "-qDEB_HOST_MULTIARCH"], check=True, stdout=subprocess.PIPE, text=True).stdout.strip()), plugins
assert not [f for f in files if str(build) in f], "a file of the build folder"
depends = subprocess.run(["dpkg-deb", "-f", str(deb), "Depends"], check=True, stdout=subprocess.PIPE,
                         text=True).stdout
for package in ("paraview (>=", "python3-paraview", "libsqlite3-0", "libzstd1", "libopenvdb"):
    assert package in depends, (package, depends)
print("%s: %d entries; Depends: %s" % (deb.name, len(files), depends.strip()))
shutil.rmtree(work)
