#include "VolumeFiles.h"

#include "GeneratedVolumeSource.h"

#include "Commands.h"
#include "StreamingMetaImageReader.h"

#include "svx/InputFile.h"
#include "svx/imageio/ImageStack.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkImageReader2.h"
#include "vtkLogger.h"
#include "vtkMetaImageReader.h"
#include "vtkMetaImageWriter.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkSplitVoxelImageStackReader.h"
#include "vtkSplitVoxelScalarTypes.h"
#include "vtkSplitVoxelVDBReader.h"
#include "vtkStructuredPoints.h"
#include "vtkStructuredPointsReader.h"
#include "vtkTrivialProducer.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <filesystem>
#include <iostream>

namespace svxtool
{

namespace
{
/// Keeps the first line of VTK's error reports for throwIfVtkFailed; warnings go to stderr.
class CollectingOutputWindow : public vtkOutputWindow
{
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override
  {
    if (this->Errors.empty())
    {
      this->Errors = messageOf(text);
    }
  }
  void DisplayWarningText(const char* text) override
  {
    const std::string message = messageOf(text);
    // VTK's legacy reader reports data it could not read (fewer values than declared, a file
    // that ends early) as warnings, then goes on with zeros: here that is an error.
    if (message.find("Error reading") != std::string::npos || message.find("ends prematurely") != std::string::npos)
    {
      this->DisplayErrorText(text);
      return;
    }
    std::cerr << "svx: warning: " << message << "\n";
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayText(const char* text) override { std::cerr << text; }

  std::string Errors;

private:
  /// VTK's report is "ERROR: In file, line N\nclass (address): message": keep the message.
  static std::string messageOf(const char* text)
  {
    std::string s = text ? text : "";
    const size_t header = s.find("): ");
    if (header != std::string::npos)
    {
      s = s.substr(header + 3);
    }
    else if (s.rfind("Generic", 0) == 0 && s.find('\n') != std::string::npos)
    {
      s = s.substr(s.find('\n') + 1); // "Generic Warning: In file, line N\nmessage"
    }
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    {
      s.pop_back();
    }
    return s;
  }
};
vtkStandardNewMacro(CollectingOutputWindow);

CollectingOutputWindow* window = nullptr;

std::string lowerExtension(const std::string& path)
{
  std::string name = std::filesystem::path(path).filename().string();
  for (char& c : name)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  const auto endsWith = [&](const std::string& suffix)
  { return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0; };
  for (const char* e : { ".nii.gz", ".vdb", ".vti", ".mha", ".mhd", ".nii", ".nrrd", ".nhdr", ".vtk" })
  {
    if (endsWith(e))
    {
      return e;
    }
  }
  return std::filesystem::path(name).extension().string();
}

vtkSmartPointer<vtkAlgorithm> prepared(vtkAlgorithm* reader, const std::string& path)
{
  reader->UpdateInformation();
  throwIfVtkFailed("cannot read " + path);
  return vtkSmartPointer<vtkAlgorithm>(reader);
}
} // namespace

void captureVtkMessages()
{
  if (!window)
  {
    window = CollectingOutputWindow::New();
    vtkOutputWindow::SetInstance(window);
    // VTK also logs each error to stderr through loguru; the window above reports them instead.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
}

void throwIfVtkFailed(const std::string& what)
{
  if (window && !window->Errors.empty())
  {
    const std::string message = window->Errors;
    window->Errors.clear();
    // Readers of the core already name the file ("cannot read F: why").
    throw CommandError{ message.rfind(what, 0) == 0 ? message : what + ": " + message };
  }
}

const char* volumeExtensions()
{
  return ".vti, .mha, .mhd, .nii, .nii.gz, .nrrd, .nhdr, .vtk, .vdb, or a stack of .tif/.png slices (a folder, or a "
         "pattern such as slice_%04d.tif)";
}

vtkSmartPointer<vtkAlgorithm> openVolume(const std::string& path, const std::string& grid)
{
  std::string generated;
  svx::Dims dims(1);
  if (parseGeneratedName(path, generated, dims))
  {
    vtkNew<GeneratedVolumeSource> source;
    source->SetVolume(generated, dims, 3.0);
    return vtkSmartPointer<vtkAlgorithm>(source.Get());
  }
  const std::string ext = lowerExtension(path);
  if (!grid.empty() && ext != ".vdb")
  {
    throw CommandError{ "--grid names a grid of a .vdb file; " + path + " is not one" };
  }
  if (svx::imageio::isImageStack(path))
  {
    vtkNew<vtkSplitVoxelImageStackReader> reader;
    reader->SetFileName(path.c_str());
    return prepared(reader, path);
  }
  if (const std::string problem = svx::inputFileProblem(path); !problem.empty())
  {
    throw CommandError{ "cannot read " + path + ": " + problem };
  }
  if (ext == ".vdb")
  {
    vtkNew<vtkSplitVoxelVDBReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetGridName(grid.c_str());
    return prepared(reader, path);
  }
  if (ext == ".vti")
  {
    vtkNew<vtkXMLImageDataReader> reader;
    if (!reader->CanReadFile(path.c_str()))
    {
      throw CommandError{ "cannot read " + path + ": not a VTK XML image file" };
    }
    reader->SetFileName(path.c_str());
    return prepared(reader, path);
  }
  if (ext == ".vtk")
  {
    try
    {
      svx::readVolumeHeader(path, svx::VolumeFormat::LegacyVtk);
    }
    catch (const svx::VolumeHeaderError& e)
    {
      throw CommandError{ "cannot read " + std::string(e.what()) };
    }
    // The legacy reader reads the whole file whatever is asked (and, asked again, can change
    // its scalar type: text COLOR_SCALARS come as floats first), and finds out only then that
    // text holds fewer values than declared: read it once, now, and hand on the image.
    vtkNew<vtkStructuredPointsReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    throwIfVtkFailed("cannot read " + path);
    vtkNew<vtkImageData> image;
    image->ShallowCopy(reader->GetOutput());
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(image);
    return prepared(producer, path);
  }
  vtkSmartPointer<vtkImageReader2> reader;
  const bool metaImage = ext == ".mha" || ext == ".mhd";
  const bool nrrd = ext == ".nrrd" || ext == ".nhdr";
  svx::VolumeHeader header;
  if (metaImage || nrrd)
  {
    // Checked before any VTK reader trusts it (sizes against the data present, types).
    try
    {
      header = svx::readVolumeHeader(path, nrrd ? svx::VolumeFormat::Nrrd : svx::VolumeFormat::MetaImage);
    }
    catch (const svx::VolumeHeaderError& e)
    {
      throw CommandError{ "cannot read " + std::string(e.what()) };
    }
  }
  if (metaImage)
  {
    // Uncompressed MetaImage streams through vtkImageReader; the rest is read whole.
    if (header.streamable)
    {
      return prepared(streamingMetaImageReader(header), path);
    }
    reader = vtkSmartPointer<vtkMetaImageReader>::New();
  }
  else if (ext == ".nii" || ext == ".nii.gz")
  {
    reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
  }
  else if (nrrd)
  {
    reader = vtkSmartPointer<vtkNrrdReader>::New();
  }
  else
  {
    throw CommandError{ "cannot read " + path + ": unknown volume extension (expected " +
      std::string(volumeExtensions()) + ")" };
  }
  if (!reader->CanReadFile(path.c_str()))
  {
    throw CommandError{ "cannot read " + path + ": not a valid " + ext + " file" };
  }
  reader->SetFileName(path.c_str());
  return prepared(reader, path);
}

vtkSmartPointer<vtkImageData> readVolume(const std::string& path, const std::string& grid)
{
  const vtkSmartPointer<vtkAlgorithm> reader = openVolume(path, grid);
  reader->Update();
  throwIfVtkFailed("cannot read " + path);
  vtkImageData* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!image || image->GetNumberOfPoints() == 0)
  {
    throw CommandError{ "cannot read " + path + ": no image data in the file" };
  }
  if (!image->GetPointData()->GetScalars())
  {
    throw CommandError{ "cannot read " + path + ": the image has no point scalars" };
  }
  vtkNew<vtkImageData> copy;
  copy->ShallowCopy(image);
  return vtkSmartPointer<vtkImageData>(copy.GetPointer());
}

std::string describeFile(const std::string& path)
{
  std::string generated;
  svx::Dims dims(1);
  if (parseGeneratedName(path, generated, dims))
  {
    return path; // made the same every time
  }
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(path, ec);
  if (svx::imageio::isImageStack(path))
  {
    // A stack: its slices' count, their bytes and the latest change among them.
    uintmax_t bytes = 0;
    std::filesystem::file_time_type latest{};
    std::vector<std::string> files;
    try
    {
      files = svx::imageio::imageStackFiles(path);
    }
    catch (const svx::imageio::ImageStackError&)
    {
    }
    for (const std::string& file : files)
    {
      bytes += std::filesystem::file_size(file, ec);
      latest = std::max(latest, std::filesystem::last_write_time(file, ec));
    }
    return absolute.string() + " (" + std::to_string(files.size()) + " slices, " + std::to_string(bytes) +
      " bytes, modified " + std::to_string(latest.time_since_epoch().count()) + ")";
  }
  const auto size = std::filesystem::file_size(path, ec);
  const auto time = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
  return absolute.string() + " (" + std::to_string(size) + " bytes, modified " + std::to_string(time) + ")";
}

void writeVolume(const std::string& path, vtkImageData* image)
{
  const std::string ext = lowerExtension(path);
  if (ext == ".vti")
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(image);
    // Inline binary rather than appended: this platform's VTK cannot read appended data back
    // (see ExpatReparseFix.cpp), and other programs on it may not have the fix.
    writer->SetDataModeToBinary();
    writer->SetCompressorTypeToZLib();
    writer->Write();
  }
  else if (ext == ".mha" || ext == ".mhd")
  {
    // .mha: one compressed file; .mhd: a header beside an uncompressed .raw, which svx streams.
    vtkNew<vtkMetaImageWriter> writer;
    writer->SetFileName(path.c_str());
    const std::string raw = std::filesystem::path(path).replace_extension(".raw").string();
    if (ext == ".mhd")
    {
      writer->SetRAWFileName(raw.c_str());
    }
    writer->SetInputData(image);
    writer->SetCompression(ext == ".mha");
    writer->Write();
  }
  else if (ext == ".nii" || ext == ".nii.gz")
  {
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(image);
    writer->Write();
  }
  else if (svx::imageio::isImageStack(path))
  {
    vtkDataArray* values = image->GetPointData()->GetScalars();
    int dims[3];
    image->GetDimensions(dims);
    const auto write = [&](auto t)
    {
      svx::imageio::writeImageStack(
        path, svx::Dims(dims[0], dims[1], dims[2]), svx::scalarTypeOf<decltype(t)>(), values->GetVoidPointer(0));
    };
    try
    {
      if (!values || values->GetNumberOfComponents() != 1 ||
        !vtkSplitVoxelScalarTypes::Dispatch(values->GetDataType(), write))
      {
        throw CommandError{ "cannot write " + path + ": slices hold one component of an integer or float type" };
      }
    }
    catch (const svx::imageio::ImageStackError& e)
    {
      throw CommandError{ e.what() };
    }
  }
  else
  {
    throw CommandError{ "cannot write " + path +
      ": unknown extension (expected .vti, .mha, .mhd, .nii, .nii.gz, or a stack pattern such as slice_%04d.tif)" };
  }
  throwIfVtkFailed("cannot write " + path);
}

} // namespace svxtool
