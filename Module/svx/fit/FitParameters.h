/**
 * @file FitParameters.h
 * @brief The parameters of split-voxel fitting (DESIGN section 2), with the paper's defaults.
 */
#pragma once

#include <string>

namespace svx
{

enum class VolumeKind; // ValueCodec.h

/// Which voxels choose a split voxel's values and plane (BlockFit.h).
enum class FitStatistics : int
{
  /// The paper's: the whole window, block and overlap, chooses everything.
  Window = 0,
  /// The block's own voxels place the boundary (and, for labels, choose the two labels); the
  /// window gives its direction when it sees the same two classes apart, and the values of
  /// intensities. Thin structures, which the window alone puts at its centre, survive.
  Block = 1
};

const char* fitStatisticsName(FitStatistics statistics);
/// "window" or "block"; throws std::invalid_argument for anything else.
FitStatistics fitStatisticsFromName(const std::string& name);

/// What the split voxels of the levels above the first are fitted to (OctreeBuilder.h).
enum class CoarseFit : int
{
  /// The paper's: the octant values of the split voxels of the level below (N = 4, overlap M).
  Hierarchy = 0,
  /// Labels only: the input's label statistics under each cell (DirectLabelFit.h), built
  /// bottom-up without reading the input again. Intensity volumes use the hierarchy.
  Direct = 1
};

const char* coarseFitName(CoarseFit fit);
/// "hierarchy" or "direct"; throws std::invalid_argument for anything else.
CoarseFit coarseFitFromName(const std::string& name);

/// Intensities: the value a cluster of a split voxel, or a uniform voxel, keeps of its voxels.
enum class IntensityValue : int
{
  /// The paper's: the lower median, which a few outlying voxels cannot sway.
  Median = 0,
  /// The mean: the value of least squared error, which is what a picture's error adds up. On the
  /// intensity volumes of the rendering evaluation it gained at 39 of 44 levels, up to 2.2 dB
  /// (docs/benchmarks/rendering.md).
  Mean = 1
};

const char* intensityValueName(IntensityValue value);
/// "median" or "mean"; throws std::invalid_argument for anything else.
IntensityValue intensityValueFromName(const std::string& name);

/// Where a split voxel's plane crosses its cell, along the normal its classes' barycentres give.
/// FitStatistics::Window always places it between the window's barycentres (the paper's fit).
enum class PlanePlacement : int
{
  /// The paper's: through the point that divides the classes' barycentres by their counts.
  Barycentres = 0,
  /// Where each side of the plane holds its class's share of the cell's voxels, as far as it
  /// can without passing either class's barycentre, so that a thin structure in a coarse cell
  /// stays thin rather than filling the cell up to its barycentre (BlockFit.h placedByVolume).
  Volume = 1
};

const char* planePlacementName(PlanePlacement placement);
/// "barycentres" or "volume"; throws std::invalid_argument for anything else.
PlanePlacement planePlacementFromName(const std::string& name);

struct FitParameters
{
  /// N: edge of the block that one split voxel replaces, in input voxels.
  int blockSize = 2;
  /// M: layers of neighbouring voxels added around the block for the fit. The paper's is 2;
  /// 1 gained on 39 of the 44 intensity levels of the rendering evaluation, up to 1.8 dB (README
  /// "Fitting"), and left the label volumes' coarse levels as they were.
  int overlap = 1;
  /// Two classes whose barycentres are closer than this (in input voxels) make a uniform voxel.
  double separationThreshold = 0.25;
  /// Intensities: two 2-means clusters whose means are closer than this (in data units) make
  /// a uniform voxel. 20 rather than 10, which split 77 % of the level-1 cells of a noisy 8-bit
  /// micro-CT (31 % at 20): on the rendering evaluation's eleven intensity volumes the stores
  /// shrank by 6-44 % (README "Fitting") and no level lost more than 0.11 dB of its PSNR over
  /// linear.
  double intensityThreshold = 20.0;
  /// Intensities: the cap on 2-means iterations.
  int maxIterations = 16;
  FitStatistics statistics = FitStatistics::Block;
  CoarseFit coarseFit = CoarseFit::Direct;
  IntensityValue intensityValue = IntensityValue::Mean;
  PlanePlacement planePlacement = PlanePlacement::Volume;

  /// An empty string when the parameters are usable, otherwise what is wrong with them.
  std::string validate() const;
  /// These parameters as a volume of that kind uses them: intensities have no direct fit.
  FitParameters forKind(VolumeKind kind) const;
};

} // namespace svx
