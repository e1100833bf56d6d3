"""pvbatch under mpirun: the Split Voxel Converter writing a store, each rank converting its
piece and rank 0 merging them, makes the store a serial `svx convert` makes, brick for brick.

Arguments: the plugin library, then the svx tool.
"""

import os
import subprocess
import sys
import tempfile

from paraview.simple import LoadPlugin, XMLImageDataReader
from paraview import servermanager
from stores import bricks_of

plugin, svx = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
tmp = tempfile.mkdtemp()
volume = os.path.join(tmp, "phantom.vti")
serial = os.path.join(tmp, "serial.svx")
# svx alone, not as a rank of this job: without the launcher's environment.
alone = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PMI_"))}
subprocess.run([svx, "generate", "phantom", volume, "--size", "150"], check=True, stdout=subprocess.DEVNULL, env=alone)
subprocess.run([svx, "convert", volume, serial, "--kind", "intensity"], check=True, stdout=subprocess.DEVNULL, env=alone)


store = os.path.join(tmp, "ranks.svx")
converter = SplitVoxelConverter(Input=XMLImageDataReader(FileName=[volume]))
converter.Kind = 1  # intensity
converter.StoreFile = store
converter.UpdatePipeline()
points = converter.GetDataInformation().GetNumberOfPoints()
same = bricks_of(store) == bricks_of(serial)
print("pvbatch on %d ranks: %d bricks, %d points in all, the serial store's: %s" % (ranks, len(bricks_of(store)),
                                                                                   points, same))
assert ranks == 2, ranks
assert same, "the ranks' store differs from the serial one"
assert not [name for name in os.listdir(tmp) if ".piece-" in name], os.listdir(tmp)
