/**
 * @file ImageFiles.h
 * @brief Writing rendered frames with OpenImageIO: PNG (8-bit RGB over black) or, for .exr,
 * float RGBA (premultiplied, as EXR expects); and the 16-bit id map.
 */
#pragma once

#include "svx/encoding/ValueCodec.h"
#include "svx/render/Renderer.h"

#include <string>

namespace svxtool
{

/// Throws CommandError when the file cannot be written.
void writeImage(const std::string& path, const svx::RenderedImage& image);

/// A 16-bit grey PNG holding, per pixel, the data value + 1 where the ray reached the hit
/// opacity, and 0 where it never did.
void writeIdMap(const std::string& path, const svx::RenderedImage& image, const svx::ValueCodec& codec);

} // namespace svxtool
