// raymarch-benchmark's per-feature cost (--features): our mapper alone, each feature
// (classification, compositing, jitter, clipping, shading, isosurfaces, geometry, skipping,
// pre-integration; issue #17's projections, gradient opacity, cropping, the renderer's lights,
// ImageSampleDistance, VTKCompatible; cell scalars, two components, TF_2D, a binary mask, a label
// map) by itself over the bare composite shader, on the phantom, the trunk CT and the head CT.

#include "BenchmarkBench.h"

#include "vtkRayMarchPhantomSource.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourValues.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace raymarchBenchmark
{
namespace
{
//------------------------------------------------------------------------------
// Per-feature cost: our mapper alone at 1/2 voxel, each feature switched on by itself over the
// bare composite shader (transfer function, opacity-corrected, no jitter, clipping, cropping,
// shading, gradient opacity or skipping; the headlight; one ray per pixel; VTKCompatible on,
// the default), the settings taking turns (round robin) after a warm-up.

/// Which light the renderer holds (the features' own three: RunFeaturesOn).
enum class LightSetting
{
  Headlight,  // VTK's default light (LightComplexity 1)
  SceneLight, // one directional scene light (LightComplexity 2)
  Positional  // one positional scene light with a cone and attenuation (LightComplexity 3)
};

struct Feature
{
  std::string Name;
  int Classification = vtkRayMarchVolumeMapper::TRANSFER_FUNCTION;
  bool FirstOrder = false;
  bool Jitter = false;
  int Planes = 0;       // clipping planes
  bool Cutting = false; // planes that cut the volume (else far outside it, cutting nothing)
  bool Wedge = false;
  bool Shade = false;
  int Iso = -1; // -1: not an isosurface; else the isosurface model
  int Refinement = 0;
  bool Geometry = false; // an opaque actor in the scene
  bool Skipping = false;
  bool InteriorSkipping = true; // with Skipping: leaps inside the ray too, else its bounds only
  bool PreIntegrated = false;
  int Blend = vtkVolumeMapper::COMPOSITE_BLEND; // or a projection (MIP, MinIP, average, additive)
  bool GradientOpacity = false;
  int CroppingFlags = 0; // 0: cropping off; else CroppingRegionFlags
  LightSetting Light = LightSetting::Headlight;
  double ImageSampleDistance = 1.0;
  bool VTKCompatible = true;
  bool PrecomputedGradients = false;
  double SpecularPower = -1.0; // -1: the scene's own
  // The data as it comes (issue #17's inputs): the scene's point scalars, the same values as
  // cell scalars, or two independent components; a 2D transfer function; a binary mask.
  enum class Data
  {
    Points,
    Cells,
    TwoComponents
  } Input = Data::Points;
  bool TransferFunction2D = false;
  bool BinaryMask = false;
  bool LabelMap = false; // the same mask as a label map: label 1 with its own colours
};

const char* const BareName = "bare (transfer function, opacity-corrected)";
const char* const ControlName = "bare again (control, last in each round)";
const char* const ExactName = "VTKCompatible off (the exact model), bare";

/// Every row, or with @p bareOnly the bare shader both ways (VTKCompatible on and off) and
/// the control.
std::vector<Feature> Features(bool bareOnly)
{
  std::vector<Feature> f;
  auto add = [&](const std::string& name, const std::function<void(Feature&)>& set)
  {
    Feature x;
    x.Name = name;
    set(x);
    f.push_back(x);
  };
  add(BareName, [](Feature&) {});
  if (!bareOnly)
  {
    add("grayscale classification",
      [](Feature& x) { x.Classification = vtkRayMarchVolumeMapper::GRAYSCALE; });
    add("lookup-table classification (256 entries, nearest)",
      [](Feature& x) { x.Classification = vtkRayMarchVolumeMapper::LOOKUP_TABLE; });
    add("first-order compositing", [](Feature& x) { x.FirstOrder = true; });
    add("jitter (blue noise)", [](Feature& x) { x.Jitter = true; });
    add("1 clipping plane, cutting nothing", [](Feature& x) { x.Planes = 1; });
    add("8 clipping planes, cutting nothing", [](Feature& x) { x.Planes = 8; });
    add("1 clipping plane, cutting half", [](Feature& x) { x.Planes = x.Cutting = 1; });
    add(
      "8 clipping planes, cutting the corners", [](Feature& x) { x.Planes = 8, x.Cutting = true; });
    add(
      "wedge clip (2 planes, a quarter removed)", [](Feature& x) { x.Planes = 2, x.Wedge = true; });
    add("shading (composite, VTK Phong)", [](Feature& x) { x.Shade = true; });
    add("shading, precomputed gradients",
      [](Feature& x) { x.Shade = x.PrecomputedGradients = true; });
    add("shading, precomputed gradients + skipping",
      [](Feature& x) { x.Shade = x.PrecomputedGradients = x.Skipping = true; });
    // A specular power that is not a whole number is raised by GLSL's pow at every sample; a
    // whole one (the scenes' 10) by multiplies (vtkRayMarchFeatureSet::SpecularPower).
    add("shading, precomputed gradients, specular power 10.5 (pow)",
      [](Feature& x)
      {
        x.Shade = x.PrecomputedGradients = true;
        x.SpecularPower = 10.5;
      });
    add("isosurface, VTK model (unshaded)",
      [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE; });
    add("isosurface, VTK model, shaded",
      [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE, x.Shade = true; });
    add(
      "isosurface, lab model", [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::LAB_ISOSURFACE; });
    add("isosurface, VTK model (unshaded) + 4 bisections",
      [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE, x.Refinement = 4; });
    add("isosurface, VTK model, shaded + 4 bisections",
      [](Feature& x)
      { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE, x.Shade = true, x.Refinement = 4; });
    add("opaque geometry (an actor behind the volume)", [](Feature& x) { x.Geometry = true; });
    add("empty-space skipping", [](Feature& x) { x.Skipping = true; });
    add("empty-space skipping, the ray's bounds only",
      [](Feature& x) { x.Skipping = true, x.InteriorSkipping = false; });
    add("pre-integration", [](Feature& x) { x.PreIntegrated = true; });
    // Issue #17's features.
    add("maximum intensity projection",
      [](Feature& x) { x.Blend = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND; });
    add("minimum intensity projection",
      [](Feature& x) { x.Blend = vtkVolumeMapper::MINIMUM_INTENSITY_BLEND; });
    add("average intensity projection",
      [](Feature& x) { x.Blend = vtkVolumeMapper::AVERAGE_INTENSITY_BLEND; });
    add("additive projection", [](Feature& x) { x.Blend = vtkVolumeMapper::ADDITIVE_BLEND; });
    add("gradient opacity (unshaded)", [](Feature& x) { x.GradientOpacity = true; });
    add("gradient opacity, shaded (headlight)",
      [](Feature& x) { x.GradientOpacity = x.Shade = true; });
    add("cropping, subvolume (the central 1/8 kept)",
      [](Feature& x) { x.CroppingFlags = VTK_CROP_SUBVOLUME; });
    add("cropping, fence", [](Feature& x) { x.CroppingFlags = VTK_CROP_FENCE; });
    add("shading, a directional scene light instead of the headlight",
      [](Feature& x) { x.Shade = true, x.Light = LightSetting::SceneLight; });
    add("shading, a positional light (cone, attenuation)",
      [](Feature& x) { x.Shade = true, x.Light = LightSetting::Positional; });
    add("cell scalars (the same values on the cells)",
      [](Feature& x) { x.Input = Feature::Data::Cells; });
    add("two independent components (the same values twice)",
      [](Feature& x) { x.Input = Feature::Data::TwoComponents; });
    add("2D transfer function (TF_2D, scalar x gradient magnitude)",
      [](Feature& x) { x.TransferFunction2D = true; });
    add("binary mask (half the volume kept)", [](Feature& x) { x.BinaryMask = true; });
    add("label-map mask (half the volume label 1, its own colours)",
      [](Feature& x) { x.LabelMap = true; });
    add("ImageSampleDistance 2 (a quarter of the rays)",
      [](Feature& x) { x.ImageSampleDistance = 2.0; });
  }
  add(ExactName, [](Feature& x) { x.VTKCompatible = false; });
  if (!bareOnly)
  {
    add("VTKCompatible off, shading (composite, VTK Phong)",
      [](Feature& x) { x.VTKCompatible = false, x.Shade = true; });
  }
  // The bare shader again, last in each round: how far the order and the machine's drift
  // move a setting by themselves.
  add(ControlName, [](Feature&) {});
  return f;
}

/// The scene's transfer function sampled at 256 densities, as a raw lookup table.
vtkSmartPointer<vtkFloatArray> LookupTableOf(const Scene& scene)
{
  const double* range = scene.Image->GetScalarRange();
  auto table = vtkSmartPointer<vtkFloatArray>::New();
  table->SetNumberOfComponents(4);
  table->SetNumberOfTuples(256);
  for (int i = 0; i < 256; ++i)
  {
    double rgb[3];
    const double x = range[0] + (i + 0.5) / 256.0 * (range[1] - range[0]);
    scene.Property->GetRGBTransferFunction()->GetColor(x, rgb);
    const double a = scene.Property->GetScalarOpacity()->GetValue(x);
    table->SetTuple4(i, rgb[0], rgb[1], rgb[2], a);
  }
  return table;
}

/// A gradient-opacity function over VTK's magnitude scale 0 .. (max - min) / 4: flat regions
/// fade, edges stay (the function of TestVTKSettings' gradient-opacity rows).
vtkSmartPointer<vtkPiecewiseFunction> GradientOpacityOf(const double range[2])
{
  const double top = 0.25 * (range[1] - range[0]);
  auto gradient = vtkSmartPointer<vtkPiecewiseFunction>::New();
  gradient->AddPoint(0.0, 0.05);
  gradient->AddPoint(0.02 * top, 0.3);
  gradient->AddPoint(0.1 * top, 1.0);
  return gradient;
}

/// The features' clipping planes, in world coordinates (the volume's matrix is the
/// identity): the box of @p b, centre @p c.
vtkSmartPointer<vtkPlaneCollection> PlanesOf(const Feature& f, const double b[6], const double c[3])
{
  static const double normals[8][3] = { { 1, 0, 0 },
    { 0, 1, 0 },
    { 0, 0, 1 },
    { -1, 0, 0 },
    { 0, -1, 0 },
    { 0, 0, -1 },
    { 1, 1, 1 },
    { -1, -1, -1 } };
  const double half = 0.5 * (b[1] - b[0]);
  auto collection = vtkSmartPointer<vtkPlaneCollection>::New();
  for (int i = 0; i < f.Planes; ++i)
  {
    double nrm[3] = { normals[i][0], normals[i][1], normals[i][2] };
    vtkMath::Normalize(nrm);
    // Keep the side the normal points to. Far: the plane lies 10 half-sides behind the
    // centre, cutting nothing. Cutting: one plane through the centre (half removed), or
    // eight that cut the box's faces and corners (at 0.8 of the half side, 1.2 diagonal).
    double offset = -10.0 * half;
    if (f.Cutting)
    {
      offset = f.Planes == 1 ? 0.0 : (i < 6 ? -0.8 * half : -1.2 * half);
    }
    if (f.Wedge)
    {
      offset = 0.0; // both through the centre: the wedge removes the quadrant x < c, y < c
    }
    vtkNew<vtkPlane> plane;
    plane->SetNormal(nrm);
    plane->SetOrigin(c[0] + offset * nrm[0], c[1] + offset * nrm[1], c[2] + offset * nrm[2]);
    collection->AddItem(plane);
  }
  return collection;
}

/// The opaque actor: a quad behind the volume (box centre @p c, bounding radius @p radius),
/// facing the camera and filling the view, so the mapper copies the depth buffer and tests
/// against it without a ray being cut short. Added to the renderer, hidden.
vtkSmartPointer<vtkActor> WallBehind(vtkRenderer* renderer, const double c[3], double radius)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  double up[3], direction[3], right[3];
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(direction);
  vtkMath::Cross(direction, up, right);
  vtkMath::Normalize(right);
  double centre[3];
  for (int k = 0; k < 3; ++k)
  {
    centre[k] = c[k] + 1.5 * radius * direction[k];
  }
  vtkNew<vtkPoints> points;
  const double corners[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
  for (const auto& q : corners)
  {
    const double e = 4.0 * radius;
    points->InsertNextPoint(centre[0] + e * (q[0] * right[0] + q[1] * up[0]),
      centre[1] + e * (q[0] * right[1] + q[1] * up[1]),
      centre[2] + e * (q[0] * right[2] + q[1] * up[2]));
  }
  vtkNew<vtkCellArray> quads;
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  quads->InsertNextCell(4, quad);
  vtkNew<vtkPolyData> wall;
  wall->SetPoints(points);
  wall->SetPolys(quads);
  vtkNew<vtkPolyDataMapper> wallMapper;
  wallMapper->SetInputData(wall);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(wallMapper);
  actor->GetProperty()->SetColor(0.2, 0.2, 0.6);
  actor->VisibilityOff();
  renderer->AddActor(actor);
  renderer->ResetCameraClippingRange();
  return actor;
}

/// The features' three lights, one in the renderer at a time: the headlight, a directional
/// scene light from the camera's upper right, and a positional one there, its cone (40 degrees)
/// on the box's centre @p c and its attenuation 1 / (1 + (d / D)^2), D its distance to @p c.
struct FeatureLights
{
  vtkNew<vtkLight> Headlight, SceneLight, Positional;

  FeatureLights(vtkRenderer* renderer, const double c[3], double radius)
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    double up[3], direction[3], right[3], position[3];
    camera->GetViewUp(up);
    camera->GetDirectionOfProjection(direction);
    vtkMath::Cross(direction, up, right);
    vtkMath::Normalize(right);
    for (int k = 0; k < 3; ++k)
    {
      position[k] = c[k] + radius * (-3.0 * direction[k] + right[k] + up[k]);
    }
    const double distance = std::sqrt(vtkMath::Distance2BetweenPoints(position, c));
    this->Headlight->SetLightTypeToHeadlight();
    for (vtkLight* light : { this->SceneLight.Get(), this->Positional.Get() })
    {
      light->SetLightTypeToSceneLight();
      light->SetPosition(position);
      light->SetFocalPoint(c);
    }
    this->Positional->PositionalOn();
    this->Positional->SetConeAngle(40.0);
    this->Positional->SetAttenuationValues(1.0, 0.0, 1.0 / (distance * distance));
    // Only these lights (Select), so that the renderer makes no headlight of its own.
    renderer->AutomaticLightCreationOff();
    this->Select(renderer, LightSetting::Headlight);
  }

  /// Leaves only the selected light in the renderer: VTK 9.1's LightComplexity
  /// (vtkRayMarchLighting::Complexity) also looks at lights that are off, so a headlight
  /// beside a positional light switched off would be shaded as LightComplexity 3.
  void Select(vtkRenderer* renderer, LightSetting which)
  {
    renderer->RemoveAllLights();
    vtkLight* const lights[] = { this->Headlight, this->SceneLight, this->Positional };
    renderer->AddLight(lights[static_cast<int>(which)]); // LightSetting's order
  }

  /// Gives the renderer back its automatic headlight.
  static void Restore(vtkRenderer* renderer)
  {
    renderer->RemoveAllLights();
    renderer->AutomaticLightCreationOn();
  }
};

/// @p image's point scalars as the cell scalars of an image one point larger on each axis,
/// its cells centred on @p image's points.
vtkSmartPointer<vtkImageData> CellScalarsOf(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  auto cells = vtkSmartPointer<vtkImageData>::New();
  cells->SetDimensions(dims[0] + 1, dims[1] + 1, dims[2] + 1);
  cells->SetSpacing(spacing);
  cells->SetOrigin(
    origin[0] - 0.5 * spacing[0], origin[1] - 0.5 * spacing[1], origin[2] - 0.5 * spacing[2]);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(scalars->NewInstance());
  copy->DeepCopy(scalars);
  cells->GetCellData()->SetScalars(copy);
  return cells;
}

/// @p image with its scalars twice, as two components of one array.
vtkSmartPointer<vtkImageData> TwoComponentsOf(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkSmartPointer<vtkDataArray> two = vtk::TakeSmartPointer(scalars->NewInstance());
  two->SetNumberOfComponents(2);
  two->SetNumberOfTuples(scalars->GetNumberOfTuples());
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    const double v = scalars->GetComponent(i, 0);
    two->SetComponent(i, 0, v);
    two->SetComponent(i, 1, v);
  }
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(image);
  out->GetPointData()->SetScalars(two);
  return out;
}

/// A binary mask of @p image's points: 1 on the half of smaller x, 0 elsewhere.
vtkSmartPointer<vtkImageData> HalfMaskOf(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    values->SetValue(i, (i % dims[0]) < dims[0] / 2 ? 1 : 0);
  }
  auto mask = vtkSmartPointer<vtkImageData>::New();
  mask->CopyStructure(image);
  mask->GetPointData()->SetScalars(values);
  return mask;
}

/// The features on one scene: the scene's image, transfer function and camera, the iso
/// scene's surface (d = 0.45 of the range) and lighting for the isosurface and shaded rows.
void RunFeaturesOn(Bench& bench, Scene scene, const Options& o, std::vector<Record>& records)
{
  const auto start = Clock::now();
  const double* range = scene.Image->GetScalarRange();
  scene.Property->SetAmbient(0.15);
  scene.Property->SetDiffuse(0.75);
  scene.Property->SetSpecular(0.25);
  scene.Property->SetSpecularPower(16);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, range[0] + 0.45 * (range[1] - range[0]));
  scene.Property->SetGradientOpacity(GradientOpacityOf(range));
  bench.Window->SetSize(o.Image, o.Image);
  bench.SetScene(scene);
  bench.Show(true);
  std::cout << "\n== features: " << scene.Description << ", " << o.Image << "x" << o.Image
            << ", 1/2 voxel, ours only\n";
  bench.Ours->SetLookupTable(LookupTableOf(scene));

  double b[6];
  scene.Image->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double radius = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  vtkSmartPointer<vtkActor> actor = WallBehind(bench.Renderer, c, radius);
  FeatureLights lights(bench.Renderer, c, radius);

  const std::vector<Feature> features = Features(o.FeaturesBareOnly);
  std::vector<vtkSmartPointer<vtkPlaneCollection>> collections;
  for (const Feature& f : features)
  {
    collections.push_back(PlanesOf(f, b, c));
  }
  const double sampleDistanceInVoxels = 0.5;
  const double spacing = SmallestSpacing(scene.Image);
  const vtkSmartPointer<vtkImageData> cells = CellScalarsOf(scene.Image);
  const vtkSmartPointer<vtkImageData> twoComponents = TwoComponentsOf(scene.Image);
  const vtkSmartPointer<vtkImageData> mask = HalfMaskOf(scene.Image);
  // The second component's functions: the first's (a cost, not a picture).
  scene.Property->SetColor(1, scene.Property->GetRGBTransferFunction(0));
  scene.Property->SetScalarOpacity(1, scene.Property->GetScalarOpacity(0));
  vtkRayMarchPhantomSource::ApplyTransferFunction2D(scene.Property); // TF_2D's table
  scene.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  // Label 1's colours: the first's, reversed in red and blue (a cost, not a picture).
  vtkNew<vtkColorTransferFunction> labelColours;
  labelColours->DeepCopy(scene.Property->GetRGBTransferFunction(0));
  for (int n = 0; n < labelColours->GetSize(); ++n)
  {
    double node[6];
    labelColours->GetNodeValue(n, node);
    std::swap(node[1], node[3]);
    labelColours->SetNodeValue(n, node);
  }
  scene.Property->SetLabelColor(1, labelColours);
  const double specularPower = scene.Property->GetSpecularPower(0);
  auto apply = [&](size_t i)
  {
    const Feature& f = features[i];
    vtkRayMarchVolumeMapper* m = bench.Ours;
    vtkImageData* input = f.Input == Feature::Data::Cells
      ? cells.Get()
      : (f.Input == Feature::Data::TwoComponents ? twoComponents.Get() : scene.Image.Get());
    if (m->GetInput() != input)
    {
      m->SetInputData(input);
    }
    scene.Property->SetTransferFunctionMode(
      f.TransferFunction2D ? vtkVolumeProperty::TF_2D : vtkVolumeProperty::TF_1D);
    m->SetMaskInput(f.BinaryMask || f.LabelMap ? mask.Get() : nullptr);
    m->SetMaskType(f.LabelMap ? vtkRayMarchVolumeMapper::LabelMapMaskType
                              : vtkRayMarchVolumeMapper::BinaryMaskType);
    m->SetSampleDistance(sampleDistanceInVoxels * spacing); // AutoAdjustSampleDistances off
    m->SetClassification(f.Classification);
    m->SetCompositing(f.FirstOrder ? vtkRayMarchVolumeMapper::FIRST_ORDER
                                   : vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
    m->SetUseJittering(f.Jitter);
    m->SetJitterRotation(0.0);
    m->SetJitterNoise(vtkRayMarchVolumeMapper::BLUE_NOISE);
    m->SetClippingPlanes(
      f.Planes > 0 ? collections[i].Get() : static_cast<vtkPlaneCollection*>(nullptr));
    m->SetClipMode(
      f.Wedge ? vtkRayMarchVolumeMapper::CLIP_WEDGE : vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
    scene.Property->SetShade(f.Shade ? 1 : 0);
    scene.Property->SetSpecularPower(f.SpecularPower >= 0.0 ? f.SpecularPower : specularPower);
    scene.Property->SetDisableGradientOpacity(f.GradientOpacity ? 0 : 1);
    m->SetBlendMode(f.Iso >= 0 ? vtkVolumeMapper::ISOSURFACE_BLEND : f.Blend);
    m->SetIsoSurfaceModel(f.Iso >= 0 ? f.Iso : vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
    m->SetIsoSurfaceRefinementSteps(f.Refinement);
    m->SetGradientStep(1.0);
    m->SetEmptySpaceSkipping(f.Skipping);
    m->SetInteriorEmptySpaceSkipping(f.InteriorSkipping);
    m->SetPreIntegration(f.PreIntegrated);
    // Cropping planes at 1/4 and 3/4 of the bounds along each axis.
    m->SetCropping(f.CroppingFlags != 0);
    m->SetCroppingRegionPlanes(0.75 * b[0] + 0.25 * b[1],
      0.25 * b[0] + 0.75 * b[1],
      0.75 * b[2] + 0.25 * b[3],
      0.25 * b[2] + 0.75 * b[3],
      0.75 * b[4] + 0.25 * b[5],
      0.25 * b[4] + 0.75 * b[5]);
    m->SetCroppingRegionFlags(f.CroppingFlags != 0 ? f.CroppingFlags : VTK_CROP_SUBVOLUME);
    m->SetImageSampleDistance(f.ImageSampleDistance);
    m->SetVTKCompatible(f.VTKCompatible);
    m->SetPrecomputedGradients(f.PrecomputedGradients);
    lights.Select(bench.Renderer, f.Light);
    actor->SetVisibility(f.Geometry ? 1 : 0);
  };

  // Warm-up: every setting twice (shader variants, tables, noise, occupancy grid).
  double gl = NaN;
  for (size_t i = 0; i < features.size(); ++i)
  {
    apply(i);
    bench.Frame(true, gl);
    bench.Frame(true, gl);
  }
  std::vector<std::vector<double>> times(features.size()), gls(features.size());
  for (int round = 0; round < o.Frames; ++round)
  {
    for (size_t i = 0; i < features.size(); ++i)
    {
      apply(i);
      bench.Frame(true, gl); // untimed: the switch of variant
      times[i].push_back(bench.Frame(true, gl));
      gls[i].push_back(gl);
    }
  }
  Timing bare;
  FillTiming(bare, times[0], gls[0]);
  for (size_t i = 0; i < features.size(); ++i)
  {
    Timing t;
    FillTiming(t, times[i], gls[i]);
    Record r;
    r.Kind = "features";
    r.Scene = scene.Name;
    r.Mapper = "raymarch";
    r.Series = features[i].Name;
    r.Jitter = features[i].Jitter;
    r.Compositing = features[i].FirstOrder
      ? "first-order"
      : (features[i].PreIntegrated ? "pre-integrated" : "corrected");
    r.SampleDistanceInVoxels = sampleDistanceInVoxels;
    r.SampleDistance = sampleDistanceInVoxels * spacing;
    r.GradientStepInVoxels = 1.0;
    r.VolumeSize = LargestDimension(scene.Image);
    r.ImageSize = o.Image;
    r.Frames = o.Frames;
    SetTiming(r, t);
    records.push_back(r);
    std::cout << "   " << std::left << std::setw(62) << r.Series << std::right << std::setw(8)
              << Fixed(r.MedianMs, 1) << " ms  " << Fixed(r.MedianMs / bare.Median, 2)
              << " x bare  (" << Fixed(r.MinMs, 1) << " to " << Fixed(r.MaxMs, 1) << ")\n";
  }
  apply(0);
  bench.Renderer->RemoveActor(actor);
  FeatureLights::Restore(bench.Renderer);
  scene.Property->SetSpecularPower(specularPower);
  bench.Ours->SetClippingPlanes(static_cast<vtkPlaneCollection*>(nullptr));
  std::cout << "   (features, " << scene.Name << ": " << Fixed(Seconds(start), 0) << " s)\n";
}
} // namespace

void RunFeatures(Bench& bench, const Options& o, std::vector<Record>& records)
{
  for (const std::string& name : o.FeatureScenes)
  {
    if (name == "phantom")
    {
      RunFeaturesOn(bench, PhantomScene(o.SweepPhantomSize), o, records);
      continue;
    }
    Scene scene;
    std::string message;
    if (CTScene(name, o, scene, message))
    {
      RunFeaturesOn(bench, scene, o, records);
    }
    else
    {
      std::cout << "\n== features: " << message << "\n";
    }
  }
}
} // namespace raymarchBenchmark
