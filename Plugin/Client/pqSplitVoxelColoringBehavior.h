// pqSplitVoxelColoringBehavior: in the ParaView GUI, a representation switched to "Split Voxel"
// (from the toolbar, the Properties panel, or a store's default on Apply) while colouring by no
// array is coloured by the data's own scalars, as ParaView does for its Volume representation.
// Without it, the volume would draw nothing until the user picked an array.
#ifndef pqSplitVoxelColoringBehavior_h
#define pqSplitVoxelColoringBehavior_h

#include <QObject>

class pqRepresentation;
class vtkEventQtSlotConnect;
class vtkObject;
class vtkSMProxy;

class pqSplitVoxelColoringBehavior : public QObject
{
  Q_OBJECT

public:
  explicit pqSplitVoxelColoringBehavior(QObject* parent = nullptr);
  ~pqSplitVoxelColoringBehavior() override;

  // The plugin's auto-start interface calls these when the GUI loads and unloads it.
  void startup();
  void shutdown();

private Q_SLOTS:
  void watch(pqRepresentation* representation);
  void forget(pqRepresentation* representation);
  void representationTypeChanged(vtkObject* property, unsigned long, void* proxy);

private:
  // Colours the representation of this proxy by its data's scalars if it shows Split Voxel and
  // colours by no array; later, once the property change that asked for it has been pushed.
  void colourLater(vtkSMProxy* proxy);

  vtkEventQtSlotConnect* Links;
};

#endif
