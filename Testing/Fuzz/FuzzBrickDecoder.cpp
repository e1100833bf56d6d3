// libFuzzer target: the brick decoders and the zstd frame reader (BrickCoding.h) on any bytes.
// A std::runtime_error is their answer to bad bytes; a crash, a sanitizer report, another
// exception or a decoded brick of the wrong size is a finding.
#include "BrickFuzzInput.h"

#include "svx/encoding/BrickCoding.h"

#include <cstdlib>
#include <stdexcept>

namespace
{
template<class Decode>
void decodeOrReject(Decode decode)
{
  try
  {
    decode();
  }
  catch (const std::runtime_error&)
  {
  }
}

void require(bool condition)
{
  if (!condition)
  {
    std::abort(); // libFuzzer keeps the input as a crash
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::optional<svx::fuzz::BrickInput> input = svx::fuzz::parseBrickInput(data, size);
  if (!input)
  {
    return 0;
  }
  decodeOrReject(
    [&] { require(svx::decodeBrick(input->bytes, input->count, input->valueBytes).size() == input->count); });
  decodeOrReject(
    [&] { require(svx::decodeValueBrick(input->bytes, input->count, input->valueBytes).size() == input->count); });
  decodeOrReject([&] { require(svx::decompressBytes(input->bytes, 64 * input->count).size() <= 64 * input->count); });
  return 0;
}
