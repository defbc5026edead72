// The stage of the mapper's behaviour and fault tests (RayMarchRenderTests): one window with
// our mapper, a CT-like transfer function, the phantom, and the share of pixels drawn.
#ifndef TestMapperStage_h
#define TestMapperStage_h

#include "RayMarchTestUtilities.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

namespace mapper_stage
{
// Share of pixels that are not black.
inline double LitShare(vtkImageData* image)
{
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
  const vtkIdType n = image->GetNumberOfPoints();
  vtkIdType lit = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    lit += (p[3 * i] | p[3 * i + 1] | p[3 * i + 2]) != 0;
  }
  return static_cast<double>(lit) / n;
}

struct Stage
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRayMarchVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;

  explicit Stage(vtkImageData* image, int size = 96)
  {
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    if (image)
    {
      this->Mapper->SetInputData(image);
    }
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(1.0);
    this->Color->AddRGBPoint(-1024, 0, 0, 0);
    this->Color->AddRGBPoint(3071, 1, 1, 1);
    this->Opacity->AddPoint(-1024, 0);
    this->Opacity->AddPoint(3071, 0.5);
    this->Property->SetColor(this->Color);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetInterpolationTypeToLinear();
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->ResetCamera();
  }
};

using raymarch_test::Phantom;
}

#endif
