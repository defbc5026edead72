#include "ViewerVolumeWriter.h"

#include "raymarchCommandLine.h"

#include <vtkImageData.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

bool SaveVolume(vtkImageData* image, const std::string& path, std::string& error)
{
  if (!image)
  {
    error = "no volume to save";
    return false;
  }
  const std::string name = Lower(path);
  int code = 0;
  if (EndsWith(name, ".vti"))
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(image);
    code = writer->Write() ? 0 : 1;
  }
  else if (EndsWith(name, ".mhd") || EndsWith(name, ".mha"))
  {
    vtkNew<vtkMetaImageWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(image);
    writer->SetCompression(false);
    writer->Write();
    code = writer->GetErrorCode();
  }
  else if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(image);
    writer->Write();
    code = writer->GetErrorCode();
  }
  else
  {
    error = "save-volume: '" + path + "' must end with .vti, .mhd, .mha, .nii or .nii.gz";
    return false;
  }
  std::error_code ec;
  if (code != 0 || !fs::exists(path, ec))
  {
    error = "save-volume: writing '" + path + "' failed";
    return false;
  }
  return true;
}
