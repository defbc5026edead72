#include "RayMarchTestUtilities.h"

#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <cstdlib>

namespace raymarch_test
{
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

bool WritePNG(vtkImageData* image, const std::string& path)
{
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  return writer->GetErrorCode() == 0;
}

std::string OutputDirectory()
{
  const char* env = std::getenv("RAYMARCH_TEST_OUTPUT");
  std::string dir = env && *env ? env : ".";
  vtksys::SystemTools::MakeDirectory(dir);
  return dir;
}

std::string SharedTrunkCT()
{
  const char* env = std::getenv("RAYMARCH_SHARED_DATA");
  std::string dir = env && *env ? env : RAYMARCH_SHARED_DATA_DIR;
  std::string path = dir + "/ct-trunk-totalsegmentator.nii.gz";
  return vtksys::SystemTools::FileExists(path, true) ? path : std::string();
}
}
