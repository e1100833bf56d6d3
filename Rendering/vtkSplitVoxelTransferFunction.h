/**
 * @class vtkSplitVoxelTransferFunction
 * @brief Samples a vtkVolumeProperty into the colour and extinction of every value code of a
 * split-voxel volume.
 *
 * Colour comes from the property's colour transfer function (or its grey-level function),
 * opacity from its scalar opacity function, both evaluated at each code's data value. For a
 * label volume these are the exact label values, never values between labels. The opacity per
 * ScalarOpacityUnitDistance u becomes extinction tau = -ln(1 - alpha) / u, in inverse world
 * units, so that a segment of length dt absorbs 1 - exp(-tau dt).
 */
#ifndef vtkSplitVoxelTransferFunction_h
#define vtkSplitVoxelTransferFunction_h

#include "vtkObject.h"
#include "vtkSplitVoxelRenderingModule.h"

#include <memory>
#include <vector>

class vtkSplitVoxelImageData;
class vtkVolumeProperty;

namespace svx
{
class TransferFunctionTable;
class ValueCodec;
struct Shading;
}

class VTKSPLITVOXELRENDERING_EXPORT vtkSplitVoxelTransferFunction : public vtkObject
{
public:
  /// Creates an empty table (no codes) until Sample.
  static vtkSplitVoxelTransferFunction* New();
  /// VTK's type information (Superclass, IsA, SafeDownCast).
  vtkTypeMacro(vtkSplitVoxelTransferFunction, vtkObject);
  /// Prints the number of codes sampled.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Samples the property (component 0) for the codes of the volume. Returns false with an
  /// error when the volume holds no split voxels or the property is missing.
  bool Sample(vtkVolumeProperty* property, vtkSplitVoxelImageData* volume);

  ///@{
  /// The sampled table: number of codes, and per code its data value, colour and extinction
  /// (0, black and 0 for a code out of range).
  int GetNumberOfCodes() const;
  double GetValue(int code) const;
  void GetColor(int code, double rgb[3]) const;
  double GetExtinction(int code) const;
  ///@}

#if !defined(__VTK_WRAP__)
  /// The same for the codes of a codec (a volume not in a pipeline); also samples the
  /// property's gradient opacity for intensities. False, with an error, without a property.
  bool Sample(vtkVolumeProperty* property, const svx::ValueCodec& codec);
  /// The sampled table as the core renderer takes it.
  const svx::TransferFunctionTable& GetTable() const
  {
    return *this->Table;
  }
  /// The property's shading: on or off, ambient, diffuse, specular and specular power.
  static svx::Shading GetShading(vtkVolumeProperty* property);
#endif

protected:
  vtkSplitVoxelTransferFunction();
  ~vtkSplitVoxelTransferFunction() override;

private:
  vtkSplitVoxelTransferFunction(const vtkSplitVoxelTransferFunction&) = delete;
  void operator=(const vtkSplitVoxelTransferFunction&) = delete;

  bool IsCode(int code) const;
#if !defined(__VTK_WRAP__)
  /// The property's gradient opacity into the table (none where disabled or 1 everywhere).
  void SampleGradientOpacity(vtkVolumeProperty* property, const svx::ValueCodec& codec);
#endif

  std::unique_ptr<svx::TransferFunctionTable> Table;
  std::vector<double> Values;
};

#endif
