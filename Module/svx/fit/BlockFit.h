/**
 * @file BlockFit.h
 * @brief Fitting one split voxel to a block's window (DESIGN section 2).
 *
 * Labels: the two most frequent labels of the window among those present in the block itself
 * (so that a block never takes values it does not hold), their barycentres and counts give
 * the plane. Intensities: a 1-D 2-means from the window's min and max, the clusters' means
 * (or the paper's medians: FitParameters::intensityValue) as values, and the plane from the
 * clusters' barycentres as for labels.
 */
#pragma once

#include "FitParameters.h"
#include "FitWindow.h"
#include "../encoding/PlaneCode.h"
#include "../SplitVoxel.h"
#include "../encoding/ValueCodec.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace svx
{

/// Count and position sum of one class of window voxels.
struct ClassMoments
{
  glm::vec3 sum{ 0.0f };
  int count = 0;

  void add(const glm::vec3& p)
  {
    sum += p;
    ++count;
  }
  glm::vec3 barycentre() const { return sum / static_cast<float>(count); }
};

/// The plane between two classes: normal from the back barycentre to the front one, placed
/// so that each side's share follows the class counts. Returns false when the barycentres
/// are closer than minSeparation (in the block's local units).
bool planeFromMoments(const ClassMoments& front, const ClassMoments& back, float minSeparation, Plane& plane);

/// The plane moved along its normal until frontShare of the unit cube lies on its front side.
Plane keepingShares(const Plane& plane, float frontShare);
/// A split voxel's plane between the cell's own classes as `placement` puts it: Barycentres
/// leaves it as planeFromMoments placed it; Volume moves it along its normal until each side
/// holds its class's share of the cell (keepingShares), but never past either class's
/// barycentre, which stays on its own side: a thin structure in the middle of a cell is neither
/// thickened to half the cell nor moved to its corner.
Plane placedBy(PlanePlacement placement, const Plane& plane, const ClassMoments& front, const ClassMoments& back);

/// A uniform voxel that keeps, for shading, the plane of a boundary seen around it, when the
/// plane touches the cell (a boundary on its face, typically). Planes further away would shade
/// little and cost their bytes in every brick near a boundary.
SplitVoxel uniformNear(uint16_t code, const Plane& plane);

/// How often one label occurs among some window voxels, and where.
struct LabelTally
{
  uint16_t code;
  int inBlock;
  int count;
  glm::ivec3 columns; ///< sum of the window's integer position columns (FitWindow.h)

  ClassMoments moments(float columnScale) const { return { glm::vec3(columns) * columnScale, count }; }
};

/// Fits split voxels; holds scratch buffers, so use one per thread.
class BlockFitter
{
public:
  /// intensityThresholdCodes: the mean-difference threshold already in code units.
  BlockFitter(VolumeKind kind, const FitParameters& params, double intensityThresholdCodes);

  SplitVoxel fit(const FitWindow& window);
  /// FitStatistics::Block: where the boundary crosses the block from the block's own voxels;
  /// its direction from the same two classes over the window when they stand far enough apart
  /// there and face the same way, which steadies the normals of a block of 2^3. Labels: the
  /// block's own two most frequent labels; a block that comes out uniform takes, for shading,
  /// the plane the window fit sees. Intensities: the window's clusters and values (noise cannot
  /// sway them).
  SplitVoxel fitBlockInWindow(const FitWindow& window);
  /// The uniform voxel of an intensity block: the mean or median of its own codes (as fitIntensity
  /// gives for a window whose range is under the threshold).
  SplitVoxel uniformBlock(const SlabView<uint16_t>& codes, const Dims& block, int blockSize);
  SplitVoxel fitLabels(const FitWindow& window);
  /// fitLabels over the block's own voxels only.
  SplitVoxel fitBlockLabels(const FitWindow& window);
  SplitVoxel fitIntensity(const FitWindow& window);

private:
  /// The window's two intensity clusters (1-D 2-means); false when it holds one material.
  struct IntensityClusters
  {
    uint32_t cut = 0;           ///< codes above it are high
    uint16_t low = 0, high = 0; ///< the clusters' values (FitParameters::intensityValue)
    ClassMoments lowMoments, highMoments;
  };
  bool clusterIntensities(const FitWindow& window, IntensityClusters& clusters);
  SplitVoxel fitIntensityBlockInWindow(const FitWindow& window);
  /// The value of the block's own codes (FitParameters::intensityValue).
  uint16_t blockValue(const FitWindow& window);
  /// The split or uniform voxel of the labels tallied in Tallies.
  SplitVoxel chooseLabels(const FitWindow& window);
  /// The value of BlockCodes: their rounded mean, or their lower median.
  uint16_t blockCodesValue();
  /// The lower medians of the codes <= cut (lowCount of them) and of the others: a walk over
  /// a histogram for small code ranges, selection otherwise.
  std::pair<uint16_t, uint16_t> clusterMedians(
    const std::vector<uint16_t>& codes, uint16_t lowest, uint16_t highest, uint32_t cut, size_t lowCount);

  VolumeKind Kind;
  FitParameters Params;
  double ThresholdCodes;
  std::vector<LabelTally> Tallies;
  std::vector<uint16_t> BlockCodes;
  std::vector<uint16_t> Histogram;
  std::vector<uint16_t> HighCodes;
};

} // namespace svx
