// Unit tests of vtkRayMarchReferenceRenderer against answers worked out here from geometry and
// calculus, never from the renderer itself:
// - constant media: transmittance exp(-tau L) with L the chord the test computes (slab test
//   in its own frame, its own pixel rays for perspective and parallel cameras);
// - the analytic phantom: its bone core and bone plate (constant densities), clipped;
// - a linear ramp, whose optical depth has a closed form: the error at the default step,
//   and second-order convergence as the step shrinks;
// - grayscale, clipping (which side is kept), nearest interpolation;
// - the isosurface hit on the phantom's bone sphere (radius 0.15 of the grid) and the Phong
//   colour on the flat bone plate;
// - empty-space skipping changes nothing; bad input is refused with an error.
#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchReferenceRenderer.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkContourValues.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
using Vec3 = std::array<double, 3>;

Vec3 Add(const Vec3& a, const Vec3& b, double s = 1.0)
{
  return { a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2] };
}

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vec3 Normalized(const Vec3& a)
{
  const double len = std::sqrt(Dot(a, a));
  return { a[0] / len, a[1] / len, a[2] / len };
}

// Counts the errors an object reports, so that they neither print nor go unnoticed.
class ErrorObserver : public vtkCommand
{
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Errors;
      this->Message = data ? static_cast<const char*>(data) : "";
    }
  }
  int Errors = 0;
  std::string Message;
};

// An image of double point scalars v(i, j, k).
vtkSmartPointer<vtkImageData> MakeImage(const int dims[3],
  const double spacing[3],
  const double origin[3],
  const std::function<double(int, int, int)>& value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("v");
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        scalars->SetValue(id++, value(i, j, k));
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

vtkSmartPointer<vtkImageData> Phantom(int n, double spacing = 1.0, double origin = 0.0)
{
  vtkNew<vtkRayMarchPhantomSource> source;
  source->SetDimensions(n, n, n);
  source->SetSpacing(spacing, spacing, spacing);
  source->SetOrigin(origin, origin, origin);
  source->SetOutputScalarType(VTK_DOUBLE);
  source->Update();
  return source->GetOutput();
}

// The phantom's scalar for a normalized density (VTK_DOUBLE range [-1024, 3071]).
double PhantomScalar(double d)
{
  double range[2];
  vtkRayMarchPhantomSource::GetScalarRange(VTK_DOUBLE, range);
  return range[0] + d * (range[1] - range[0]);
}

// A property with a constant colour and the opacity function `opacity`.
vtkSmartPointer<vtkVolumeProperty> MakeProperty(const Vec3& color,
  vtkPiecewiseFunction* opacity,
  double unitDistance)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> colors;
  colors->AddRGBPoint(-1e6, color[0], color[1], color[2]);
  colors->AddRGBPoint(1e6, color[0], color[1], color[2]);
  property->SetColor(colors);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

vtkSmartPointer<vtkPiecewiseFunction> ConstantOpacity(double alpha)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(-1e6, alpha);
  f->AddPoint(1e6, alpha);
  return f;
}

// Opacity 0 below the scalar `edge`, `alpha` from it on (a step).
vtkSmartPointer<vtkPiecewiseFunction> StepOpacity(double edge, double alpha)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(-1e6, 0.0);
  f->AddPoint(edge - 1e-3, 0.0);
  f->AddPoint(edge, alpha);
  f->AddPoint(1e6, alpha);
  return f;
}

// Chord of the ray o + s d (s >= 0) through the box [lo, hi] in the box's own frame.
double Chord(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi)
{
  double s0 = 0.0, s1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      if (o[a] < lo[a] || o[a] > hi[a])
      {
        return 0.0;
      }
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    s0 = std::max(s0, ta);
    s1 = std::min(s1, tb);
  }
  return s1 > s0 ? (s1 - s0) * std::sqrt(Dot(d, d)) : 0.0;
}

// F(y) = integral_0^y -ln(1 - x) dx = (1 - y) ln(1 - y) + y.
double F(double y)
{
  return (1.0 - y) * std::log1p(-y) + y;
}

// The ramp: v = i on dims (33, 3, 3), spacing (0.5, 1, 1), origin 0; X = 16 along x.
constexpr int RampPoints = 33;
constexpr double RampSpacing = 0.5;
constexpr double RampLength = (RampPoints - 1) * RampSpacing;

vtkSmartPointer<vtkImageData> Ramp()
{
  const int dims[3] = { RampPoints, 3, 3 };
  const double spacing[3] = { RampSpacing, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  return MakeImage(dims, spacing, origin, [](int i, int, int) { return static_cast<double>(i); });
}

// Opacity alpha(v) = a v / 32: linear from 0 at the first point to a at the last.
vtkSmartPointer<vtkPiecewiseFunction> RampOpacity(double a)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(0.0, 0.0);
  f->AddPoint(RampPoints - 1.0, a);
  return f;
}

// Trace the ramp's centre line along +x, from x = -5 to x = 25 (world = model here).
void TraceRamp(vtkRayMarchReferenceRenderer* renderer, double rgba[4])
{
  const double p0[3] = { -5.0, 1.0, 1.0 }, p1[3] = { 25.0, 1.0, 1.0 };
  ASSERT_TRUE(renderer->TraceRay(p0, p1, rgba));
}
}

//------------------------------------------------------------------------------
// A uniform block, anisotropic spacing, rotated and translated by the volume matrix, seen by a
// perspective and by a parallel camera: every pixel's transmittance is exp(-tau L), L the
// chord of that pixel's ray (through the pixel's centre) that this test computes itself.
TEST(ReferenceRenderer, UniformBlockTransmittanceIsExpOfChord)
{
  const int dims[3] = { 9, 7, 5 };
  const double spacing[3] = { 1.5, 1.0, 2.0 };
  const double origin[3] = { -3.0, 2.0, 1.0 };
  auto image = MakeImage(dims, spacing, origin, [](int, int, int) { return 10.0; });
  const double alpha = 0.3, unit = 2.5;
  const Vec3 color{ 0.2, 0.6, 0.9 };
  auto property = MakeProperty(color, ConstantOpacity(alpha), unit);
  const double tau = -std::log(1.0 - alpha) / unit;

  // Rotation about z by 30 degrees, then about x by -20, then a translation.
  const double a = vtkMath::RadiansFromDegrees(30.0), b = vtkMath::RadiansFromDegrees(-20.0);
  const double rz[3][3] = {
    { std::cos(a), -std::sin(a), 0 }, { std::sin(a), std::cos(a), 0 }, { 0, 0, 1 }
  };
  const double rx[3][3] = {
    { 1, 0, 0 }, { 0, std::cos(b), -std::sin(b) }, { 0, std::sin(b), std::cos(b) }
  };
  double r[3][3];
  vtkMath::Multiply3x3(rx, rz, r);
  const Vec3 translation{ 5.0, -2.0, 3.0 };
  vtkNew<vtkMatrix4x4> matrix;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      matrix->SetElement(i, j, r[i][j]);
    }
    matrix->SetElement(i, 3, translation[i]);
  }
  // World -> model: p_model = R^T (p - t).
  auto toModel = [&](const Vec3& p, bool point)
  {
    const Vec3 q = point ? Add(p, translation, -1.0) : p;
    return Vec3{ r[0][0] * q[0] + r[1][0] * q[1] + r[2][0] * q[2],
      r[0][1] * q[0] + r[1][1] * q[1] + r[2][1] * q[2],
      r[0][2] * q[0] + r[1][2] * q[1] + r[2][2] * q[2] };
  };
  const Vec3 lo{ origin[0], origin[1], origin[2] };
  const Vec3 hi{ origin[0] + 8 * 1.5, origin[1] + 6 * 1.0, origin[2] + 4 * 2.0 };
  // The box centre in world coordinates.
  const Vec3 centreModel{ 0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]) };
  Vec3 centre{};
  for (int i = 0; i < 3; ++i)
  {
    centre[i] = translation[i] + r[i][0] * centreModel[0] + r[i][1] * centreModel[1] +
      r[i][2] * centreModel[2];
  }

  const int width = 13, height = 9;
  for (const bool parallel : { false, true })
  {
    vtkNew<vtkCamera> camera;
    const Vec3 position = Add(centre, Vec3{ 18.0, -24.0, 15.0 });
    camera->SetPosition(position.data());
    camera->SetFocalPoint(centre.data());
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(40.0);
    camera->SetClippingRange(1.0, 200.0);
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(5.0);

    vtkNew<vtkRayMarchReferenceRenderer> renderer;
    renderer->SetInputData(image);
    renderer->SetProperty(property);
    renderer->SetCamera(camera);
    renderer->SetVolumeMatrix(matrix);
    renderer->SetImageSize(width, height);
    ASSERT_TRUE(renderer->Render());
    const std::vector<float>& rgba = renderer->GetRGBA();
    ASSERT_EQ(rgba.size(), 4u * width * height);

    // The camera's frame: forward, right, up (orthogonalized), as a pinhole camera.
    const Vec3 forward = Normalized(Add(centre, position, -1.0));
    const Vec3 right = Normalized(Cross(forward, Vec3{ 0, 0, 1 }));
    const Vec3 up = Cross(right, forward);
    const double aspect = static_cast<double>(width) / height;
    const double tanHalf = std::tan(vtkMath::RadiansFromDegrees(20.0));
    int hits = 0, misses = 0;
    for (int j = 0; j < height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        const double x = 2.0 * (i + 0.5) / width - 1.0, y = 2.0 * (j + 0.5) / height - 1.0;
        Vec3 o, d;
        if (parallel)
        {
          o = Add(Add(position, up, 5.0 * y), right, 5.0 * aspect * x);
          d = forward;
        }
        else
        {
          o = position;
          d = Add(Add(forward, up, tanHalf * y), right, tanHalf * aspect * x);
        }
        const double chord = Chord(toModel(o, true), toModel(d, false), lo, hi);
        const double transmittance = std::exp(-tau * chord);
        const float* p = &rgba[4 * (static_cast<size_t>(j) * width + i)];
        EXPECT_NEAR(p[3], 1.0 - transmittance, 1e-6) << "pixel " << i << ", " << j;
        for (int c = 0; c < 3; ++c)
        {
          EXPECT_NEAR(p[c], color[c] * (1.0 - transmittance), 1e-6);
        }
        ++(chord > 0.0 ? hits : misses);
      }
    }
    // The view must contain both rays through the block and rays beside it.
    EXPECT_GT(hits, 15) << (parallel ? "parallel" : "perspective");
    EXPECT_GT(misses, 5) << (parallel ? "parallel" : "perspective");

    // The 8-bit image: the premultiplied colour over black, rounded to the nearest level.
    auto rgb = renderer->GetRGBImage();
    auto* bytes = static_cast<unsigned char*>(rgb->GetScalarPointer());
    for (size_t p = 0; p < static_cast<size_t>(width) * height; ++p)
    {
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_EQ(bytes[3 * p + c], static_cast<int>(std::lround(255.0 * rgba[4 * p + c])));
      }
    }
  }
}

//------------------------------------------------------------------------------
// The phantom's bone core (d = 1 for r < 0.08 of the grid) is a constant region: a ray
// through its centre, clipped by two planes to a 5-voxel slab inside it, sees exp(-tau 5)
// whatever the direction (with an opacity step at d = 0.9 nothing else can contribute).
TEST(ReferenceRenderer, PhantomBoneCoreClippedSlab)
{
  auto image = Phantom(81); // centre at index 40, core radius 6.4 voxels
  const double alpha = 0.4;
  auto property = MakeProperty({ 1.0, 1.0, 1.0 }, StepOpacity(PhantomScalar(0.9), alpha), 1.0);
  const double tau = -std::log(1.0 - alpha);
  const Vec3 centre{ 40.0, 40.0, 40.0 };
  const double halfSlab = 2.5;
  for (const Vec3& direction : { Vec3{ 1, 0, 0 }, Vec3{ 1, 1, 0 }, Vec3{ 1, -2, 3 } })
  {
    const Vec3 d = Normalized(direction);
    vtkNew<vtkPlane> front, back;
    front->SetOrigin(Add(centre, d, -halfSlab).data());
    front->SetNormal(d.data()); // keeps what lies beyond the front plane
    back->SetOrigin(Add(centre, d, halfSlab).data());
    back->SetNormal(-d[0], -d[1], -d[2]);
    vtkNew<vtkPlaneCollection> planes;
    planes->AddItem(front);
    planes->AddItem(back);
    vtkNew<vtkRayMarchReferenceRenderer> renderer;
    renderer->SetInputData(image);
    renderer->SetProperty(property);
    renderer->SetClippingPlanes(planes);
    double rgba[4], length = 0.0;
    const Vec3 p0 = Add(centre, d, -60.0), p1 = Add(centre, d, 60.0);
    ASSERT_TRUE(renderer->TraceRay(p0.data(), p1.data(), rgba, nullptr, &length));
    EXPECT_NEAR(length, 2.0 * halfSlab, 1e-9);
    EXPECT_NEAR(rgba[3], 1.0 - std::exp(-tau * 2.0 * halfSlab), 1e-6);
    EXPECT_NEAR(rgba[0], 1.0 - std::exp(-tau * 2.0 * halfSlab), 1e-6);
  }
}

//------------------------------------------------------------------------------
// A linear ramp of opacity, alpha(x) = a x / X: the optical depth has the closed form
// D = X / (a u) F(a). The default step (1/32 voxel) is within 1e-6 of it, the midpoint rule
// converges at second order (the error falls by about 4 when the step halves), and the
// emitted colour is c (1 - T) for a constant colour.
TEST(ReferenceRenderer, LinearRampConvergesToTheClosedForm)
{
  auto image = Ramp();
  const double a = 0.5, unit = 4.0;
  const Vec3 color{ 0.9, 0.4, 0.1 };
  auto property = MakeProperty(color, RampOpacity(a), unit);
  const double exact = std::exp(-RampLength / (a * unit) * F(a));
  ASSERT_GT(exact, 0.1);
  ASSERT_LT(exact, 0.5);

  vtkNew<vtkRayMarchReferenceRenderer> renderer;
  renderer->SetInputData(image);
  renderer->SetProperty(property);
  double rgba[4];
  TraceRamp(renderer, rgba);
  EXPECT_NEAR(1.0 - rgba[3], exact, 1e-6);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(rgba[c], color[c] * rgba[3], 1e-12);
  }

  std::vector<double> errors;
  for (double step : { 1.0, 0.5, 0.25, 0.125 })
  {
    renderer->SetSampleDistanceInVoxels(step);
    TraceRamp(renderer, rgba);
    errors.push_back(std::abs(1.0 - rgba[3] - exact));
  }
  for (size_t i = 0; i + 1 < errors.size(); ++i)
  {
    EXPECT_GT(errors[i + 1], 1e-12) << "too small to measure a rate";
    EXPECT_GT(errors[i] / errors[i + 1], 3.0) << "step " << i << ": not second order";
    EXPECT_LT(errors[i] / errors[i + 1], 5.0) << "step " << i << ": not second order";
  }
  EXPECT_LT(errors[0], 1e-3);

  // tau = alpha / u is linear along the ray: the midpoint rule is exact at any step, and
  // T = exp(-a X / (2 u)).
  renderer->SetExtinction(vtkRayMarchReferenceRenderer::LINEAR_EXTINCTION);
  for (double step : { 4.0, 1.0, 1.0 / 32 })
  {
    renderer->SetSampleDistanceInVoxels(step);
    TraceRamp(renderer, rgba);
    EXPECT_NEAR(1.0 - rgba[3], std::exp(-a * RampLength / (2.0 * unit)), 1e-12);
  }
}

//------------------------------------------------------------------------------
// Clipping planes keep the side their normal points to, exactly where they are.
TEST(ReferenceRenderer, ClippingKeepsTheSideTheNormalPointsTo)
{
  auto image = Ramp();
  const double a = 0.5, unit = 4.0, xc = 6.0;
  auto property = MakeProperty({ 1, 1, 1 }, RampOpacity(a), unit);
  const double scale = RampLength / (a * unit);
  const double before = scale * F(a * xc / RampLength); // x in [0, xc]
  const double after = scale * F(a) - before;           // x in [xc, X]

  struct Case
  {
    Vec3 Origin, Normal;
    double Depth; // expected optical depth; < 0: the ray is removed
  };
  const Case cases[] = { { { xc, 0, 0 }, { 1, 0, 0 }, after },
    { { xc, 0, 0 }, { -1, 0, 0 }, before },
    { { xc, 1, 1 }, { 1, 1, 0 }, after },         // oblique, through the same point of the ray
    { { xc, 1, 1 }, { -1, 0.5, -2 }, before },    // oblique, the other side
    { { 0, 0.5, 0 }, { 0, 1, 0 }, scale * F(a) }, // parallel to the ray, ray kept
    { { 0, 2.0, 0 }, { 0, 1, 0 }, -1.0 } };       // parallel to the ray, ray removed
  for (const Case& c : cases)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(c.Origin.data());
    plane->SetNormal(c.Normal.data());
    vtkNew<vtkPlaneCollection> planes;
    planes->AddItem(plane);
    vtkNew<vtkRayMarchReferenceRenderer> renderer;
    renderer->SetInputData(image);
    renderer->SetProperty(property);
    renderer->SetClippingPlanes(planes);
    double rgba[4];
    TraceRamp(renderer, rgba);
    if (c.Depth < 0.0)
    {
      EXPECT_EQ(rgba[3], 0.0);
    }
    else
    {
      EXPECT_NEAR(1.0 - rgba[3], std::exp(-c.Depth), 1e-6)
        << "normal " << c.Normal[0] << " " << c.Normal[1] << " " << c.Normal[2];
    }
  }
}

//------------------------------------------------------------------------------
// Grayscale on the phantom's bone plate (d = 0.5 for 0.70 <= v <= 0.72), along the grid line
// v = 0.71, w = 0.5, clipped to x in [30, 70] (inside the body): alpha = d = 0.5 per unit
// distance, so T = 0.5^(40 / u), A = 1 - T and every colour channel d A = 0.5 A. Rendered
// through a 1 x 1 perspective camera looking down that line.
TEST(ReferenceRenderer, GrayscaleOnThePhantomPlate)
{
  auto image = Phantom(101);
  vtkNew<vtkPlane> left, right;
  left->SetOrigin(30, 0, 0);
  left->SetNormal(1, 0, 0);
  right->SetOrigin(70, 0, 0);
  right->SetNormal(-1, 0, 0);
  vtkNew<vtkPlaneCollection> planes;
  planes->AddItem(left);
  planes->AddItem(right);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(-50, 71, 50);
  camera->SetFocalPoint(50, 71, 50);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(1, 500);
  const double unit = 10.0;
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacityUnitDistance(unit);
  property->SetInterpolationTypeToLinear();

  vtkNew<vtkRayMarchReferenceRenderer> renderer;
  renderer->SetInputData(image);
  renderer->SetProperty(property);
  renderer->SetClassification(vtkRayMarchReferenceRenderer::GRAYSCALE);
  renderer->SetClippingPlanes(planes);
  renderer->SetCamera(camera);
  renderer->SetImageSize(1, 1);
  ASSERT_TRUE(renderer->Render());
  const double transmittance = std::pow(0.5, 40.0 / unit);
  const std::vector<float>& rgba = renderer->GetRGBA();
  EXPECT_NEAR(rgba[3], 1.0 - transmittance, 1e-6);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(rgba[c], 0.5 * (1.0 - transmittance), 1e-6);
  }
  EXPECT_NEAR(renderer->GetRayLengths()[0], 40.0, 1e-9);

  // Without a property grayscale still renders (unit distance 1): T = 0.5^40.
  renderer->SetProperty(nullptr);
  ASSERT_TRUE(renderer->Render());
  // (The ray stops once T < 1e-6; the float output adds up to 6e-8.)
  EXPECT_NEAR(renderer->GetRGBA()[3], 1.0 - std::pow(0.5, 40.0), 1.1e-6);
}

//------------------------------------------------------------------------------
// Nearest interpolation: the ramp becomes steps of one voxel centred on the points; the 1/32
// voxel segments meet every step edge (i + 1/2), so the sum is exact:
// D = sum_i tau(alpha(i)) w_i s, w_i = 1/2 at the two ends and 1 elsewhere.
TEST(ReferenceRenderer, NearestInterpolationIsPiecewiseConstant)
{
  auto image = Ramp();
  const double a = 0.6, unit = 3.0;
  auto property = MakeProperty({ 1, 1, 1 }, RampOpacity(a), unit);
  property->SetInterpolationTypeToNearest();
  double depth = 0.0;
  for (int i = 0; i < RampPoints; ++i)
  {
    const double alpha = a * i / (RampPoints - 1.0);
    const double w = (i == 0 || i == RampPoints - 1) ? 0.5 : 1.0;
    depth += -std::log(1.0 - alpha) / unit * w * RampSpacing;
  }
  vtkNew<vtkRayMarchReferenceRenderer> renderer;
  renderer->SetInputData(image);
  renderer->SetProperty(property);
  double rgba[4];
  TraceRamp(renderer, rgba);
  EXPECT_NEAR(1.0 - rgba[3], std::exp(-depth), 1e-9);
}

//------------------------------------------------------------------------------
// Whether the ray from 40 units out along d towards the phantom's centre (0, 0, 0) (81 points
// of `spacing`: 40 spacings = 1 normalized unit) meets the bone sphere before anything else
// denser than the iso value: the plate (y from 0.2 to 0.22 normalized, above the centre) and
// the rod (x = y = -0.2 normalized, along z, radius 0.015), with two voxels of margin.
bool ReachesTheSphereFirst(const Vec3& d, double radius, double spacing)
{
  const double unit = 40.0 * spacing; // one normalized length
  if (d[1] * 40.0 > (0.2 * unit - 2.0 * spacing))
  {
    return false; // starts above the plate's lower face: would cross the plate
  }
  // Distance in the xy plane from the rod's axis to the segment s (dx, dy), s in [r, 40].
  const double rx = -0.2 * unit, ry = -0.2 * unit;
  const double len2 = d[0] * d[0] + d[1] * d[1];
  double s = len2 > 0.0 ? (rx * d[0] + ry * d[1]) / len2 : radius;
  s = std::min(std::max(s, radius), 40.0);
  const double dist = std::hypot(s * d[0] - rx, s * d[1] - ry);
  return dist > 0.015 * unit + 2.0 * spacing;
}

// Along axis ray `axis` (0: +x, 1: -x, 2: +y, ...) of the 81^3 phantom, where the linear
// interpolation between grid points first falls below `iso` going out from the centre, in
// voxels from the centre: from the model's own DensityAt at the grid points.
double AxisCrossing(int axis, double iso)
{
  const int a = axis / 2, sign = (axis % 2) ? -1 : 1;
  auto density = [&](int k)
  {
    double u[3] = { 0.5, 0.5, 0.5 };
    u[a] = vtkRayMarchPhantomSource::NormalizedCoordinate(40 + sign * k, 81);
    return vtkRayMarchPhantomSource::DensityAt(u[0], u[1], u[2]);
  };
  for (int k = 1; k <= 40; ++k)
  {
    const double inside = density(k - 1), outside = density(k);
    if (inside >= iso && outside < iso)
    {
      return (k - 1) + (inside - iso) / (inside - outside);
    }
  }
  return -1.0;
}

//------------------------------------------------------------------------------
// The isosurface between the phantom's tissue (0.15) and its bone sphere (0.6, radius 0.15 of
// the grid = 12 voxels of 0.5 = 6 units): rays from every side towards the centre hit within a
// cell diagonal of the analytic sphere; along a grid line the field is linear between the
// last bone point and the first tissue point (about 12 voxels out, as DensityAt classifies
// the grid points), so the hit lies exactly where that line crosses the iso value. Both
// isosurface models hit there.
TEST(ReferenceRenderer, IsosurfaceHitsTheBoneSphere)
{
  const double spacing = 0.5;
  auto image = Phantom(81, spacing, -20.0); // centre (0, 0, 0)
  const double radius = vtkRayMarchPhantomSource::BoneSphereRadius() * 80 * spacing;
  const double isoDensity =
    0.5 * (vtkRayMarchPhantomSource::TissueDensity() + vtkRayMarchPhantomSource::BoneDensity());
  for (const int model :
    { vtkRayMarchReferenceRenderer::VTK_ISOSURFACE, vtkRayMarchReferenceRenderer::LAB_ISOSURFACE })
  {
    // VTK's model composites the opacity at the iso value (1: the first hit ends the ray);
    // the lab's composites what lies before the hit, so that is made transparent.
    const bool lab = model == vtkRayMarchReferenceRenderer::LAB_ISOSURFACE;
    auto property = MakeProperty({ 0.9, 0.8, 0.7 },
      lab ? StepOpacity(PhantomScalar(isoDensity + 0.05), 1.0) : ConstantOpacity(1.0),
      1.0);
    property->GetIsoSurfaceValues()->SetValue(0, PhantomScalar(isoDensity));
    vtkNew<vtkRayMarchReferenceRenderer> renderer;
    renderer->SetInputData(image);
    renderer->SetProperty(property);
    renderer->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
    renderer->SetIsoSurfaceModel(model);
    // Directions on a spiral over the sphere, and the six axes.
    std::vector<Vec3> directions = {
      { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 }
    };
    const int spiral = 60;
    for (int i = 0; i < spiral; ++i)
    {
      const double z = 1.0 - 2.0 * (i + 0.5) / spiral;
      const double phi = i * 2.399963229728653; // the golden angle
      const double s = std::sqrt(1.0 - z * z);
      directions.push_back({ s * std::cos(phi), s * std::sin(phi), z });
    }
    int tested = 0;
    for (size_t i = 0; i < directions.size(); ++i)
    {
      const Vec3 d = Normalized(directions[i]);
      if (!ReachesTheSphereFirst(d, radius, spacing))
      {
        continue;
      }
      ++tested;
      const Vec3 p0 = Add(Vec3{ 0, 0, 0 }, d, 40.0), p1 = Add(Vec3{ 0, 0, 0 }, d, -40.0);
      double rgba[4], hit[3];
      ASSERT_TRUE(renderer->TraceRay(p0.data(), p1.data(), rgba, hit));
      ASSERT_TRUE(std::isfinite(hit[0])) << "no hit along direction " << i;
      const double r =
        std::sqrt(Dot(Vec3{ hit[0], hit[1], hit[2] }, Vec3{ hit[0], hit[1], hit[2] }));
      EXPECT_NEAR(r, radius, std::sqrt(3.0) * spacing) << "direction " << i;
      // The hit lies on the ray, on the side the ray comes from.
      EXPECT_GT(Dot(Vec3{ hit[0], hit[1], hit[2] }, d), 0.0);
      EXPECT_NEAR(rgba[3], 1.0, 1e-12);
      if (i < 6)
      {
        EXPECT_NEAR(r, AxisCrossing(static_cast<int>(i), isoDensity) * spacing, 1e-6)
          << "axis " << i;
        if (lab)
        {
          // Facing the light (the gradient is along the axis by symmetry): the colour at the
          // threshold, unattenuated (nothing in front is opaque).
          EXPECT_NEAR(rgba[0], 0.9, 1e-9);
          EXPECT_NEAR(rgba[1], 0.8, 1e-9);
          EXPECT_NEAR(rgba[2], 0.7, 1e-9);
        }
      }
    }
    EXPECT_GE(tested, 30);
  }
}

//------------------------------------------------------------------------------
// A step of opacity at d = 0.87: along the phantom's axes only the bone core (d = 1) lies
// above it, and on a grid line the field is linear between grid points, so the opaque chord
// runs between the two points where the line crosses 0.87 (found from DensityAt), 0.325 voxel
// beyond the last core points: not on a segment boundary. With the segments split at the
// function's nodes the step is integrated exactly, T = exp(-tau chord); without, the step
// falls inside a segment and the chord is off by a fraction of a segment at each end.
TEST(ReferenceRenderer, StepTransferFunctionIsIntegratedExactly)
{
  auto image = Phantom(81);
  const double alpha = 0.1, edge = 0.87;
  auto property = MakeProperty({ 1.0, 1.0, 1.0 }, StepOpacity(PhantomScalar(edge), alpha), 1.0);
  const double tau = -std::log(1.0 - alpha);
  vtkNew<vtkRayMarchReferenceRenderer> renderer;
  renderer->SetInputData(image);
  renderer->SetProperty(property);
  for (int a = 0; a < 3; ++a)
  {
    const double chord = AxisCrossing(2 * a, edge) + AxisCrossing(2 * a + 1, edge);
    ASSERT_GT(chord, 10.0); // the core is about 13 voxels across
    Vec3 p0{ 40.0, 40.0, 40.0 }, p1 = p0;
    p0[a] -= 60.0;
    p1[a] += 60.0;
    double rgba[4];
    renderer->SplitAtTransferFunctionNodesOn();
    ASSERT_TRUE(renderer->TraceRay(p0.data(), p1.data(), rgba));
    EXPECT_NEAR(1.0 - rgba[3], std::exp(-tau * chord), 1e-6) << "axis " << a;
    renderer->SplitAtTransferFunctionNodesOff();
    ASSERT_TRUE(renderer->TraceRay(p0.data(), p1.data(), rgba));
    EXPECT_GT(std::abs(1.0 - rgba[3] - std::exp(-tau * chord)), 1e-5) << "axis " << a;
  }
}

//------------------------------------------------------------------------------
// Phong with the headlight on a flat surface: the top face of the phantom's bone plate has the
// normal +y (the field depends on y alone near the centre of the plate), and a ray coming in
// at the angle theta from +y has N.L = cos(theta), so
// rgb = clamp(ka c + kd cos(theta) c + ks cos(theta)^p).
TEST(ReferenceRenderer, IsosurfacePhongOnThePlate)
{
  auto image = Phantom(101);
  const Vec3 color{ 0.8, 0.5, 0.3 };
  auto property = MakeProperty(color, ConstantOpacity(1.0), 1.0);
  const double ka = 0.1, kd = 0.6, ks = 0.3, power = 10.0;
  property->ShadeOn();
  property->SetAmbient(ka);
  property->SetDiffuse(kd);
  property->SetSpecular(ks);
  property->SetSpecularPower(power);
  // Between the plate (0.5 at v = 0.72, index 72) and the tissue above it (0.15 at 73).
  const double iso = 0.4;
  property->GetIsoSurfaceValues()->SetValue(0, PhantomScalar(iso));
  const double yHit = 72.0 + (0.5 - iso) / (0.5 - 0.15);
  const Vec3 target{ 50.0, yHit, 50.0 };

  vtkNew<vtkRayMarchReferenceRenderer> renderer;
  renderer->SetInputData(image);
  renderer->SetProperty(property);
  renderer->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  for (double degrees : { 0.0, 30.0, 60.0 })
  {
    const double theta = vtkMath::RadiansFromDegrees(degrees);
    const Vec3 toLight{ std::sin(theta), std::cos(theta), 0.0 };
    const Vec3 p0 = Add(target, toLight, 60.0), p1 = Add(target, toLight, -60.0);
    double rgba[4], hit[3];
    ASSERT_TRUE(renderer->TraceRay(p0.data(), p1.data(), rgba, hit));
    EXPECT_NEAR(hit[0], target[0], 1e-6);
    EXPECT_NEAR(hit[1], target[1], 1e-6);
    EXPECT_NEAR(hit[2], target[2], 1e-6);
    const double c = std::cos(theta);
    for (int ch = 0; ch < 3; ++ch)
    {
      const double expected =
        std::min(1.0, ka * color[ch] + kd * c * color[ch] + ks * std::pow(c, power));
      EXPECT_NEAR(rgba[ch], expected, 1e-6) << degrees << " degrees, channel " << ch;
    }
    EXPECT_NEAR(rgba[3], 1.0, 1e-12);
  }
}

//------------------------------------------------------------------------------
// Renders of the phantom converge as the step shrinks: each halving brings the image closer
// to the one at 1/64 voxel.
TEST(ReferenceRenderer, PhantomImageConvergesAsTheStepShrinks)
{
  auto image = Phantom(33);
  auto s = [](double d) { return PhantomScalar(d); };
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(s(0.0), 0.0);
  opacity->AddPoint(s(0.1), 0.0);
  opacity->AddPoint(s(0.15), 0.05);
  opacity->AddPoint(s(0.6), 0.3);
  opacity->AddPoint(s(1.0), 0.6);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(s(0.0), 0.0, 0.0, 0.0);
  color->AddRGBPoint(s(0.15), 0.8, 0.3, 0.2);
  color->AddRGBPoint(s(1.0), 1.0, 1.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkCamera> camera;
  camera->SetPosition(16 + 40, 16 - 50, 16 + 30);
  camera->SetFocalPoint(16, 16, 16);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(35);
  camera->SetClippingRange(10, 200);

  vtkNew<vtkRayMarchReferenceRenderer> renderer;
  renderer->SetInputData(image);
  renderer->SetProperty(property);
  renderer->SetCamera(camera);
  renderer->SetImageSize(20, 20);
  renderer->SetSampleDistanceInVoxels(1.0 / 64);
  ASSERT_TRUE(renderer->Render());
  const std::vector<float> fine = renderer->GetRGBA();
  double previous = std::numeric_limits<double>::infinity();
  for (double step : { 2.0, 1.0, 0.5, 0.25 })
  {
    renderer->SetSampleDistanceInVoxels(step);
    ASSERT_TRUE(renderer->Render());
    double largest = 0.0;
    for (size_t i = 0; i < fine.size(); ++i)
    {
      largest = std::max(largest, static_cast<double>(std::abs(renderer->GetRGBA()[i] - fine[i])));
    }
    EXPECT_LT(largest, previous) << "step " << step;
    previous = largest;
  }
  EXPECT_LT(previous, 2e-3);
}

//------------------------------------------------------------------------------
// Empty-space skipping only saves time: the image is the same with it off, for every mode.
TEST(ReferenceRenderer, EmptySpaceSkippingChangesNothing)
{
  auto image = Phantom(33);
  auto property = MakeProperty({ 0.9, 0.6, 0.4 }, StepOpacity(PhantomScalar(0.1), 0.3), 1.0);
  property->GetIsoSurfaceValues()->SetValue(0, PhantomScalar(0.4));
  vtkNew<vtkCamera> camera;
  camera->SetPosition(16 - 30, 16 - 45, 16 + 35);
  camera->SetFocalPoint(16, 16, 16);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(10, 200);
  struct Mode
  {
    int Blend, Model, Classification;
  };
  const Mode modes[] = {
    { vtkVolumeMapper::COMPOSITE_BLEND, 0, vtkRayMarchReferenceRenderer::TRANSFER_FUNCTION },
    { vtkVolumeMapper::COMPOSITE_BLEND, 0, vtkRayMarchReferenceRenderer::GRAYSCALE },
    { vtkVolumeMapper::ISOSURFACE_BLEND,
      vtkRayMarchReferenceRenderer::VTK_ISOSURFACE,
      vtkRayMarchReferenceRenderer::TRANSFER_FUNCTION },
    { vtkVolumeMapper::ISOSURFACE_BLEND,
      vtkRayMarchReferenceRenderer::LAB_ISOSURFACE,
      vtkRayMarchReferenceRenderer::TRANSFER_FUNCTION },
  };
  for (const Mode& mode : modes)
  {
    vtkNew<vtkRayMarchReferenceRenderer> renderer;
    renderer->SetInputData(image);
    renderer->SetProperty(property);
    renderer->SetCamera(camera);
    renderer->SetImageSize(24, 24);
    renderer->SetSampleDistanceInVoxels(0.25);
    renderer->SetBlendMode(mode.Blend);
    renderer->SetIsoSurfaceModel(mode.Model);
    renderer->SetClassification(mode.Classification);
    renderer->EmptySpaceSkippingOff();
    ASSERT_TRUE(renderer->Render());
    const std::vector<float> full = renderer->GetRGBA();
    const double fullSamples = renderer->GetNumberOfSamples();
    renderer->EmptySpaceSkippingOn();
    ASSERT_TRUE(renderer->Render());
    double largest = 0.0, coverage = 0.0;
    for (size_t i = 0; i < full.size(); ++i)
    {
      largest = std::max(largest, static_cast<double>(std::abs(renderer->GetRGBA()[i] - full[i])));
      coverage += full[i] > 0.0f ? 1.0 : 0.0;
    }
    EXPECT_LT(largest, 1e-6) << "blend " << mode.Blend << ", model " << mode.Model;
    EXPECT_GT(coverage, 0.1 * full.size()) << "the scene must cover the image";
    EXPECT_LT(renderer->GetNumberOfSamples(), fullSamples) << "skipping saved nothing";
  }
}

//------------------------------------------------------------------------------
// LinearScalarStepInVoxels L integrates the straight line between the data's values at points L
// apart along the ray. A tent v = max(0, 1 - |x - 4|) on x in [0, 8] (one voxel = 1) under a
// step opacity alpha = 1/2 from v = 1/2 on, along the x axis from the entry at x = 0:
// - the data itself is above 1/2 on [3.5, 4.5]: chord 1;
// - L = 2 (samples 0, 2, 4, 6, 8 read 0, 0, 1, 0, 0): the line is above 1/2 on [3, 5], chord 2;
// - L = 4 (0, 4, 8 read 0, 1, 0): above 1/2 on [2, 6], chord 4;
// - L = 3 (0, 3, 6 and the end 8 all read 0) and L = 8: the line is 0, nothing is seen.
// On the ramp, linear along x, the line is the data: the transmittance does not change.
TEST(ReferenceRenderer, LinearScalarStepIntegratesTheLineBetweenSamples)
{
  const int dims[3] = { 9, 3, 3 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  auto tent = MakeImage(
    dims, spacing, origin, [](int i, int, int) { return std::max(0.0, 1.0 - std::abs(i - 4.0)); });
  const double alpha = 0.5;
  vtkNew<vtkPiecewiseFunction> step; // StepOpacity's 1e-3 wide edge would shift the chords
  step->AddPoint(-1.0, 0.0);
  step->AddPoint(0.5 - 1e-9, 0.0);
  step->AddPoint(0.5, alpha);
  step->AddPoint(2.0, alpha);
  auto property = MakeProperty({ 1.0, 1.0, 1.0 }, step, 1.0);
  const double tau = -std::log(1.0 - alpha);
  vtkNew<vtkRayMarchReferenceRenderer> renderer;
  renderer->SetInputData(tent);
  renderer->SetProperty(property);
  const double p0[3] = { -5.0, 1.0, 1.0 }, p1[3] = { 13.0, 1.0, 1.0 };
  const std::pair<double, double> cases[] = {
    { 0.0, 1.0 }, { 2.0, 2.0 }, { 4.0, 4.0 }, { 3.0, 0.0 }, { 8.0, 0.0 }
  };
  for (const auto& [step, chord] : cases)
  {
    renderer->SetLinearScalarStepInVoxels(step);
    double rgba[4];
    ASSERT_TRUE(renderer->TraceRay(p0, p1, rgba));
    EXPECT_NEAR(1.0 - rgba[3], std::exp(-tau * chord), 1e-6) << "L = " << step;
  }

  vtkNew<vtkRayMarchReferenceRenderer> ramp;
  ramp->SetInputData(Ramp());
  ramp->SetProperty(MakeProperty({ 0.9, 0.4, 0.1 }, RampOpacity(0.5), 4.0));
  double data[4], line[4];
  TraceRamp(ramp, data);
  ramp->SetLinearScalarStepInVoxels(4.0); // voxels of 0.5: samples 2 apart on the 16 long ray
  TraceRamp(ramp, line);
  for (int c = 0; c < 4; ++c)
  {
    EXPECT_NEAR(line[c], data[c], 1e-12) << "channel " << c;
  }
}

//------------------------------------------------------------------------------
// Bad input is refused with an error, never a crash.
TEST(ReferenceRenderer, BadInputIsRefused)
{
  auto image = Phantom(9);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkCamera> camera;
  auto expectError = [&](vtkRayMarchReferenceRenderer* renderer, const char* what)
  {
    vtkNew<ErrorObserver> observer;
    renderer->AddObserver(vtkCommand::ErrorEvent, observer);
    EXPECT_FALSE(renderer->Render()) << what;
    EXPECT_EQ(observer->Errors, 1) << what;
  };
  auto fresh = [&]()
  {
    auto renderer = vtkSmartPointer<vtkRayMarchReferenceRenderer>::New();
    renderer->SetInputData(image);
    renderer->SetProperty(property);
    renderer->SetCamera(camera);
    renderer->SetImageSize(4, 4);
    return renderer;
  };

  auto r = fresh();
  r->SetInputData(nullptr);
  expectError(r, "no input");

  r = fresh();
  r->SetProperty(nullptr);
  expectError(r, "no property");

  r = fresh();
  r->SetCamera(nullptr);
  expectError(r, "no camera");

  r = fresh();
  r->SetImageSize(0, 4);
  expectError(r, "zero width");

  r = fresh();
  r->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  expectError(r, "unsupported blend");

  vtkNew<vtkImageData> empty;
  r = fresh();
  r->SetInputData(empty);
  expectError(r, "empty image");

  vtkNew<vtkImageData> threeComponents;
  threeComponents->SetDimensions(4, 4, 4);
  threeComponents->AllocateScalars(VTK_FLOAT, 3);
  r = fresh();
  r->SetInputData(threeComponents);
  expectError(r, "three components");

  vtkNew<vtkImageData> cells;
  cells->SetDimensions(4, 4, 4);
  vtkNew<vtkDoubleArray> cellScalars;
  cellScalars->SetNumberOfTuples(27);
  cellScalars->FillValue(1.0);
  cells->GetCellData()->SetScalars(cellScalars);
  r = fresh();
  r->SetInputData(cells);
  expectError(r, "cell scalars");

  vtkNew<vtkImageData> flat;
  flat->SetDimensions(4, 4, 4);
  flat->SetSpacing(1, 0, 1);
  flat->AllocateScalars(VTK_FLOAT, 1);
  r = fresh();
  r->SetInputData(flat);
  expectError(r, "zero spacing");

  // And with good input it renders.
  r = fresh();
  EXPECT_TRUE(r->Render());
}
