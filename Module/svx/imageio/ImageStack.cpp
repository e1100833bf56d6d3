#include "ImageStack.h"

#include "../InputFile.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <system_error>
#include <utility>

namespace svx::imageio
{

namespace fs = std::filesystem;

namespace
{
/// "dir/slice_%04d.tif": what comes before and after the number, and its zero-padded width.
struct Pattern
{
  std::string before;
  std::string after;
  int width = 0;
};

std::optional<Pattern> parsePattern(const std::string& source)
{
  static const std::regex number("%(0?)([0-9]*)d");
  std::smatch m;
  if (!std::regex_search(source, m, number))
  {
    return std::nullopt;
  }
  Pattern p;
  p.before = m.prefix().str();
  p.after = m.suffix().str();
  p.width = m[1].length() && m[2].length() ? std::stoi(m[2].str()) : 0;
  return p;
}

std::string lower(std::string s)
{
  for (char& c : s)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

bool isSliceExtension(const std::string& ext)
{
  return ext == ".tif" || ext == ".tiff" || ext == ".png";
}

/// Names compared with their runs of digits as numbers: slice_2 before slice_10.
bool naturalLess(const std::string& a, const std::string& b)
{
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size())
  {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j])))
    {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie])))
        ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je])))
        ++je;
      const std::string na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      const size_t za = na.find_first_not_of('0'), zb = nb.find_first_not_of('0');
      const std::string ta = za == std::string::npos ? "" : na.substr(za);
      const std::string tb = zb == std::string::npos ? "" : nb.substr(zb);
      if (ta.size() != tb.size())
        return ta.size() < tb.size();
      if (ta != tb)
        return ta < tb;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j])
      return a[i] < b[j];
    ++i;
    ++j;
  }
  return a.size() - i < b.size() - j;
}

std::vector<std::string> folderSlices(const fs::path& folder)
{
  std::vector<std::string> files;
  std::map<std::string, int> extensions;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec))
  {
    const std::string ext = lower(entry.path().extension().string());
    if (entry.is_regular_file(ec) && isSliceExtension(ext))
    {
      files.push_back(entry.path().string());
      ++extensions[ext == ".tiff" ? ".tif" : ext];
    }
  }
  if (ec)
  {
    throw ImageStackError("cannot read the folder " + folder.string() + ": " + ec.message());
  }
  if (files.empty())
  {
    throw ImageStackError("the folder " + folder.string() + " holds no .tif, .tiff or .png slices");
  }
  if (extensions.size() > 1)
  {
    throw ImageStackError("the folder " + folder.string() +
      " mixes .png and .tif slices; name one stack with a pattern such as " + (folder / "slice_%04d.tif").string());
  }
  std::sort(files.begin(), files.end(), naturalLess);
  return files;
}

std::vector<std::string> patternSlices(const Pattern& p, const std::string& source)
{
  const fs::path before(p.before);
  const fs::path folder = before.has_filename() ? before.parent_path() : before;
  const std::string stem = before.has_filename() ? before.filename().string() : "";
  std::error_code ec;
  std::map<long long, std::string> numbered;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder.empty() ? fs::path(".") : folder, ec))
  {
    const std::string name = entry.path().filename().string();
    if (name.size() <= stem.size() + p.after.size() || name.compare(0, stem.size(), stem) != 0 ||
      name.compare(name.size() - p.after.size(), p.after.size(), p.after) != 0)
    {
      continue;
    }
    const std::string digits = name.substr(stem.size(), name.size() - stem.size() - p.after.size());
    if (digits.empty() || digits.size() > 15 || !std::all_of(digits.begin(), digits.end(), ::isdigit))
    {
      continue;
    }
    const long long n = std::stoll(digits);
    const auto [at, added] = numbered.emplace(n, entry.path().string());
    if (!added)
    {
      throw ImageStackError("slices " + at->second + " and " + entry.path().string() + " have the same number");
    }
  }
  if (ec)
  {
    throw ImageStackError("cannot read the folder of " + source + ": " + ec.message());
  }
  if (numbered.empty())
  {
    throw ImageStackError("no file matches " + source);
  }
  std::vector<std::string> files;
  long long expected = numbered.begin()->first;
  for (const auto& [n, file] : numbered)
  {
    if (n != expected)
    {
      throw ImageStackError(
        "slice " + std::to_string(expected) + " of " + source + " is missing (the stack goes on at " + file + ")");
    }
    files.push_back(file);
    ++expected;
  }
  return files;
}

/// OpenImageIO's pixel types beside svx's, one for one (half floats read as floats).
constexpr std::pair<OIIO::TypeDesc::BASETYPE, ScalarType> PixelTypes[] = { { OIIO::TypeDesc::UINT8, ScalarType::UInt8 },
  { OIIO::TypeDesc::INT8, ScalarType::Int8 }, { OIIO::TypeDesc::UINT16, ScalarType::UInt16 },
  { OIIO::TypeDesc::INT16, ScalarType::Int16 }, { OIIO::TypeDesc::UINT32, ScalarType::UInt32 },
  { OIIO::TypeDesc::INT32, ScalarType::Int32 }, { OIIO::TypeDesc::FLOAT, ScalarType::Float32 },
  { OIIO::TypeDesc::DOUBLE, ScalarType::Float64 } };

std::optional<ScalarType> scalarTypeOf(const OIIO::TypeDesc& t)
{
  const auto base =
    t.basetype == OIIO::TypeDesc::HALF ? OIIO::TypeDesc::FLOAT : static_cast<OIIO::TypeDesc::BASETYPE>(t.basetype);
  for (const auto& [pixel, type] : PixelTypes)
  {
    if (pixel == base)
    {
      return type;
    }
  }
  return std::nullopt;
}

OIIO::TypeDesc typeDescOf(ScalarType type)
{
  for (const auto& [pixel, scalar] : PixelTypes)
  {
    if (scalar == type)
    {
      return pixel;
    }
  }
  return OIIO::TypeDesc::UNKNOWN;
}

std::string oiioError(const std::unique_ptr<OIIO::ImageInput>& in)
{
  std::string e = in ? in->geterror() : OIIO::geterror();
  while (!e.empty() && (e.back() == '\n' || e.back() == ' '))
  {
    e.pop_back();
  }
  return e.empty() ? "not a readable image" : e;
}
} // namespace

bool isImageStack(const std::string& source)
{
  std::error_code ec;
  return fs::is_directory(source, ec) || parsePattern(source).has_value() ||
    isSliceExtension(lower(fs::path(source).extension().string()));
}

std::vector<std::string> imageStackFiles(const std::string& source)
{
  if (const std::optional<Pattern> p = parsePattern(source))
  {
    return patternSlices(*p, source);
  }
  std::error_code ec;
  if (fs::is_directory(source, ec))
  {
    return folderSlices(source);
  }
  if (!isSliceExtension(lower(fs::path(source).extension().string())))
  {
    throw ImageStackError(source +
      " is neither a folder of slices, a pattern such as slice_%04d.tif, nor a .tif or "
      ".png file");
  }
  if (const std::string problem = inputFileProblem(source); !problem.empty())
  {
    throw ImageStackError("cannot read " + source + ": " + problem);
  }
  return { source };
}

ImageStackReader::ImageStackReader(const std::string& source)
{
  const std::vector<std::string> files = imageStackFiles(source);
  const bool pages = files.size() == 1 && !fs::is_directory(source) && !parsePattern(source);
  OIIO::ImageSpec first;
  for (const std::string& file : files)
  {
    auto in = OIIO::ImageInput::open(file);
    if (!in)
    {
      throw ImageStackError("cannot read " + file + ": " + oiioError(in));
    }
    for (int page = 0; page == 0 || (pages && in->seek_subimage(page, 0)); ++page)
    {
      const OIIO::ImageSpec& spec = in->spec();
      const std::string slice = "slice " + std::to_string(Slices.size()) + " (" + file +
        (pages ? ", page " + std::to_string(page + 1) : "") + ")";
      if (Slices.empty())
      {
        first = spec;
        const std::optional<ScalarType> type = scalarTypeOf(spec.format);
        if (!type)
        {
          throw ImageStackError("cannot read " + file + ": pixels of type " + spec.format.c_str() +
            " (a slice holds 8, 16 or 32-bit integers, or floats)");
        }
        if (spec.nchannels != 1)
        {
          throw ImageStackError("cannot read " + file + ": " + std::to_string(spec.nchannels) +
            " channels (a slice of a volume holds one; save the slices as grey images)");
        }
        if (spec.depth > 1)
        {
          throw ImageStackError("cannot read " + file + ": a volume image, not a slice");
        }
        Type = *type;
      }
      else if (spec.width != first.width || spec.height != first.height || spec.nchannels != first.nchannels ||
        spec.format != first.format)
      {
        throw ImageStackError(slice + " is " + std::to_string(spec.width) + " x " + std::to_string(spec.height) + " " +
          spec.format.c_str() + " with " + std::to_string(spec.nchannels) + " channel(s); slice 0 is " +
          std::to_string(first.width) + " x " + std::to_string(first.height) + " " + first.format.c_str() + " with " +
          std::to_string(first.nchannels));
      }
      Slices.push_back({ file, page });
    }
    if (!pages && in->seek_subimage(1, 0))
    {
      throw ImageStackError(
        "cannot read " + file + ": it has several pages; a stack of multi-page files is not a volume");
    }
  }
  if (Slices.size() > size_t(1) << 30 || static_cast<long long>(first.width) * first.height > (1LL << 31))
  {
    throw ImageStackError("the stack " + source + " is too large");
  }
  Size = Dims(first.width, first.height, static_cast<int>(Slices.size()));
}

void ImageStackReader::readBox(const glm::ivec3& lo, const glm::ivec3& hi, void* out) const
{
  if (glm::any(glm::lessThan(lo, glm::ivec3(0))) || glm::any(glm::greaterThan(hi, Size)) ||
    glm::any(glm::greaterThanEqual(lo, hi)))
  {
    throw std::out_of_range("a box outside the image stack");
  }
  const size_t bytes = static_cast<size_t>(scalarTypeBytes(Type));
  const size_t row = bytes * static_cast<size_t>(Size.x);
  const size_t outRow = bytes * static_cast<size_t>(hi.x - lo.x);
  std::vector<unsigned char> slice(row * static_cast<size_t>(Size.y));
  unsigned char* to = static_cast<unsigned char*>(out);
  for (int z = lo.z; z < hi.z; ++z)
  {
    const Slice& at = Slices[static_cast<size_t>(z)];
    const std::string& file = at.file;
    auto in = OIIO::ImageInput::open(file);
    // Slices are read again at each use: one that changed since the stack was opened is an error.
    if (!in || !in->seek_subimage(at.page, 0) || in->spec().width != Size.x || in->spec().height != Size.y ||
      in->spec().nchannels != 1)
    {
      throw ImageStackError(
        "cannot read " + file + ": " + (in ? "it changed since the stack was opened" : oiioError(in)));
    }
    if (!in->read_image(at.page, 0, 0, 1, typeDescOf(Type), slice.data()))
    {
      throw ImageStackError("cannot read " + file + ": " + oiioError(in));
    }
    for (int y = lo.y; y < hi.y; ++y)
    {
      const unsigned char* from = slice.data() + row * static_cast<size_t>(Size.y - 1 - y) + bytes * size_t(lo.x);
      std::copy(from, from + outRow, to);
      to += outRow;
    }
  }
}

void writeImageStack(const std::string& pattern, const Dims& dims, ScalarType type, const void* values)
{
  const std::optional<Pattern> p = parsePattern(pattern);
  if (!p)
  {
    throw ImageStackError("cannot write " + pattern + ": a stack is named by a pattern such as slice_%04d.tif");
  }
  const size_t dot = p->after.rfind('.');
  const std::string ext = lower(dot == std::string::npos ? "" : p->after.substr(dot)); // ".tif" has no stem
  if (ext == ".png" ? type != ScalarType::UInt8 && type != ScalarType::UInt16 : ext != ".tif" && ext != ".tiff")
  {
    throw ImageStackError("cannot write " + pattern + ": " +
      (ext == ".png" ? std::string("PNG holds 8 or 16-bit unsigned values; use .tif for ") + scalarTypeName(type)
                     : "slices are written as .tif, .tiff or .png"));
  }
  const size_t row = size_t(scalarTypeBytes(type)) * size_t(dims.x);
  const auto* bytes = static_cast<const unsigned char*>(values);
  for (int z = 0; z < dims.z; ++z)
  {
    std::string number = std::to_string(z);
    if (static_cast<int>(number.size()) < p->width)
    {
      number.insert(0, size_t(p->width) - number.size(), '0');
    }
    const std::string file = p->before + number + p->after;
    const std::string partial = file + ".partial";
    auto out = OIIO::ImageOutput::create(file);
    if (!out)
    {
      throw ImageStackError("cannot write " + file + ": " + OIIO::geterror());
    }
    const OIIO::ImageSpec spec(dims.x, dims.y, 1, typeDescOf(type));
    // Top row first: the last row of the volume's slice, walked backwards.
    const unsigned char* last = bytes + row * size_t(dims.y) * size_t(z) + row * size_t(dims.y - 1);
    const bool written = out->open(partial, spec) &&
      out->write_image(typeDescOf(type), last, OIIO::AutoStride, -static_cast<OIIO::stride_t>(row)) && out->close();
    std::error_code ec;
    if (written)
    {
      fs::rename(partial, file, ec);
    }
    if (!written || ec)
    {
      const std::string why = written ? ec.message() : out->geterror();
      fs::remove(partial, ec);
      throw ImageStackError("cannot write " + file + ": " + why);
    }
  }
}

} // namespace svx::imageio
