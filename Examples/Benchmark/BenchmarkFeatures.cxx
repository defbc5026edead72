// raymarch-benchmark's per-feature cost (--features): our mapper alone, each feature
// (classification, compositing, jitter, clipping, shading, isosurfaces, geometry, skipping,
// pre-integration) by itself over the bare composite shader.

#include "BenchmarkBench.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourValues.h>
#include <vtkFloatArray.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkVolumeProperty.h>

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
// Per-feature cost: our mapper alone on the phantom at 1/2 voxel, each feature switched on
// by itself over the bare composite shader (transfer function, opacity-corrected, no jitter,
// clipping, shading or skipping), the settings taking turns (round robin) after a warm-up.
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
  int Iso = -1; // -1: composite; else the isosurface model
  int Refinement = 0;
  bool Geometry = false; // an opaque actor in the scene
  bool Skipping = false;
  bool PreIntegrated = false;
};

std::vector<Feature> Features()
{
  std::vector<Feature> f;
  auto add = [&](const std::string& name, const std::function<void(Feature&)>& set)
  {
    Feature x;
    x.Name = name;
    set(x);
    f.push_back(x);
  };
  add("bare (transfer function, opacity-corrected)", [](Feature&) {});
  add("grayscale classification",
    [](Feature& x) { x.Classification = vtkRayMarchVolumeMapper::GRAYSCALE; });
  add("lookup-table classification (256 entries, nearest)",
    [](Feature& x) { x.Classification = vtkRayMarchVolumeMapper::LOOKUP_TABLE; });
  add("first-order compositing", [](Feature& x) { x.FirstOrder = true; });
  add("jitter (blue noise)", [](Feature& x) { x.Jitter = true; });
  add("1 clipping plane, cutting nothing", [](Feature& x) { x.Planes = 1; });
  add("8 clipping planes, cutting nothing", [](Feature& x) { x.Planes = 8; });
  add("1 clipping plane, cutting half", [](Feature& x) { x.Planes = x.Cutting = 1; });
  add("8 clipping planes, cutting the corners", [](Feature& x) { x.Planes = 8, x.Cutting = true; });
  add("wedge clip (2 planes, a quarter removed)", [](Feature& x) { x.Planes = 2, x.Wedge = true; });
  add("shading (composite, VTK Phong)", [](Feature& x) { x.Shade = true; });
  add("isosurface, VTK model (unshaded)",
    [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE; });
  add("isosurface, VTK model, shaded",
    [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE, x.Shade = true; });
  add("isosurface, lab model", [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::LAB_ISOSURFACE; });
  add("isosurface, VTK model (unshaded) + 4 bisections",
    [](Feature& x) { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE, x.Refinement = 4; });
  add("isosurface, VTK model, shaded + 4 bisections",
    [](Feature& x)
    { x.Iso = vtkRayMarchVolumeMapper::VTK_ISOSURFACE, x.Shade = true, x.Refinement = 4; });
  add("opaque geometry (an actor behind the volume)", [](Feature& x) { x.Geometry = true; });
  add("empty-space skipping", [](Feature& x) { x.Skipping = true; });
  add("pre-integration", [](Feature& x) { x.PreIntegrated = true; });
  // The bare shader again, last in each round: how far the order and the machine's drift
  // move a setting by themselves.
  add("bare again (control, last in each round)", [](Feature&) {});
  return f;
}
} // namespace

void RunFeatures(Bench& bench, const Options& o, std::vector<Record>& records)
{
  const auto start = Clock::now();
  const int n = o.SweepPhantomSize;
  Scene scene = PhantomScene(n);
  const double* range = scene.Image->GetScalarRange();
  auto s = [&](double d) { return range[0] + d * (range[1] - range[0]); };
  // The isosurface settings: the iso scene's bone surface and lighting.
  scene.Property->SetAmbient(0.15);
  scene.Property->SetDiffuse(0.75);
  scene.Property->SetSpecular(0.25);
  scene.Property->SetSpecularPower(16);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, s(0.45));
  bench.Window->SetSize(o.Image, o.Image);
  bench.SetScene(scene);
  bench.Show(true);
  std::cout << "\n== features: " << scene.Description << ", " << o.Image << "x" << o.Image
            << ", 1/2 voxel, ours only\n";

  // The lookup table: the phantom's transfer function sampled at 256 densities.
  vtkNew<vtkFloatArray> table;
  table->SetNumberOfComponents(4);
  table->SetNumberOfTuples(256);
  for (int i = 0; i < 256; ++i)
  {
    double rgb[3];
    const double x = s((i + 0.5) / 256.0);
    scene.Property->GetRGBTransferFunction()->GetColor(x, rgb);
    const double a = scene.Property->GetScalarOpacity()->GetValue(x);
    table->SetTuple4(i, rgb[0], rgb[1], rgb[2], a);
  }
  bench.Ours->SetLookupTable(table);

  // The planes, in world coordinates (the volume's matrix is the identity).
  double b[6];
  scene.Image->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double half = 0.5 * (b[1] - b[0]);
  const double normals[8][3] = { { 1, 0, 0 },
    { 0, 1, 0 },
    { 0, 0, 1 },
    { -1, 0, 0 },
    { 0, -1, 0 },
    { 0, 0, -1 },
    { 1, 1, 1 },
    { -1, -1, -1 } };
  auto planes = [&](const Feature& f)
  {
    vtkNew<vtkPlaneCollection> collection;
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
  };
  std::vector<vtkSmartPointer<vtkPlaneCollection>> collections;

  // The opaque actor: a quad behind the volume, facing the camera, filling the view, so the
  // mapper copies the depth buffer and tests against it without a ray being cut short.
  vtkCamera* camera = bench.Renderer->GetActiveCamera();
  double eye[3], focal[3], up[3], direction[3], right[3];
  camera->GetPosition(eye);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(direction);
  vtkMath::Cross(direction, up, right);
  vtkMath::Normalize(right);
  const double radius = std::sqrt(3.0) * half;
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
  vtkNew<vtkActor> actor;
  actor->SetMapper(wallMapper);
  actor->GetProperty()->SetColor(0.2, 0.2, 0.6);
  actor->VisibilityOff();
  bench.Renderer->AddActor(actor);
  bench.Renderer->ResetCameraClippingRange();

  const std::vector<Feature> features = Features();
  for (const Feature& f : features)
  {
    collections.push_back(planes(f));
  }
  const double sampleDistanceInVoxels = 0.5;
  const double spacing = SmallestSpacing(scene.Image);
  auto apply = [&](size_t i)
  {
    const Feature& f = features[i];
    vtkRayMarchVolumeMapper* m = bench.Ours;
    m->SetSampleDistance(sampleDistanceInVoxels * spacing);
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
    m->SetBlendMode(
      f.Iso >= 0 ? vtkVolumeMapper::ISOSURFACE_BLEND : vtkVolumeMapper::COMPOSITE_BLEND);
    m->SetIsoSurfaceModel(f.Iso >= 0 ? f.Iso : vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
    m->SetIsoSurfaceRefinementSteps(f.Refinement);
    m->SetGradientStep(1.0);
    m->SetEmptySpaceSkipping(f.Skipping);
    m->SetPreIntegration(f.PreIntegrated);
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
    r.Scene = "features";
    r.Mapper = "raymarch";
    r.Series = features[i].Name;
    r.Jitter = features[i].Jitter;
    r.Compositing = features[i].FirstOrder
      ? "first-order"
      : (features[i].PreIntegrated ? "pre-integrated" : "corrected");
    r.SampleDistanceInVoxels = sampleDistanceInVoxels;
    r.SampleDistance = sampleDistanceInVoxels * spacing;
    r.GradientStepInVoxels = 1.0;
    r.VolumeSize = n;
    r.ImageSize = o.Image;
    r.Frames = o.Frames;
    SetTiming(r, t);
    records.push_back(r);
    std::cout << "   " << std::left << std::setw(52) << r.Series << std::right << std::setw(8)
              << Fixed(r.MedianMs, 1) << " ms  " << Fixed(r.MedianMs / bare.Median, 2)
              << " x bare\n";
  }
  apply(0);
  bench.Renderer->RemoveActor(actor);
  bench.Ours->SetClippingPlanes(static_cast<vtkPlaneCollection*>(nullptr));
  std::cout << "   (features: " << Fixed(Seconds(start), 0) << " s)\n";
}
} // namespace raymarchBenchmark
