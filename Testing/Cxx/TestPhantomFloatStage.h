// The stage the pieces and bricks tests share: the 40^3 phantom with a smooth colour and
// opacity ramp, linear interpolation, an oblique camera, in a 128^2 single-sampled offscreen
// window (their images are read back as floats: RenderVolumeToFloat).
#ifndef TestPhantomFloatStage_h
#define TestPhantomFloatStage_h

#include "RayMarchTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

namespace raymarch_test
{
struct PhantomFloatStage
{
  static constexpr int ImageSize = 128;
  static constexpr int PhantomSize = 40;

  vtkSmartPointer<vtkImageData> Image = Phantom(PhantomSize);
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;

  PhantomFloatStage()
  {
    this->Window->SetSize(ImageSize, ImageSize);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    const double* range = this->Image->GetScalarRange();
    const double lo = range[0], span = range[1] - range[0];
    this->Color->AddRGBPoint(lo, 0.2, 0.1, 0.1);
    this->Color->AddRGBPoint(lo + 0.3 * span, 0.3, 0.8, 0.4);
    this->Color->AddRGBPoint(lo + span, 1.0, 1.0, 1.0);
    this->Opacity->AddPoint(lo, 0.0);
    this->Opacity->AddPoint(lo + 0.15 * span, 0.1);
    this->Opacity->AddPoint(lo + span, 0.6);
    this->Property->SetColor(this->Color);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetInterpolationTypeToLinear();
    double bounds[6];
    this->Image->GetBounds(bounds);
    this->Renderer->ResetCamera(bounds);
    this->Renderer->GetActiveCamera()->Azimuth(30.0);
    this->Renderer->GetActiveCamera()->Elevation(20.0);
    this->Renderer->ResetCamera(bounds);
  }
};
}

#endif
