/**
 * @file DirectLabelFit.h
 * @brief Fitting a coarse level of a label volume directly from the input's statistics under
 * each cell (LabelStatistics.h), rather than from the split voxels of the level below (DESIGN
 * section 2, "Measured beyond the paper").
 *
 * A cell of level L stands for its block of 2^L input voxels, with no overlap: its two most
 * frequent labels, their barycentres and counts give the plane (planeFromMoments). A cell
 * holding one label, or two whose barycentres nearly coincide, is uniform; for shading it keeps
 * the plane between its label and the most frequent other label of its 3^3 cells, when that
 * plane touches it.
 */
#pragma once

#include "FitParameters.h"
#include "LabelStatistics.h"
#include "../Parallel.h"
#include "../SplitVoxel.h"

#include <vector>

namespace svx
{

/// The split voxel of one cell of `level` from its labels, most frequent first (no shading
/// plane). minSeparation: in the cell's local units.
SplitVoxel fitCellLabels(
  const LabelMoment* labels, int count, int level, float minSeparation, PlanePlacement placement);

/// Cell rows [rowBegin, rowEnd) of the level of `statistics`, which holds them and, where the
/// level has them, the neighbouring rows rowBegin - 1 and rowEnd (for the shading planes), with
/// fit's separation threshold and plane placement.
std::vector<SplitVoxel> fitLabelRows(const LabelStatisticsRows& statistics, int rowBegin, int rowEnd,
  const FitParameters& fit, const TaskOptions& options = {});

} // namespace svx
