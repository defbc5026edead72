#include "raymarchNiftiHeader.h"

#include "raymarchCommandLine.h" // DescribeBytes

#include <vtk_zlib.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace
{

// Sizes and offsets from the NIfTI-1 and NIfTI-2 standards (nifti1.h, nifti2.h).
constexpr int Nifti1HeaderSize = 348; // also Analyze 7.5's
constexpr int Nifti2HeaderSize = 540;
// A single file ("n+1", "n+2") holds the header, a 4-byte extension flag, then the data.
constexpr double Nifti1FirstDataByte = 352.0;
constexpr double Nifti2FirstDataByte = 544.0;

/** A NIfTI datatype code, its name and its bits per voxel (bitpix). */
struct NiftiType
{
  int Code;
  const char* Name;
  int Bits;
};

// The datatypes vtkNIFTIImageReader (VTK 9.1) maps to a VTK scalar type; any other code makes
// it read past the end of its table.
const NiftiType KnownTypes[] = {
  { 2, "uint8", 8 },
  { 4, "int16", 16 },
  { 8, "int32", 32 },
  { 16, "float32", 32 },
  { 32, "complex64", 64 },
  { 64, "float64", 64 },
  { 128, "rgb24", 24 },
  { 256, "int8", 8 },
  { 512, "uint16", 16 },
  { 768, "uint32", 32 },
  { 1024, "int64", 64 },
  { 1280, "uint64", 64 },
  { 1792, "complex128", 128 },
  { 2304, "rgba32", 32 },
};

const NiftiType* FindType(int code)
{
  for (const NiftiType& type : KnownTypes)
  {
    if (type.Code == code)
    {
      return &type;
    }
  }
  return nullptr;
}

std::string KnownTypeList()
{
  std::string list;
  for (const NiftiType& type : KnownTypes)
  {
    list += (list.empty() ? "" : ", ") + std::to_string(type.Code) + " " + type.Name;
  }
  return list;
}

/** The header's bytes, read in the file's byte order. */
class HeaderBytes
{
public:
  HeaderBytes(const unsigned char* bytes, bool swap)
    : Bytes(bytes)
    , Swap(swap)
  {
  }

  template<typename T>
  T At(size_t offset) const
  {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, this->Bytes + offset, sizeof(T));
    if (this->Swap)
    {
      std::reverse(raw, raw + sizeof(T));
    }
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

private:
  const unsigned char* Bytes;
  bool Swap;
};

/** The fields that are checked, NIfTI-1's widened to NIfTI-2's types. */
struct NiftiFields
{
  int Version = 0; // 0: Analyze 7.5 (no magic), 1 or 2
  bool SingleFile = false;
  int Datatype = 0;
  int Bitpix = 0;
  long long Dim[8] = {};
  double PixDim[8] = {};
  double VoxOffset = 0.0;
};

/** The first bytes of the file (at most @p size), through zlib: plain or gzip. */
std::string ReadFirstBytes(const std::string& path,
  unsigned char* bytes,
  int size,
  int& read,
  bool& compressed)
{
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file)
  {
    return "cannot open the file";
  }
  read = gzread(file, bytes, static_cast<unsigned>(size));
  compressed = gzdirect(file) == 0;
  int status = Z_OK;
  std::string message = gzerror(file, &status);
  if (message.rfind(path + ": ", 0) == 0) // zlib names the file first
  {
    message = message.substr(path.size() + 2);
  }
  std::string problem;
  if (read < 0 || (status != Z_OK && status != Z_STREAM_END))
  {
    problem = std::string(compressed ? "the gzip stream is damaged (zlib: " : "read error (") +
      (message.empty() ? "unknown error" : message) + ")";
    read = std::max(read, 0);
  }
  gzclose(file);
  return problem;
}

/** Version and byte order from magic and sizeof_hdr; an error message or "". */
std::string ReadVersion(const unsigned char* bytes, int read, NiftiFields& fields, bool& swap)
{
  if (read < 4)
  {
    return "the header is cut short: " + std::to_string(read) + " bytes";
  }
  // NIfTI-2 keeps its magic at byte 4, NIfTI-1 at byte 344 (VTK looks in this order).
  const unsigned char* magic2 = bytes + 4;
  const bool looks2 = read >= 12 && magic2[0] == 'n' && (magic2[1] == '+' || magic2[1] == 'i') &&
    magic2[2] >= '2' && magic2[2] <= '9' && magic2[3] == '\0';
  const unsigned char* magic1 = bytes + 344;
  const bool looks1 = read >= Nifti1HeaderSize && magic1[0] == 'n' &&
    (magic1[1] == '+' || magic1[1] == 'i') && magic1[2] == '1' && magic1[3] == '\0';
  if (looks2)
  {
    if (magic2[2] != '2')
    {
      return std::string("magic = \"n") + static_cast<char>(magic2[1]) +
        static_cast<char>(magic2[2]) + "\": NIfTI-" + static_cast<char>(magic2[2]) +
        " does not exist (1 and 2 do)";
    }
    if (std::memcmp(magic2 + 4, "\r\n\032\n", 4) != 0)
    {
      return "the NIfTI-2 magic is damaged (bytes 8..11 are not \\r\\n\\032\\n: was the file "
             "converted as text?)";
    }
    fields.Version = 2;
    fields.SingleFile = magic2[1] == '+';
  }
  else if (looks1)
  {
    fields.Version = 1;
    fields.SingleFile = magic1[1] == '+';
  }
  const int expected = fields.Version == 2 ? Nifti2HeaderSize : Nifti1HeaderSize;

  std::int32_t sizeofHdr = 0;
  std::memcpy(&sizeofHdr, bytes, 4);
  const std::int32_t swapped = HeaderBytes(bytes, true).At<std::int32_t>(0);
  if (sizeofHdr != expected && swapped != expected)
  {
    std::ostringstream os;
    os << "sizeof_hdr = " << sizeofHdr << " (in either byte order not " << expected
       << (fields.Version == 0 ? ": no NIfTI magic, and not an Analyze 7.5 header" : "") << ")";
    return os.str();
  }
  swap = sizeofHdr != expected;
  if (read < expected)
  {
    return "the header is cut short: " + std::to_string(read) + " of " + std::to_string(expected) +
      " bytes";
  }
  return std::string();
}

void ReadFields(const unsigned char* bytes, bool swap, NiftiFields& fields)
{
  const HeaderBytes header(bytes, swap);
  if (fields.Version == 2)
  {
    fields.Datatype = header.At<std::int16_t>(12);
    fields.Bitpix = header.At<std::int16_t>(14);
    for (int i = 0; i < 8; ++i)
    {
      fields.Dim[i] = header.At<std::int64_t>(16 + 8 * i);
      fields.PixDim[i] = header.At<double>(104 + 8 * i);
    }
    fields.VoxOffset = static_cast<double>(header.At<std::int64_t>(168));
  }
  else
  {
    fields.Datatype = header.At<std::int16_t>(70);
    fields.Bitpix = header.At<std::int16_t>(72);
    for (int i = 0; i < 8; ++i)
    {
      fields.Dim[i] = header.At<std::int16_t>(40 + 2 * i);
      fields.PixDim[i] = header.At<float>(76 + 4 * i);
    }
    fields.VoxOffset = header.At<float>(108);
  }
}

std::string CheckTypeAndDims(const NiftiFields& fields)
{
  const NiftiType* type = FindType(fields.Datatype);
  if (!type)
  {
    return "datatype = " + std::to_string(fields.Datatype) +
      " is not a data type VTK's NIfTI reader knows (" + KnownTypeList() + ")";
  }
  if (fields.Bitpix != type->Bits)
  {
    return "bitpix = " + std::to_string(fields.Bitpix) + " does not match datatype " +
      std::to_string(type->Code) + " (" + type->Name + ": bitpix " + std::to_string(type->Bits) +
      ")";
  }
  const long long ndim = fields.Dim[0];
  if (ndim < 1 || ndim > 7)
  {
    return "dim[0] = " + std::to_string(ndim) + ": the number of dimensions must be 1..7";
  }
  for (int i = 1; i <= ndim; ++i)
  {
    if (fields.Dim[i] < 1 || fields.Dim[i] > INT_MAX)
    {
      return "dim[" + std::to_string(i) + "] = " + std::to_string(fields.Dim[i]) +
        ": each of dim[1..dim[0]] must be 1.." + std::to_string(INT_MAX);
    }
  }
  for (int i = 1; i <= 3; ++i)
  {
    if (!std::isfinite(fields.PixDim[i]))
    {
      std::ostringstream os;
      os << "pixdim[" << i << "] = " << fields.PixDim[i] << ": the voxel spacing must be finite";
      return os.str();
    }
  }
  return std::string();
}

/** Bytes of the first volume the header describes: dim[1..3], times dim[5] (components). */
double VoxelBytes(const NiftiFields& fields)
{
  double count = 1.0;
  for (int i = 1; i <= 3; ++i)
  {
    count *= i <= fields.Dim[0] ? static_cast<double>(fields.Dim[i]) : 1.0;
  }
  if (fields.Dim[0] >= 5)
  {
    count *= static_cast<double>(fields.Dim[5]);
  }
  return count * fields.Bitpix / 8.0;
}

std::string CheckVoxOffset(const std::string& path, const NiftiFields& fields, bool compressed)
{
  std::ostringstream os;
  os << "vox_offset = " << fields.VoxOffset;
  const double firstData = !fields.SingleFile ? 0.0
    : fields.Version == 2                     ? Nifti2FirstDataByte
                                              : Nifti1FirstDataByte;
  if (!std::isfinite(fields.VoxOffset) || fields.VoxOffset < 0.0)
  {
    return os.str() + ": the data's offset must be finite and not negative";
  }
  if (fields.VoxOffset < firstData)
  {
    os << " lies inside the header (the data of a single-file NIfTI-" << fields.Version
       << " starts at byte " << firstData << " or later)";
    return os.str();
  }
  if (compressed)
  {
    return std::string(); // the uncompressed size is only known by reading it all
  }
  std::error_code ec;
  const auto fileSize = static_cast<double>(std::filesystem::file_size(path, ec));
  if (ec)
  {
    return std::string();
  }
  if (fields.VoxOffset > fileSize)
  {
    os << " lies past the end of the file (" << fileSize << " bytes)";
    return os.str();
  }
  const double needed = VoxelBytes(fields);
  if (fileSize - fields.VoxOffset < needed)
  {
    std::ostringstream data;
    data << "dim " << fields.Dim[1] << " x " << (fields.Dim[0] >= 2 ? fields.Dim[2] : 1) << " x "
         << (fields.Dim[0] >= 3 ? fields.Dim[3] : 1) << " of " << FindType(fields.Datatype)->Name
         << " asks for " << DescribeBytes(needed) << " of voxels after vox_offset "
         << fields.VoxOffset << ", the file holds " << DescribeBytes(fileSize - fields.VoxOffset);
    return data.str();
  }
  return std::string();
}

} // namespace

std::string CheckNiftiHeader(const std::string& path)
{
  unsigned char bytes[Nifti2HeaderSize] = {};
  int read = 0;
  bool compressed = false;
  const std::string readProblem = ReadFirstBytes(path, bytes, Nifti2HeaderSize, read, compressed);
  NiftiFields fields;
  bool swap = false;
  std::string problem = ReadVersion(bytes, read, fields, swap);
  if (!problem.empty())
  {
    // A broken gzip stream explains a header cut short.
    return "NIfTI header: " + (readProblem.empty() ? problem : problem + "; " + readProblem);
  }
  ReadFields(bytes, swap, fields);
  problem = CheckTypeAndDims(fields);
  if (problem.empty())
  {
    problem = CheckVoxOffset(path, fields, compressed);
  }
  return problem.empty() ? std::string() : "NIfTI header: " + problem;
}
