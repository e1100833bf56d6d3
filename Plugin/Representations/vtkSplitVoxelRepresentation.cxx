#include "vtkSplitVoxelRepresentation.h"

#include "vtkSplitVoxelImageData.h"
#include "vtkSplitVoxelVolumeMapper.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOutlineSource.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkProcessModule.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

vtkStandardNewMacro(vtkSplitVoxelRepresentation);

vtkSplitVoxelRepresentation::vtkSplitVoxelRepresentation()
{
  // Where this rank holds no data (a client), the actor draws the bounds' outline.
  this->Actor->SetLODMapper(this->OutlineMapper);
  this->Actor->SetMapper(this->Mapper);
  // Unshaded until asked, as ParaView's Volume representation.
  this->Property->SetShade(0);
  this->DefaultMemoryBudget = this->Mapper->GetMemoryBudget();
  // Progressive frames are completed by the interactor's timer, which only a GUI's event loop
  // runs: pvbatch and the servers draw each frame whole (a screenshot is then the full picture).
  const vtkProcessModule::ProcessTypes type = vtkProcessModule::GetProcessType();
  if (type == vtkProcessModule::PROCESS_BATCH || type == vtkProcessModule::PROCESS_SERVER ||
    type == vtkProcessModule::PROCESS_RENDER_SERVER)
  {
    this->Mapper->SetProgressiveRendering(false);
  }
}

vtkSplitVoxelRepresentation::~vtkSplitVoxelRepresentation() = default;

void vtkSplitVoxelRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mapper: " << this->Mapper.Get() << "\n";
}

int vtkSplitVoxelRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // clients and render servers have none
  return 1;
}

int vtkSplitVoxelRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMath::UninitializeBounds(this->DataBounds);
  this->DataSize = 0;
  vtkImageData* input =
    inputVector[0]->GetNumberOfInformationObjects() == 1 ? vtkImageData::GetData(inputVector[0], 0) : nullptr;
  // A copy of the input's own class (a split-voxel dataset keeps its levels, shared), since the
  // pipeline may reuse the input's object; an empty image where there is no input.
  this->Cache = input ? vtk::TakeSmartPointer(input->NewInstance()) : vtkSmartPointer<vtkImageData>::New();
  if (input)
  {
    this->Cache->ShallowCopy(input);
    // A store's piece under a parallel server (vtkSplitVoxelReader): its bounds reach half-way
    // to the next piece's voxels, as far as the mapper draws it, so that the compositing keeps
    // every pixel it draws.
    auto* piece = vtkSplitVoxelImageData::SafeDownCast(this->Cache);
    double bounds[6];
    if (piece && piece->IsPiece())
    {
      piece->GetPieceBounds(bounds);
    }
    else
    {
      this->Cache->GetBounds(bounds);
    }
    this->OutlineSource->SetBounds(bounds);
    this->OutlineSource->GetBounds(this->DataBounds);
    this->DataSize = this->Cache->GetActualMemorySize();
  }
  this->OutlineSource->Update();
  this->Actor->SetEnableLOD(input ? 0 : 1);
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

int vtkSplitVoxelRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* requestType, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(requestType, inInfo, outInfo))
  {
    return 0;
  }
  if (requestType == vtkPVView::REQUEST_UPDATE())
  {
    // The volume stays on the ranks that hold it; the outline goes everywhere.
    vtkPVRenderView::SetPiece(inInfo, this, this->Cache, this->DataSize, 0);
    vtkPVRenderView::SetDeliverToClientAndRenderingProcesses(inInfo, this, false, false, 0);
    vtkPVRenderView::SetPiece(inInfo, this, this->OutlineSource->GetOutputDataObject(0), 0, 1);
    outInfo->Set(vtkPVRenderView::NEED_ORDERED_COMPOSITING(), 1);
    vtkPVRenderView::SetGeometryBounds(inInfo, this, this->DataBounds);
    vtkPVRenderView::SetRequiresDistributedRendering(inInfo, this, true);
    vtkPVRenderView::SetOrderedCompositingConfiguration(
      inInfo, this, vtkPVRenderView::USE_BOUNDS_FOR_REDISTRIBUTION, vtkMath::AreBoundsInitialized(this->DataBounds) ? this->DataBounds : nullptr);
  }
  else if (requestType == vtkPVView::REQUEST_UPDATE_LOD())
  {
    vtkPVRenderView::SetRequiresDistributedRenderingLOD(inInfo, this, true);
  }
  else if (requestType == vtkPVView::REQUEST_RENDER())
  {
    // The data this rank holds, as it is: the view's delivery would hand over a plain
    // vtkImageData (ParaView makes data objects by type, and a split-voxel dataset is
    // VTK_IMAGE_DATA), without the levels.
    if (this->Cache->GetNumberOfPoints() > 0)
    {
      this->Mapper->SetInputData(this->Cache);
    }
    else
    {
      this->Mapper->SetInputConnection(vtkPVRenderView::GetPieceProducer(inInfo, this, 0));
    }
    this->OutlineMapper->SetInputConnection(vtkPVRenderView::GetPieceProducer(inInfo, this, 1));
    this->UpdateColorArray();
  }
  return 1;
}

void vtkSplitVoxelRepresentation::UpdateColorArray()
{
  vtkInformation* info = this->GetInputArrayInformation(0);
  const char* name = info && info->Has(vtkDataObject::FIELD_NAME()) ? info->Get(vtkDataObject::FIELD_NAME()) : nullptr;
  const int association = info && info->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  this->Mapper->SelectScalarArray(name);
  // A split-voxel dataset is coloured by the field array that names its values.
  this->Mapper->SetScalarMode(association == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA
      : association == vtkDataObject::FIELD_ASSOCIATION_NONE ? VTK_SCALAR_MODE_USE_FIELD_DATA
                                                             : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  // Nothing to draw until an array is coloured by (ParaView's "Solid Color").
  this->Actor->SetVisibility(this->GetVisibility() && name && name[0]);
}

bool vtkSplitVoxelRepresentation::AddToView(vtkView* view)
{
  vtkPVRenderView* renderView = vtkPVRenderView::SafeDownCast(view);
  if (!renderView)
  {
    return false;
  }
  renderView->GetRenderer()->AddActor(this->Actor);
  return this->Superclass::AddToView(view);
}

bool vtkSplitVoxelRepresentation::RemoveFromView(vtkView* view)
{
  vtkPVRenderView* renderView = vtkPVRenderView::SafeDownCast(view);
  if (!renderView)
  {
    return false;
  }
  renderView->GetRenderer()->RemoveActor(this->Actor);
  return this->Superclass::RemoveFromView(view);
}

void vtkSplitVoxelRepresentation::SetShade(bool shade)
{
  this->Property->SetShade(shade ? 1 : 0);
}

void vtkSplitVoxelRepresentation::SetAmbient(double value)
{
  this->Property->SetAmbient(value);
}

void vtkSplitVoxelRepresentation::SetDiffuse(double value)
{
  this->Property->SetDiffuse(value);
}

void vtkSplitVoxelRepresentation::SetSpecular(double value)
{
  this->Property->SetSpecular(value);
}

void vtkSplitVoxelRepresentation::SetSpecularPower(double value)
{
  this->Property->SetSpecularPower(value);
}

void vtkSplitVoxelRepresentation::SetPixelTolerance(double pixels)
{
  this->Mapper->SetPixelTolerance(pixels);
}

void vtkSplitVoxelRepresentation::SetReconstructionMode(int mode)
{
  this->Mapper->SetReconstructionMode(mode);
}

void vtkSplitVoxelRepresentation::SetInputKind(int kind)
{
  this->Mapper->SetInputKind(kind);
}

void vtkSplitVoxelRepresentation::SetMemoryBudget(int mebibytes)
{
  this->Mapper->SetMemoryBudget(mebibytes > 0 ? mebibytes : this->DefaultMemoryBudget);
}

void vtkSplitVoxelRepresentation::SetMapperBlendMode(int mode)
{
  this->Mapper->SetBlendMode(mode);
}

void vtkSplitVoxelRepresentation::SetMapperCropping(int on)
{
  this->Mapper->SetCropping(on);
}

void vtkSplitVoxelRepresentation::SetMapperCroppingRegionPlanes(
  double xmin, double xmax, double ymin, double ymax, double zmin, double zmax)
{
  this->Mapper->SetCroppingRegionPlanes(xmin, xmax, ymin, ymax, zmin, zmax);
}

void vtkSplitVoxelRepresentation::SetMapperCroppingRegionFlags(int flags)
{
  this->Mapper->SetCroppingRegionFlags(flags);
}
