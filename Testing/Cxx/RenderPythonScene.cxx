// The C++ side of the Python test: renders a fixed scene (a 40^3 phantom, a two-node colour
// and opacity ramp, camera azimuth 30 / elevation 20, 96 x 96) with vtkRayMarchVolumeMapper
// and writes it as PNG. Testing/Python/test_raymarch.py builds the same scene from Python
// and expects identical pixels.
//
// Usage: RenderPythonScene OUT.png
#include "RayMarchTestUtilities.h"

#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: RenderPythonScene OUT.png\n";
    return 2;
  }
  vtkNew<vtkRayMarchPhantomSource> phantom;
  phantom->SetDimensions(40, 40, 40);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1024, 0.0, 0.0, 0.0);
  color->AddRGBPoint(3071, 1.0, 0.9, 0.8);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1024, 0.0);
  opacity->AddPoint(3071, 0.4);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkRayMarchVolumeMapper> mapper;
  mapper->SetInputConnection(phantom->GetOutputPort());
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.5);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(96, 96);
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCameraClippingRange();
  return raymarch_test::WritePNG(raymarch_test::Capture(window), argv[1]) ? 0 : 1;
}
