/**
 * @file Progress.h
 * @brief A progress line on stderr for VTK algorithms and core tasks, shown only on a terminal.
 */
#pragma once

#include <functional>
#include <string>

class vtkAlgorithm;

namespace svxtool
{

/// Shows "label: NN %" on stderr while the algorithm runs, if stderr is a terminal.
void showProgress(vtkAlgorithm* algorithm, const std::string& label);

/// The same line for the core's progress callbacks (svx::TaskOptions::progress); null when
/// stderr is not a terminal.
std::function<bool(double)> progressPrinter(const std::string& label);

} // namespace svxtool
