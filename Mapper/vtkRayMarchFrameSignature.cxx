#include "vtkRayMarchFrameSignature.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkCamera.h"
#include "vtkCollectionIterator.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace
{
// An object's identity and time (an address of 48 bits and a counter are exact in double).
void AddObject(std::vector<double>& s, vtkObject* object)
{
  s.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(object)));
  s.push_back(object ? static_cast<double>(object->GetMTime()) : -1.0);
}
}

//------------------------------------------------------------------------------
vtkRayMarchFrameSignature vtkRayMarchFrameSignature::Of(vtkRenderer* renderer,
  vtkVolume* volume,
  vtkAbstractVolumeMapper* mapper,
  vtkImageData* image,
  vtkDataArray* scalars,
  const int viewport[4],
  double step,
  vtkImageData* mask)
{
  vtkRayMarchFrameSignature signature;
  std::vector<double>& s = signature.Times;
  AddObject(s, mapper);
  if (vtkPlaneCollection* planes = mapper->GetClippingPlanes())
  {
    AddObject(s, planes);
    s.push_back(planes->GetNumberOfItems());
    for (int i = 0; i < planes->GetNumberOfItems(); ++i)
    {
      AddObject(s, planes->GetItem(i));
    }
  }
  AddObject(s, volume);
  AddObject(s, volume->GetMatrix());
  AddObject(s, volume->GetProperty());
  AddObject(s, image);
  AddObject(s, scalars);
  AddObject(s, mask);
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* projection =
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0);
  signature.View.assign(&projection->Element[0][0], &projection->Element[0][0] + 16);

  vtkLightCollection* lights = renderer->GetLights();
  AddObject(s, lights);
  vtkCollectionSimpleIterator lightIt;
  lights->InitTraversal(lightIt);
  while (vtkLight* light = lights->GetNextLight(lightIt))
  {
    AddObject(s, light);
  }
  s.push_back(renderer->GetTwoSidedLighting());
  s.push_back(renderer->GetLightFollowCamera());

  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator propIt;
  props->InitTraversal(propIt);
  while (vtkProp* prop = props->GetNextProp(propIt))
  {
    if (prop == volume || !vtkProp3D::SafeDownCast(prop))
    {
      continue;
    }
    AddObject(s, prop);
    s.push_back(prop->GetVisibility());
    s.push_back(static_cast<double>(prop->GetRedrawMTime()));
  }

  s.insert(s.end(), viewport, viewport + 4);
  s.push_back(step);
  return signature;
}

//------------------------------------------------------------------------------
bool vtkRayMarchFrameSignature::Matches(const vtkRayMarchFrameSignature& other) const
{
  if (this->Times != other.Times || this->View.size() != other.View.size())
  {
    return false;
  }
  for (size_t i = 0; i < this->View.size(); ++i)
  {
    const double a = this->View[i], b = other.View[i];
    if (!(std::abs(a - b) <= ViewTolerance * std::max(std::abs(a), std::abs(b))))
    {
      return false;
    }
  }
  return true;
}
