#include "vtkSplitVoxelRanks.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

#include <limits>
#include <vector>

namespace vtkSplitVoxelRanks
{

vtkMultiProcessController* ForPieces(int piece, int pieces)
{
  vtkMultiProcessController* global = vtkMultiProcessController::GetGlobalController();
  if (pieces > 1 && global && global->GetNumberOfProcesses() == pieces && global->GetLocalProcessId() == piece)
  {
    return global;
  }
  return nullptr;
}

bool Agree(vtkMultiProcessController* ranks, bool ok)
{
  const int mine = ok ? 1 : 0;
  int all = 0;
  ranks->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  return all == 1;
}

void CombineLabels(vtkMultiProcessController* ranks, std::set<double>& labels)
{
  const std::vector<double> mine(labels.begin(), labels.end());
  const vtkIdType count = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> counts(static_cast<size_t>(ranks->GetNumberOfProcesses()));
  ranks->AllGather(&count, counts.data(), 1);
  std::vector<vtkIdType> offsets(counts.size(), 0);
  vtkIdType total = 0;
  for (size_t i = 0; i < counts.size(); ++i)
  {
    offsets[i] = total;
    total += counts[i];
  }
  std::vector<double> all(static_cast<size_t>(total) + 1);
  ranks->AllGatherV(mine.data(), all.data(), count, counts.data(), offsets.data());
  labels.insert(all.begin(), all.begin() + total);
}

void CombineRange(vtkMultiProcessController* ranks, bool& sawValues, double& lowest, double& highest)
{
  const double inf = std::numeric_limits<double>::infinity();
  const double mine[2] = { sawValues ? lowest : inf, sawValues ? -highest : inf };
  double all[2] = { inf, inf };
  ranks->AllReduce(mine, all, 2, vtkCommunicator::MIN_OP);
  sawValues = all[0] != inf;
  if (sawValues)
  {
    lowest = all[0];
    highest = -all[1];
  }
}

}
