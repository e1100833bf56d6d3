/**
 * @file vtkSplitVoxelRanks.h
 * @brief Private helpers of vtkSplitVoxelConverter, not installed: what the ranks of a parallel
 * conversion (vtkSplitVoxelConverter in pieces, under `mpirun`: pvserver, pvbatch, svx convert)
 * agree on, through VTK's global controller.
 *
 * Every exchange starts with an agreement: each rank says whether its part went well, and all
 * go on only when all did. A rank that fails says so at the next agreement and stops there; so
 * do the others, once they hear it: no rank waits for one that stopped.
 */
#ifndef vtkSplitVoxelRanks_h
#define vtkSplitVoxelRanks_h

#include <set>

class vtkMultiProcessController;

namespace vtkSplitVoxelRanks
{

/// The global controller when it runs `pieces` processes and this one is piece `piece`;
/// otherwise (one process, or pieces asked for apart from the processes) null.
vtkMultiProcessController* ForPieces(int piece, int pieces);

/// True when every rank's `ok` is true.
bool Agree(vtkMultiProcessController* ranks, bool ok);

///@{
/// After an agreement: every rank's labels (the union), or value range (of the ranks that saw
/// values: `sawValues` is then true).
void CombineLabels(vtkMultiProcessController* ranks, std::set<double>& labels);
void CombineRange(vtkMultiProcessController* ranks, bool& sawValues, double& lowest, double& highest);
///@}

}

#endif
