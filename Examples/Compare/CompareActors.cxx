// raymarch-compare's other object beside the volume (--actor), the same for both mappers: the
// volume's outline, an opaque plane through it, or a translucent sphere inside it. Each lies
// within the volume's bounds, so the camera the scene places on the volume also frames it.
// And the renderer's lights (--lights).

#include "CompareCommon.h"

#include "raymarchCommandLine.h"

#include <vtkActor.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cmath>

namespace raymarchCompare
{
namespace
{

/** The point at fractions (fx, fy, fz) of @p bounds. */
void At(const double bounds[6], double fx, double fy, double fz, double point[3])
{
  const double fractions[3] = { fx, fy, fz };
  Place(fractions, true, bounds, point);
}

/**
 * The box of the volume as its 12 edges: what vtkOutlineFilter makes of the image (that filter
 * is in VTK::FiltersModeling, which the project does not link).
 */
vtkSmartPointer<vtkPolyDataAlgorithm> Outline(const double bounds[6])
{
  auto outline = vtkSmartPointer<vtkOutlineSource>::New();
  outline->SetBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  return outline;
}

/**
 * A parallelogram through the centre of the box, tilted about two axes: its corners lie on
 * the box's four edges parallel to z, at 0.2, 0.4, 0.6 and 0.8 of the height.
 */
vtkSmartPointer<vtkPolyDataAlgorithm> TiltedPlane(const double bounds[6])
{
  auto plane = vtkSmartPointer<vtkPlaneSource>::New();
  double p[3];
  At(bounds, 0.0, 0.0, 0.2, p);
  plane->SetOrigin(p);
  At(bounds, 1.0, 0.0, 0.4, p);
  plane->SetPoint1(p);
  At(bounds, 0.0, 1.0, 0.6, p);
  plane->SetPoint2(p);
  return plane;
}

/** A sphere at the centre, its radius 0.3 of the box's smallest side. */
vtkSmartPointer<vtkPolyDataAlgorithm> Sphere(const double bounds[6])
{
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  double centre[3];
  At(bounds, 0.5, 0.5, 0.5, centre);
  sphere->SetCenter(centre);
  sphere->SetRadius(
    0.3 * std::min({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] }));
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(16);
  return sphere;
}

} // namespace

void AddSceneActor(const Options& o, vtkRenderer* renderer, const double bounds[6])
{
  if (o.Actor == "none")
  {
    return;
  }
  vtkSmartPointer<vtkPolyDataAlgorithm> source;
  vtkNew<vtkActor> actor;
  vtkProperty* property = actor->GetProperty();
  if (o.Actor == "outline")
  {
    source = Outline(bounds);
    property->SetColor(0.9, 0.8, 0.1);
    property->SetLineWidth(1.0f);
  }
  else if (o.Actor == "plane")
  {
    source = TiltedPlane(bounds);
    property->SetColor(1.0, 0.5, 0.2);
  }
  else if (o.Actor == "translucent")
  {
    source = Sphere(bounds);
    property->SetColor(0.2, 0.6, 1.0);
    property->SetOpacity(0.4);
  }
  else
  {
    throw RuntimeError("unknown actor '" + o.Actor + "'");
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
}

void AddSceneLights(const Options& o, vtkRenderer* renderer, const double bounds[6])
{
  if (o.Lights == "headlight")
  {
    return;
  }
  if (o.Lights == "none")
  {
    renderer->AutomaticLightCreationOff(); // and no light of its own: nothing lit
    return;
  }
  const double centre[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  const double r = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  // Each light at centre + r * offset, aimed at the centre.
  auto place = [&](vtkLight* light, double x, double y, double z)
  {
    light->SetLightTypeToSceneLight();
    light->SetPosition(centre[0] + r * x, centre[1] + r * y, centre[2] + r * z);
    light->SetFocalPoint(centre);
  };
  vtkNew<vtkLight> warm; // a spot light from the front right, linear attenuation
  place(warm, 1.4, 1.0, 1.6);
  warm->PositionalOn();
  warm->SetConeAngle(30);
  warm->SetExponent(2);
  warm->SetAttenuationValues(1.0, 0.3 / r, 0.0);
  warm->SetColor(1.0, 0.9, 0.75);
  warm->SetIntensity(0.9);
  vtkNew<vtkLight> cool; // a wider spot from behind left, quadratic attenuation
  place(cool, -1.5, 0.4, -1.2);
  cool->PositionalOn();
  cool->SetConeAngle(45);
  cool->SetExponent(1);
  cool->SetAttenuationValues(1.0, 0.0, 0.2 / (r * r));
  cool->SetColor(0.5, 0.6, 1.0);
  cool->SetIntensity(0.8);
  vtkNew<vtkLight> fill; // a directional fill light from above
  place(fill, 0.0, 2.0, 0.3);
  fill->SetColor(0.9, 0.9, 0.9);
  fill->SetIntensity(0.4);
  for (vtkLight* light : { warm.Get(), cool.Get(), fill.Get() })
  {
    renderer->AddLight(light);
  }
}

} // namespace raymarchCompare
