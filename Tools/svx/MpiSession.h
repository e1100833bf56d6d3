/**
 * @file MpiSession.h
 * @brief svx under `mpirun`: MPI and VTK's global controller for the run, so that
 * `mpirun -np N svx convert` converts in N pieces at once (vtkSplitVoxelConverter), each rank
 * its own, merged on rank 0. Started alone, svx starts no MPI.
 */
#pragma once

#include <vector>

namespace svxtool
{

class MpiSession
{
public:
  /// Starts MPI when an MPI launcher started this process among several (and svx was built
  /// with VTK's MPI).
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  /// This process's rank and the ranks' count: 0 and 1 without MPI.
  static int rank();
  static int ranks();
  /// A command's failing exit code. Among several ranks a rank that fails alone would leave the
  /// others waiting for it: the whole run is aborted instead (MPI_Abort), with `code`.
  static int failed(int code);
  /// Every rank's `value`, in rank order, on rank 0 (a collective call: every rank makes it);
  /// the other ranks get their own alone.
  static std::vector<double> gather(double value);
};

} // namespace svxtool
