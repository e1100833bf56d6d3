/**
 * @file GridFile.h
 * @brief What the VDB readers and writers here share (private: it includes OpenVDB).
 */
#pragma once

#include "../Volume.h"

#include <openvdb/openvdb.h>

#include <string>

namespace svx::vdb
{

/// Registers OpenVDB's grid types, once per process.
void initializeOpenVdb();

/// Keeps the box [0, dims) in the grid's metadata: the volume a reader gives back, borders of
/// background included.
void recordBox(openvdb::GridBase& grid, const Dims& dims);

/// Writes grids, zip-compressed, to a temporary file beside `path` renamed onto it at the end:
/// a failure leaves no file and never a partial one. Throws VdbError.
void writeGridsAtomically(const std::string& path, const openvdb::GridCPtrVec& grids);

} // namespace svx::vdb
