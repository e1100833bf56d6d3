/**
 * @file InputFile.h
 * @brief The checks every reader of a user's file makes first, and how what a file says is
 * shown in a message.
 */
#pragma once

#include <filesystem>
#include <string>

namespace svx
{

/// Why a path cannot be read as a file: "no such file", "not a regular file" (a folder, a
/// device) or "the file is empty"; empty when it can.
inline std::string inputFileProblem(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    return "no such file";
  }
  if (!std::filesystem::is_regular_file(path, ec))
  {
    return "not a regular file";
  }
  return std::filesystem::file_size(path, ec) == 0 ? "the file is empty" : "";
}

/// A message as a terminal may show it: control characters that a hostile file made it quote
/// (escape sequences, NULs, which would also cut a C string) become '?'; line breaks stay.
inline std::string printable(std::string message)
{
  for (char& c : message)
  {
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f)
    {
      c = '?';
    }
  }
  return message;
}

} // namespace svx
