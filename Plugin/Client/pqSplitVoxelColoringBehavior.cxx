#include "pqSplitVoxelColoringBehavior.h"

#include <pqApplicationCore.h>
#include <pqDataRepresentation.h>
#include <pqDisplayColorWidget.h>
#include <pqServerManagerModel.h>
#include <pqView.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkEventQtSlotConnect.h>
#include <vtkSMArrayListDomain.h>
#include <vtkSMPVRepresentationProxy.h>
#include <vtkSMProperty.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMViewProxy.h>

#include <QPointer>
#include <QTimer>

#include <cstring>
#include <string>

namespace
{
const char* const RepresentationName = "Split Voxel";

// The array ParaView's Volume representation would pick: the first point array; a split-voxel
// dataset has none, so the first field array other than the two that describe its levels.
bool pickArray(vtkSMProxy* proxy, std::string& name, int& association)
{
  vtkSMProperty* colorArray = proxy->GetProperty("ColorArrayName");
  auto* arrays = colorArray ? colorArray->FindDomain<vtkSMArrayListDomain>() : nullptr;
  if (!arrays)
  {
    return false;
  }
  int chosen = -1;
  for (unsigned int i = 0; i < arrays->GetNumberOfStrings(); ++i)
  {
    const char* candidate = arrays->GetString(i);
    const int where = arrays->GetFieldAssociation(i);
    if (where == vtkDataObject::POINT)
    {
      chosen = static_cast<int>(i);
      break;
    }
    if (chosen < 0 && where == vtkDataObject::FIELD && std::strcmp(candidate, "SplitVoxelLevels") != 0 &&
      std::strcmp(candidate, "SplitFractions") != 0)
    {
      chosen = static_cast<int>(i);
    }
  }
  if (chosen < 0)
  {
    return false;
  }
  name = arrays->GetString(static_cast<unsigned int>(chosen));
  association = arrays->GetFieldAssociation(static_cast<unsigned int>(chosen));
  return true;
}
}

pqSplitVoxelColoringBehavior::pqSplitVoxelColoringBehavior(QObject* parent)
  : QObject(parent)
  , Links(vtkEventQtSlotConnect::New())
{
}

pqSplitVoxelColoringBehavior::~pqSplitVoxelColoringBehavior()
{
  this->Links->Delete();
}

void pqSplitVoxelColoringBehavior::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  this->connect(model, &pqServerManagerModel::representationAdded, this, &pqSplitVoxelColoringBehavior::watch);
  this->connect(model, &pqServerManagerModel::representationRemoved, this, &pqSplitVoxelColoringBehavior::forget);
  for (pqRepresentation* representation : model->findItems<pqRepresentation*>())
  {
    this->watch(representation);
  }
}

void pqSplitVoxelColoringBehavior::shutdown()
{
  this->Links->Disconnect();
  this->disconnect();
}

void pqSplitVoxelColoringBehavior::watch(pqRepresentation* representation)
{
  vtkSMProxy* proxy = representation->getProxy();
  if (vtkSMProperty* type = proxy->GetProperty("Representation"))
  {
    this->Links->Connect(
      type, vtkCommand::ModifiedEvent, this, SLOT(representationTypeChanged(vtkObject*, unsigned long, void*)), proxy);
    this->colourLater(proxy); // a new display may start as Split Voxel (a store's default)
  }
}

void pqSplitVoxelColoringBehavior::forget(pqRepresentation* representation)
{
  if (vtkSMProperty* type = representation->getProxy()->GetProperty("Representation"))
  {
    this->Links->Disconnect(type);
  }
}

void pqSplitVoxelColoringBehavior::representationTypeChanged(vtkObject*, unsigned long, void* proxy)
{
  this->colourLater(static_cast<vtkSMProxy*>(proxy));
}

void pqSplitVoxelColoringBehavior::colourLater(vtkSMProxy* proxy)
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QPointer<pqDataRepresentation> representation = model->findItem<pqDataRepresentation*>(proxy);
  if (!representation)
  {
    return;
  }
  QTimer::singleShot(0, this,
    [representation]()
    {
      if (!representation)
      {
        return; // deleted meanwhile
      }
      vtkSMProxy* display = representation->getProxy();
      const char* type = vtkSMPropertyHelper(display, "Representation").GetAsString();
      if (!type || std::strcmp(type, RepresentationName) != 0 ||
        vtkSMPVRepresentationProxy::GetUsingScalarColoring(display))
      {
        return;
      }
      std::string name;
      int association = vtkDataObject::POINT;
      if (!pickArray(display, name, association) ||
        !vtkSMPVRepresentationProxy::SetScalarColoring(display, name.c_str(), association))
      {
        return;
      }
      vtkSMPVRepresentationProxy::RescaleTransferFunctionToDataRange(display, true);
      if (pqView* view = representation->getView())
      {
        pqDisplayColorWidget::updateScalarBarVisibility(view->getViewProxy(), display);
      }
      display->UpdateVTKObjects();
      representation->renderViewEventually();
    });
}
