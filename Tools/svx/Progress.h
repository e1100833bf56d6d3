/**
 * @file Progress.h
 * @brief A progress line on stderr for VTK algorithms, shown only on a terminal.
 */
#pragma once

#include <string>

class vtkAlgorithm;

namespace svxtool
{

/// Shows "label: NN %" on stderr while the algorithm runs, if stderr is a terminal.
void showProgress(vtkAlgorithm* algorithm, const std::string& label);

} // namespace svxtool
