#include "Progress.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <unistd.h>

#include <cstdio>

namespace svxtool
{

namespace
{
struct ProgressLine
{
  std::string label;
  int shown = -1;
};

void onProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* line = static_cast<ProgressLine*>(clientData);
  const int percent = static_cast<int>(*static_cast<double*>(callData) * 100.0);
  if (percent != line->shown)
  {
    line->shown = percent;
    std::fprintf(stderr, "\r%s: %3d %%%s", line->label.c_str(), percent, percent >= 100 ? "\n" : "");
    std::fflush(stderr);
  }
}

void deleteLine(void* clientData)
{
  delete static_cast<ProgressLine*>(clientData);
}
} // namespace

void showProgress(vtkAlgorithm* algorithm, const std::string& label)
{
  if (!isatty(STDERR_FILENO))
  {
    return;
  }
  vtkNew<vtkCallbackCommand> command;
  command->SetCallback(onProgress);
  command->SetClientData(new ProgressLine{ label });
  command->SetClientDataDeleteCallback(deleteLine);
  algorithm->AddObserver(vtkCommand::ProgressEvent, command);
}

} // namespace svxtool
