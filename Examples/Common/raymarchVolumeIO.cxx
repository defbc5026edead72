#include "raymarchVolumeIO.h"

#include "raymarchCommandLine.h" // DescribeBytes, EndsWith, Lower, Trim
#include "raymarchNiftiHeader.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkDICOMImageReader.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkExecutive.h>
#include <vtkImageReader2.h>
#include <vtkInformation.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkXMLImageDataReader.h>

#include <unistd.h> // sysconf

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <new>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace
{

/** Keeps the first error a VTK object reports, instead of letting VTK print it. */
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  vtkTypeMacro(ErrorCollector, vtkCommand);

  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    std::string& first = event == vtkCommand::WarningEvent ? this->Warning : this->Message;
    if (first.empty() && callData)
    {
      first = Clean(static_cast<const char*>(callData));
    }
  }

  /**
   * VTK's error text is "ERROR: In file.cxx, line N\nvtkClass (0x...): message\n\n": keep
   * the message only, on one line.
   */
  static std::string Clean(const std::string& text)
  {
    std::string line;
    std::string last;
    std::istringstream lines(text);
    while (std::getline(lines, line))
    {
      if (line.find_first_not_of(" \t\r") != std::string::npos && !IsLocationLine(line))
      {
        last = last.empty() ? line : last + " " + line;
      }
    }
    if (last.rfind("vtk", 0) == 0)
    {
      const auto colon = last.find("): ");
      if (colon != std::string::npos)
      {
        last = last.substr(colon + 3);
      }
    }
    while (!last.empty() && std::isspace(static_cast<unsigned char>(last.back())))
    {
      last.pop_back();
    }
    return last.empty() ? std::string("unknown error") : last;
  }

  /** "ERROR: In file.cxx, line N" and its warning and generic variants. */
  static bool IsLocationLine(const std::string& line)
  {
    for (const char* prefix :
      { "ERROR: In ", "Warning: In ", "Generic Warning: In ", "Generic Error: In " })
    {
      if (line.rfind(prefix, 0) == 0)
      {
        return true;
      }
    }
    return false;
  }

  std::string Message; // the first error
  std::string Warning; // the first warning
};

/**
 * A reader whose errors and warnings are collected while it runs, instead of printed: its
 * own, its executive's, and the warnings some readers (vtkImageReader, under vtkNrrdReader)
 * send to VTK's output window without naming themselves.
 */
class WatchedReader
{
public:
  /** @p dicom: its warnings are ignored (it warns about every file of a folder that is not
   * DICOM), its errors say that no series could be read. */
  WatchedReader(vtkAlgorithm* reader, bool dicom)
    : Dicom(dicom)
  {
    reader->AddObserver(vtkCommand::ErrorEvent, this->ReaderErrors);
    reader->AddObserver(vtkCommand::WarningEvent, this->ReaderErrors);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->PipelineErrors);
  }

  /** Runs @p step (UpdateInformation, Update); returns its first problem, or "". */
  template<typename Step>
  std::string Run(Step step)
  {
    vtkOutputWindow* outputWindow = vtkOutputWindow::GetInstance();
    const unsigned long tag =
      outputWindow->AddObserver(vtkCommand::WarningEvent, this->GeneralWarnings);
    try
    {
      step();
    }
    catch (...)
    {
      outputWindow->RemoveObserver(tag);
      throw;
    }
    outputWindow->RemoveObserver(tag);
    if (!this->ReaderErrors->Message.empty())
    {
      return this->Dicom ? "no readable DICOM series (" + this->ReaderErrors->Message + ")"
                         : this->ReaderErrors->Message;
    }
    // The file readers warn when the data is short ("File operation failed"): an error here.
    const std::string& warning = this->ReaderErrors->Warning.empty()
      ? this->GeneralWarnings->Warning
      : this->ReaderErrors->Warning;
    if (!this->Dicom && !warning.empty())
    {
      return warning;
    }
    if (!this->PipelineErrors->Message.empty())
    {
      return "the reader failed (" + this->PipelineErrors->Message + ")";
    }
    return std::string();
  }

private:
  bool Dicom;
  vtkNew<ErrorCollector> ReaderErrors;
  vtkNew<ErrorCollector> PipelineErrors;
  vtkNew<ErrorCollector> GeneralWarnings;
};

enum class Format
{
  Unknown,
  Nifti,
  Meta,
  XmlImage,
  Nrrd,
  DicomFile,
  DicomFolder
};

Format FormatOf(const std::string& path, bool isDirectory)
{
  if (isDirectory)
  {
    return Format::DicomFolder;
  }
  const std::string name = Lower(fs::path(path).filename().string());
  if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    return Format::Nifti;
  }
  if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
  {
    return Format::Meta;
  }
  if (EndsWith(name, ".vti"))
  {
    return Format::XmlImage;
  }
  if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    return Format::Nrrd;
  }
  if (EndsWith(name, ".dcm"))
  {
    return Format::DicomFile;
  }
  return Format::Unknown;
}

const char* FormatName(Format format)
{
  switch (format)
  {
    case Format::Nifti:
      return "NIfTI";
    case Format::Meta:
      return "MetaImage";
    case Format::XmlImage:
      return "VTK XML image (.vti)";
    case Format::Nrrd:
      return "NRRD";
    case Format::DicomFile:
      return "DICOM";
    case Format::DicomFolder:
      return "DICOM series";
    default:
      return "unknown";
  }
}

vtkSmartPointer<vtkAlgorithm> MakeReader(Format format, const std::string& path)
{
  switch (format)
  {
    case Format::Nifti:
    {
      auto reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
      reader->SetFileName(path.c_str());
      return reader;
    }
    case Format::Meta:
    {
      auto reader = vtkSmartPointer<vtkMetaImageReader>::New();
      reader->SetFileName(path.c_str());
      return reader;
    }
    case Format::XmlImage:
    {
      auto reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
      reader->SetFileName(path.c_str());
      return reader;
    }
    case Format::Nrrd:
    {
      auto reader = vtkSmartPointer<vtkNrrdReader>::New();
      reader->SetFileName(path.c_str());
      return reader;
    }
    case Format::DicomFile:
    {
      auto reader = vtkSmartPointer<vtkDICOMImageReader>::New();
      reader->SetFileName(path.c_str());
      return reader;
    }
    case Format::DicomFolder:
    {
      auto reader = vtkSmartPointer<vtkDICOMImageReader>::New();
      reader->SetDirectoryName(path.c_str());
      return reader;
    }
    default:
      return nullptr;
  }
}

/**
 * For an uncompressed MetaImage whose data is one raw file (ElementDataFile = name) or
 * follows the header (LOCAL): an error message when that data holds fewer than
 * @p expectedBytes bytes, else an empty string. Other layouts (compressed, LIST, patterns)
 * are not checked.
 */
std::string CheckMetaImageDataSize(const std::string& headerPath, unsigned long long expectedBytes)
{
  std::ifstream header(headerPath, std::ios::binary);
  std::string line;
  long long headerSize = 0;
  bool compressed = false;
  std::string dataFile;
  std::streamoff dataStart = -1;
  while (std::getline(header, line))
  {
    const auto eq = line.find('=');
    if (eq == std::string::npos)
    {
      continue;
    }
    const std::string key = Lower(Trim(line.substr(0, eq)));
    const std::string value = Trim(line.substr(eq + 1));
    if (key == "compresseddata")
    {
      compressed = Lower(value) == "true";
    }
    else if (key == "headersize")
    {
      headerSize = std::atoll(value.c_str());
    }
    else if (key == "elementdatafile")
    {
      dataFile = value;
      dataStart = header.tellg();
      break; // the data (or nothing) follows
    }
  }
  if (compressed || dataFile.empty() || headerSize < 0)
  {
    return std::string();
  }

  std::error_code ec;
  unsigned long long available = 0;
  std::string name;
  if (Lower(dataFile) == "local")
  {
    const auto size = fs::file_size(headerPath, ec);
    if (ec || dataStart < 0)
    {
      return std::string();
    }
    const auto start = static_cast<unsigned long long>(headerSize > 0 ? headerSize : dataStart);
    available = size > start ? size - start : 0;
    name = headerPath;
  }
  else
  {
    if (Lower(dataFile).rfind("list", 0) == 0 || dataFile.find('%') != std::string::npos ||
      dataFile.find(' ') != std::string::npos)
    {
      return std::string();
    }
    fs::path data(dataFile);
    if (data.is_relative())
    {
      data = fs::path(headerPath).parent_path() / data;
    }
    const auto size = fs::file_size(data, ec);
    if (ec)
    {
      return std::string();
    }
    const auto skip = static_cast<unsigned long long>(headerSize);
    available = size > skip ? size - skip : 0;
    name = data.string();
  }
  if (available >= expectedBytes)
  {
    return std::string();
  }
  return "the data in '" + name + "' is short: " + std::to_string(available) + " bytes, " +
    std::to_string(expectedBytes) + " expected";
}

vtkSmartPointer<vtkImageData> Fail(std::string& error, const std::string& message)
{
  error = message;
  return nullptr;
}

/**
 * What a reader's header asks for, from its output information (vtkAlgorithm::
 * UpdateInformation reads the header only): the voxels, their scalar type and components.
 */
struct VolumeRequest
{
  long long Dims[3] = { 0, 0, 0 };
  int ScalarType = -1; // -1: the reader does not say before reading (counted as 1 byte)
  int Components = 1;

  double Voxels() const
  {
    return static_cast<double>(this->Dims[0]) * static_cast<double>(this->Dims[1]) *
      static_cast<double>(this->Dims[2]);
  }

  double Bytes() const
  {
    const int size = this->ScalarType < 0 ? 1 : vtkAbstractArray::GetDataTypeSize(this->ScalarType);
    return this->Voxels() * this->Components * size;
  }

  /** "30000 x 30000 x 30000 voxels of short (2 bytes, 1 component) = N bytes (49.1 TiB)". */
  std::string Describe() const;
};

VolumeRequest RequestOf(vtkAlgorithm* reader)
{
  VolumeRequest request;
  vtkInformation* info = reader->GetOutputInformation(0);
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return request;
  }
  int extent[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  for (int i = 0; i < 3; ++i)
  {
    request.Dims[i] = std::max(0LL, static_cast<long long>(extent[2 * i + 1]) - extent[2 * i] + 1);
  }
  vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
    info, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  if (scalars && scalars->Has(vtkDataObject::FIELD_ARRAY_TYPE()))
  {
    request.ScalarType = scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE());
    if (scalars->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()))
    {
      request.Components = std::max(1, scalars->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()));
    }
  }
  return request;
}

std::string VolumeRequest::Describe() const
{
  std::ostringstream os;
  os << this->Dims[0] << " x " << this->Dims[1] << " x " << this->Dims[2] << " voxels of ";
  if (this->ScalarType < 0)
  {
    os << "at least 1 byte";
  }
  else
  {
    os << vtkImageScalarTypeNameMacro(this->ScalarType) << " ("
       << vtkAbstractArray::GetDataTypeSize(this->ScalarType) << " bytes, " << this->Components
       << (this->Components == 1 ? " component)" : " components)");
  }
  os << " = " << DescribeBytes(this->Bytes());
  return os.str();
}

/** The machine's physical memory in bytes (0 when unknown). */
double PhysicalMemoryBytes()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * pageSize : 0.0;
}

/**
 * An error message when the image the header asks for cannot be held in memory: more bytes
 * than the machine has (its physical memory), or more voxels than a vtkIdType counts.
 */
std::string CheckFitsInMemory(const VolumeRequest& request)
{
  const double memory = PhysicalMemoryBytes();
  const double maxIds = static_cast<double>(std::numeric_limits<vtkIdType>::max());
  if (request.Voxels() * request.Components > maxIds)
  {
    return "the header asks for " + request.Describe() + ", more values than VTK can index";
  }
  if (memory > 0.0 && request.Bytes() > memory)
  {
    return "the header asks for " + request.Describe() +
      ", more than this machine's memory: " + DescribeBytes(memory);
  }
  return std::string();
}

} // namespace

const char* ReadVolumeSupportedFormats()
{
  return ".nii, .nii.gz, .mha, .mhd, .vti, .nrrd, .nhdr, .dcm, or a DICOM folder";
}

std::string CheckRenderableExtent(vtkImageData* image)
{
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (dims[0] >= MinRenderablePoints && dims[1] >= MinRenderablePoints &&
    dims[2] >= MinRenderablePoints)
  {
    return std::string();
  }
  return "the volume is " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
    std::to_string(dims[2]) + " points: rendering needs at least " +
    std::to_string(MinRenderablePoints) +
    " along each axis (a single point or slice has no extent for a ray to march through; "
    "vtkGPUVolumeRayCastMapper draws nothing for it either)";
}

namespace
{

/** A reader for a path that passed every pre-read check, its header read. */
struct CheckedReader
{
  Format Kind = Format::Unknown;
  vtkSmartPointer<vtkAlgorithm> Reader;
  std::unique_ptr<WatchedReader> Watched;
  VolumeRequest Request;
};

/**
 * Every check before the voxels are read (the path, a NIfTI header's fields, the reader's
 * CanReadFile and header, the size asked for against memory, a MetaImage's raw data size):
 * "" and @p checked ready to read, or the one-line message naming the path.
 */
std::string CheckBeforeReading(const std::string& path, CheckedReader& checked)
{
  const std::string where = "cannot read volume '" + path + "': ";
  if (path.empty())
  {
    return "cannot read volume: empty path";
  }

  // 1. The path: exists, readable, a known form.
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
  {
    return where + "no such file or folder";
  }
  const bool isDirectory = fs::is_directory(status);
  if (!isDirectory && !fs::is_regular_file(status))
  {
    return where + "not a regular file or a folder";
  }
  const Format format = FormatOf(path, isDirectory);
  if (format == Format::Unknown)
  {
    return where + "unknown file extension (accepted: " + ReadVolumeSupportedFormats() + ")";
  }
  if (isDirectory)
  {
    bool anyFile = false;
    for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
    {
      if (it->is_regular_file(ec))
      {
        anyFile = true;
        break;
      }
    }
    if (ec)
    {
      return where + "cannot list the folder (" + ec.message() + ")";
    }
    if (!anyFile)
    {
      return where + "the folder holds no file (a DICOM series was expected)";
    }
  }
  else
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe || probe.peek() == std::ifstream::traits_type::eof())
    {
      return where + (probe ? "the file is empty" : "the file is not readable");
    }
  }

  // 2. Headers that VTK's readers trust blindly, checked before they read them.
  if (format == Format::Nifti)
  {
    const std::string badHeader = CheckNiftiHeader(path);
    if (!badHeader.empty())
    {
      return where + badHeader;
    }
  }

  // 3. The reader, with its errors caught: its header, and whether what it asks for fits.
  checked.Kind = format;
  checked.Reader = MakeReader(format, path);
  const bool dicom = format == Format::DicomFile || format == Format::DicomFolder;
  checked.Watched = std::make_unique<WatchedReader>(checked.Reader, dicom);
  auto* imageReader = vtkImageReader2::SafeDownCast(checked.Reader);
  if (imageReader && !isDirectory && !imageReader->CanReadFile(path.c_str()))
  {
    return where + "not a valid " + FormatName(format) + " file";
  }
  std::string failure = checked.Watched->Run([&] { checked.Reader->UpdateInformation(); });
  checked.Request = RequestOf(checked.Reader);
  if (failure.empty())
  {
    failure = CheckFitsInMemory(checked.Request);
  }
  if (failure.empty() && format == Format::Meta)
  {
    // MetaIO only prints (and reads zeros) when the raw data is short: check its size.
    failure =
      CheckMetaImageDataSize(path, static_cast<unsigned long long>(checked.Request.Bytes()));
  }
  return failure.empty() ? failure : where + failure;
}

} // namespace

std::string CheckVolumeBeforeReading(const std::string& path)
{
  CheckedReader checked;
  return CheckBeforeReading(path, checked);
}

vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path, std::string& error)
{
  error.clear();
  CheckedReader checked;
  const std::string badFile = CheckBeforeReading(path, checked);
  if (!badFile.empty())
  {
    return Fail(error, badFile);
  }

  // 4. The voxels.
  const std::string where = "cannot read volume '" + path + "': ";
  const Format format = checked.Kind;
  vtkAlgorithm* reader = checked.Reader;
  WatchedReader& watched = *checked.Watched;
  const VolumeRequest& request = checked.Request;
  std::string failure;
  try
  {
    failure = watched.Run([&] { reader->Update(); });
  }
  catch (const std::bad_alloc&)
  {
    failure = "out of memory while reading " + request.Describe();
  }
  if (failure.empty() && reader->GetErrorCode() != 0)
  {
    failure = std::string("the ") + FormatName(format) + " reader failed";
  }
  if (!failure.empty())
  {
    return Fail(error, where + failure);
  }

  // 5. The output: a non-empty image with one scalar component per point.
  vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!output || output->GetNumberOfPoints() <= 0)
  {
    return Fail(error, where + "the " + FormatName(format) + " reader produced no voxels");
  }
  vtkPointData* pointData = output->GetPointData();
  vtkDataArray* scalars = pointData->GetScalars();
  if (!scalars && pointData->GetNumberOfArrays() == 1 && pointData->GetArray(0))
  {
    // A .vti with one unnamed-as-scalars point array: use it.
    pointData->SetActiveScalars(pointData->GetArray(0)->GetName());
    scalars = pointData->GetScalars();
  }
  if (!scalars)
  {
    return Fail(error, where + "no point scalars in the image");
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    return Fail(error,
      where + "the scalars have " + std::to_string(scalars->GetNumberOfComponents()) +
        " components, exactly 1 is needed");
  }
  if (scalars->GetNumberOfTuples() != output->GetNumberOfPoints())
  {
    return Fail(error, where + "the scalars do not cover every voxel");
  }

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(output);
  return image;
}
