// Regression images of the lab's four feature combinations on the trunk CT (the lab's annex):
//   jitter-clip-tf-iso, jitter-clip-iso, jitter-clip-tf, clip-tf-iso
// "tf" is the lab's 1 x 100 tissue table, "clip" its two-plane wedge, "iso" its isosurface
// at a bone threshold, "jitter" blue noise; without "tf" the classification is grayscale.
//
// Usage: TestLabGallery <scene> [output.png]
// Compared with Testing/Baselines/TestLabGallery-<scene>.png. Tolerance: PSNR >= 30 dB and
// SSIM >= 0.97. The baselines come from llvmpipe; a GPU takes the same samples at the same
// positions with the same 8-bit filter weights and the same deterministic noise, so what
// may differ is float rounding, and at isosurface crossings it can flip a pixel from one
// side to the other: a few percent of pixels may differ a lot, which PSNR 30 dB allows
// and SSIM 0.97 still bounds. A missing baseline fails and writes the image to compare.
#include "RayMarchTestUtilities.h"

#include "vtkRayMarchImageMetrics.h"
#include "vtkRayMarchTissuePreset.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPlane.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtksys/SystemTools.hxx"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
bool Has(const std::string& name, const std::string& feature)
{
  return ("-" + name + "-").find("-" + feature + "-") != std::string::npos;
}
}

int main(int argc, char* argv[])
{
  const std::string name = argc > 1 ? argv[1] : "";
  if (name != "jitter-clip-tf-iso" && name != "jitter-clip-iso" && name != "jitter-clip-tf" &&
    name != "clip-tf-iso")
  {
    std::cerr << "usage: TestLabGallery jitter-clip-tf-iso|jitter-clip-iso|jitter-clip-tf|"
                 "clip-tf-iso [output.png]\n";
    return 2;
  }
  const std::string path = raymarch_test::SharedTrunkCT();
  if (path.empty())
  {
    std::cout << "skipped: the trunk CT (Data/ct-trunk-totalsegmentator.nii.gz) is not there\n";
    return raymarch_test::SkipCode;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  const double* range = image->GetScalarRange();
  const double center[3] = { 0.5 * (image->GetBounds()[0] + image->GetBounds()[1]),
    0.5 * (image->GetBounds()[2] + image->GetBounds()[3]),
    0.5 * (image->GetBounds()[4] + image->GetBounds()[5]) };

  vtkNew<vtkRayMarchVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(1.5); // half the 3 mm spacing
  mapper->SetMaximumNumberOfSamples(0);
  if (Has(name, "tf"))
  {
    mapper->SetClassificationToLookupTable();
    mapper->SetLookupTable(vtkRayMarchTissuePreset::CreateLookupTable());
  }
  else
  {
    mapper->SetClassificationToGrayscale();
  }
  mapper->SetUseJittering(Has(name, "jitter"));
  mapper->SetJitterNoise(vtkRayMarchVolumeMapper::BLUE_NOISE); // the lab's noise
  // The wedge: off the front (+y) and top (+z) of the trunk, a triangular region is removed.
  vtkNew<vtkPlane> front, top;
  front->SetOrigin(center[0], center[1] + 20, center[2] + 60);
  front->SetNormal(0, -1, 0.45);
  top->SetOrigin(center[0], center[1] + 20, center[2] + 60);
  top->SetNormal(0, 0.45, -1);
  mapper->AddClippingPlane(front);
  mapper->AddClippingPlane(top);
  mapper->SetClipMode(vtkRayMarchVolumeMapper::CLIP_WEDGE);

  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  // The lab's dense preset: opacity per 150 mm, so the trunk is a haze, not a wall.
  property->SetScalarOpacityUnitDistance(150.0);
  if (Has(name, "iso"))
  {
    // The threshold: with the tissue table, the middle of its muscle band (normalized 0.265,
    // about 10 HU: the table's bone band, from 0.28, is opaque and would end every ray
    // before a bone threshold); in grayscale, bone at 250 HU.
    property->GetIsoSurfaceValues()->SetValue(
      0, Has(name, "tf") ? range[0] + 0.265 * (range[1] - range[0]) : 250.0);
    mapper->SetBlendModeToIsoSurface();
    mapper->SetIsoSurfaceModel(vtkRayMarchVolumeMapper::LAB_ISOSURFACE);
  }
  vtkRayMarchTissuePreset::ApplyToProperty(property, range);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(192, 192);
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  renderer->AddVolume(volume);
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Elevation(-75);
  camera->OrthogonalizeViewUp();
  camera->Azimuth(135);
  camera->Elevation(20);
  camera->OrthogonalizeViewUp();
  camera->Zoom(1.3);
  renderer->ResetCameraClippingRange();
  auto rendered = raymarch_test::Capture(window);

  const std::string dir = raymarch_test::OutputDirectory();
  const std::string out = argc > 2 ? argv[2] : dir + "/TestLabGallery-" + name + ".png";
  const std::string baseline =
    std::string(RAYMARCH_BASELINE_DIR) + "/TestLabGallery-" + name + ".png";
  if (!vtksys::SystemTools::FileExists(baseline, true))
  {
    raymarch_test::WritePNG(rendered, out);
    std::cerr << "FAILED: no baseline " << baseline << "; look at " << out
              << " and copy it there if it is right\n";
    return 1;
  }
  vtkNew<vtkPNGReader> expected;
  expected->SetFileName(baseline.c_str());
  expected->Update();
  const auto m = vtkRayMarchImageMetrics::Compare(rendered, expected->GetOutput());
  std::cout << "gallery " << name << " vs baseline: " << vtkRayMarchImageMetrics::Format(m) << "\n";
  if (!m.Valid || m.PSNR < 30.0 || m.SSIM < 0.97)
  {
    raymarch_test::WritePNG(rendered, out);
    if (auto heat = vtkRayMarchImageMetrics::HeatMap(rendered, expected->GetOutput()))
    {
      raymarch_test::WritePNG(heat, dir + "/TestLabGallery-" + name + "-diff.png");
    }
    std::cerr << "FAILED: needs PSNR >= 30 dB and SSIM >= 0.97; wrote " << out << "\n";
    return 1;
  }
  if (argc > 2)
  {
    raymarch_test::WritePNG(rendered, out);
  }
  return 0;
}
