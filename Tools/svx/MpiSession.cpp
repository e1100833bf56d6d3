#include "MpiSession.h"

#include "vtkMultiProcessController.h"
#ifdef SVX_HAVE_MPI
#include "vtkMPIController.h"
#include "vtk_mpi.h"
#endif

#include <iostream>

#include <cstdlib>

namespace svxtool
{

namespace
{
/// Open MPI's and MPICH's launchers say how many ranks they started; one (a singleton, such
/// as a serial pvbatch that runs svx) is not a parallel run.
bool launchedByMpi()
{
  for (const char* name : { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE" })
  {
    if (const char* size = std::getenv(name); size && std::atoi(size) > 1)
    {
      return true;
    }
  }
  return false;
}
} // namespace

MpiSession::MpiSession(int* argc, char*** argv)
{
#ifdef SVX_HAVE_MPI
  if (launchedByMpi())
  {
    vtkMPIController* controller = vtkMPIController::New();
    controller->Initialize(argc, argv);
    vtkMultiProcessController::SetGlobalController(controller);
  }
#else
  (void)argc;
  (void)argv;
  (void)launchedByMpi;
#endif
}

MpiSession::~MpiSession()
{
  if (vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController())
  {
    controller->Finalize();
    vtkMultiProcessController::SetGlobalController(nullptr);
    controller->Delete();
  }
}

int MpiSession::rank()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller ? controller->GetLocalProcessId() : 0;
}

int MpiSession::failed(int code)
{
#ifdef SVX_HAVE_MPI
  if (ranks() > 1)
  {
    std::cerr.flush();
    MPI_Abort(MPI_COMM_WORLD, code);
  }
#endif
  return code;
}

std::vector<double> MpiSession::gather(double value)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return { value };
  }
  std::vector<double> all(static_cast<size_t>(controller->GetNumberOfProcesses()), value);
  controller->Gather(&value, all.data(), 1, 0);
  return controller->GetLocalProcessId() == 0 ? all : std::vector<double>{ value };
}

int MpiSession::ranks()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller ? controller->GetNumberOfProcesses() : 1;
}

} // namespace svxtool
