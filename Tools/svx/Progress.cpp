#include "Progress.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <unistd.h>

#include <cstdio>
#include <memory>

namespace svxtool
{

namespace
{
struct ProgressLine
{
  std::string label;
  int shown = -1;
};

void show(ProgressLine& line, double fraction)
{
  const int percent = static_cast<int>(fraction * 100.0);
  if (percent != line.shown)
  {
    line.shown = percent;
    std::fprintf(stderr, "\r%s: %3d %%%s", line.label.c_str(), percent, percent >= 100 ? "\n" : "");
    std::fflush(stderr);
  }
}

void onProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  show(*static_cast<ProgressLine*>(clientData), *static_cast<double*>(callData));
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

std::function<bool(double)> progressPrinter(const std::string& label)
{
  if (!isatty(STDERR_FILENO))
  {
    return nullptr;
  }
  auto line = std::make_shared<ProgressLine>(ProgressLine{ label });
  return [line](double fraction)
  {
    show(*line, fraction);
    return true;
  };
}

} // namespace svxtool
