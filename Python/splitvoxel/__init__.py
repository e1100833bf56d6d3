"""Split-voxel volumes for VTK.

Import VTK first (``import vtk``), then ``import splitvoxel``:

    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputConnection(reader.GetOutputPort())
    converter.SetKindToLabels()
"""

import vtkmodules  # noqa: F401  (the wrapped modules depend on VTK's own)

from .vtkSplitVoxelFilters import *  # noqa: F401,F403
from .vtkSplitVoxelRendering import *  # noqa: F401,F403
