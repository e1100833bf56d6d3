/**
 * @file TransferFunctionSpec.h
 * @brief The transfer-function JSON of `svx render --tf` (format in TransferFunctionFile.h),
 * parsed and checked without VTK, so that it can be fuzzed on its own: every number finite,
 * colours in [0, 1], opacities and the unit distance non-negative and positive.
 */
#pragma once

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace svxtool
{

/// A transfer function that is malformed; the message names the file and the problem.
class TransferFunctionError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct TransferFunctionSpec
{
  std::optional<double> unitDistance; ///< absent: the volume's smallest spacing
  bool shade = true;
  bool labels = false;                                  ///< the "labels" form
  std::map<double, std::array<double, 4>> labelColours; ///< label: r, g, b, a
  std::vector<std::array<double, 4>> colour;            ///< x, r, g, b
  std::vector<std::array<double, 2>> opacity;           ///< x, a
};

/// Parses JSON text; `path` names the file in messages. Throws TransferFunctionError.
TransferFunctionSpec parseTransferFunction(const std::string& text, const std::string& path);

} // namespace svxtool
