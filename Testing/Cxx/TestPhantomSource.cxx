// Unit tests of vtkRayMarchPhantomSource: the output follows the settings, its scalar range is
// the documented one for every type (so normalizing by the data's range gives back the
// density), known analytic points land in the lab's bands, the volume is deterministic, and
// bad settings are refused with an error rather than a crash.
#include "RayMarchTestNames.h"
#include "vtkRayMarchPhantomSource.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkType.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace
{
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

// The ranges the requirements give for each type (d = 0 -> first, d = 1 -> second).
struct TypeCase
{
  int Type;
  double Min;
  double Max;
  bool Integral;
};

const std::vector<TypeCase>& SupportedTypes()
{
  static const std::vector<TypeCase> cases = { { VTK_UNSIGNED_CHAR, 0, 255, true },
    { VTK_CHAR, -128, 127, true },
    { VTK_SHORT, -1024, 3071, true },
    { VTK_UNSIGNED_SHORT, 0, 4095, true },
    { VTK_INT, -1024, 3071, true },
    { VTK_FLOAT, -1024, 3071, false },
    { VTK_DOUBLE, -1024, 3071, false } };
  return cases;
}

std::string TypeName(const testing::TestParamInfo<TypeCase>& info)
{
  return raymarch_test::ScalarTypeTestName(info.param.Type);
}

// The lab's bands on the normalized density.
const double MuscleLow = 0.25;
const double BoneLow = 0.28;

vtkSmartPointer<vtkRayMarchPhantomSource> MakeSource(int nx, int ny, int nz, int type)
{
  auto source = vtkSmartPointer<vtkRayMarchPhantomSource>::New();
  source->SetDimensions(nx, ny, nz);
  source->SetOutputScalarType(type);
  return source;
}

vtkDataArray* Density(vtkImageData* image)
{
  return image ? image->GetPointData()->GetArray("density") : nullptr;
}

// The scalar at grid point (i, j, k) of a whole-extent output.
double ValueAt(vtkImageData* image, int i, int j, int k)
{
  int ijk[3] = { i, j, k };
  return Density(image)->GetComponent(image->ComputePointId(ijk), 0);
}

// Normalization by the data's scalar range, as the mapper does it.
double Normalize(double s, const double range[2])
{
  return (s - range[0]) / (range[1] - range[0]);
}

// The grid index whose normalized coordinate (i / (n - 1)) is nearest to u.
int NearestIndex(double u, int n)
{
  return static_cast<int>(std::lround(u * (n - 1)));
}

class PhantomSourceTypes : public testing::TestWithParam<TypeCase>
{
};
}

//------------------------------------------------------------------------------
TEST(PhantomSource, Defaults)
{
  vtkNew<vtkRayMarchPhantomSource> source;
  EXPECT_EQ(source->GetNumberOfInputPorts(), 0);
  int* dims = source->GetDimensions();
  EXPECT_EQ(dims[0], 64);
  EXPECT_EQ(dims[1], 64);
  EXPECT_EQ(dims[2], 64);
  double* spacing = source->GetSpacing();
  double* origin = source->GetOrigin();
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_EQ(spacing[a], 1.0);
    EXPECT_EQ(origin[a], 0.0);
  }
  EXPECT_EQ(source->GetOutputScalarType(), VTK_SHORT);

  std::ostringstream os;
  source->Print(os);
  EXPECT_NE(os.str().find("Dimensions"), std::string::npos);
  EXPECT_NE(os.str().find("OutputScalarType"), std::string::npos);
}

//------------------------------------------------------------------------------
TEST(PhantomSource, ScalarTypeSupportAndRanges)
{
  for (const TypeCase& tc : SupportedTypes())
  {
    EXPECT_TRUE(vtkRayMarchPhantomSource::IsSupportedScalarType(tc.Type)) << tc.Type;
    double range[2] = { 0, 0 };
    vtkRayMarchPhantomSource::GetScalarRange(tc.Type, range);
    EXPECT_EQ(range[0], tc.Min) << tc.Type;
    EXPECT_EQ(range[1], tc.Max) << tc.Type;
  }
  for (int type : { VTK_BIT,
         VTK_LONG_LONG,
         VTK_UNSIGNED_LONG_LONG,
         VTK_LONG,
         VTK_UNSIGNED_INT,
         VTK_SIGNED_CHAR,
         VTK_ID_TYPE,
         VTK_STRING,
         12345 })
  {
    EXPECT_FALSE(vtkRayMarchPhantomSource::IsSupportedScalarType(type)) << type;
    double range[2] = { 0, 0 };
    vtkRayMarchPhantomSource::GetScalarRange(type, range);
    EXPECT_GT(range[0], range[1]) << "an unsupported type has no range: " << type;
  }
}

//------------------------------------------------------------------------------
TEST(PhantomSource, AnalyticModel)
{
  using P = vtkRayMarchPhantomSource;
  const double c = 0.5;
  EXPECT_EQ(P::Center(), c);

  // Centre: bone core. Corners and the faces' centres beyond the semi-axes: air.
  EXPECT_EQ(P::DensityAt(c, c, c), 1.0);
  for (int corner = 0; corner < 8; ++corner)
  {
    EXPECT_EQ(P::DensityAt(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1), 0.0);
  }
  EXPECT_EQ(P::DensityAt(c + 0.46, c, c), 0.0);
  EXPECT_EQ(P::DensityAt(c, c - 0.41, c), 0.0);
  EXPECT_EQ(P::DensityAt(c, c, c + 0.46), 0.0);

  // The semi-axes: (0.45, 0.40, 0.45).
  EXPECT_EQ(P::BodySemiAxisX(), 0.45);
  EXPECT_EQ(P::BodySemiAxisY(), 0.40);
  EXPECT_EQ(P::BodySemiAxisZ(), 0.45);
  EXPECT_GT(P::DensityAt(c + 0.44, c, c), 0.0);
  EXPECT_GT(P::DensityAt(c, c + 0.39, c), 0.0);
  EXPECT_GT(P::DensityAt(c, c, c - 0.44), 0.0);

  // Along +x (away from the rod and the plate): core, bone, tissue, shell, tissue, air.
  const double expected[][2] = { { 0.0, 1.0 },
    { 0.07, 1.0 },
    { 0.09, 0.6 },
    { 0.14, 0.6 },
    { 0.2, 0.15 },
    { 0.26, 0.265 },
    { 0.31, 0.265 },
    { 0.35, 0.15 },
    { 0.44, 0.15 },
    { 0.451, 0.0 } };
  for (const auto& e : expected)
  {
    EXPECT_DOUBLE_EQ(P::DensityAt(c + e[0], c, c), e[1]) << "r = " << e[0];
    EXPECT_DOUBLE_EQ(P::DensityAt(c, c, c - e[0]), e[1]) << "r = " << e[0];
  }

  // Each region's density lies in its band.
  EXPECT_LT(P::TissueDensity(), MuscleLow);
  EXPECT_GT(P::TissueDensity(), 0.0);
  EXPECT_GE(P::MuscleDensity(), MuscleLow);
  EXPECT_LT(P::MuscleDensity(), BoneLow);
  EXPECT_GE(P::BoneDensity(), BoneLow);
  EXPECT_GE(P::PlateDensity(), BoneLow);
  EXPECT_GE(P::RodDensity(), BoneLow);
  EXPECT_EQ(P::MuscleBandMinimum(), MuscleLow);
  EXPECT_EQ(P::BoneBandMinimum(), BoneLow);

  // The plate: a slab 0.70 <= v <= 0.72 across the body, overriding the shell.
  EXPECT_DOUBLE_EQ(P::DensityAt(c, 0.71, c), 0.5);
  EXPECT_DOUBLE_EQ(P::DensityAt(c + 0.15, 0.71, c), 0.5); // r = 0.26: in the shell otherwise
  EXPECT_DOUBLE_EQ(P::DensityAt(c, 0.69, c), 0.15);
  EXPECT_DOUBLE_EQ(P::DensityAt(c, 0.73, c), 0.15);
  EXPECT_EQ(P::DensityAt(0.01, 0.71, c), 0.0); // clipped to the body

  // The rod: radius 0.015 around (0.3, 0.3), along z, clipped to the body.
  EXPECT_DOUBLE_EQ(P::DensityAt(0.3, 0.3, c), 0.5);
  EXPECT_DOUBLE_EQ(P::DensityAt(0.31, 0.3, c + 0.2), 0.5);
  EXPECT_DOUBLE_EQ(P::DensityAt(0.32, 0.3, c + 0.2), 0.15); // r = 0.335: beyond the shell
  EXPECT_EQ(P::DensityAt(0.3, 0.3, 0.01), 0.0);

  // Everything lies in [0, 1].
  for (int i = 0; i <= 20; ++i)
  {
    for (int j = 0; j <= 20; ++j)
    {
      for (int k = 0; k <= 20; ++k)
      {
        const double d = P::DensityAt(i / 20.0, j / 20.0, k / 20.0);
        EXPECT_GE(d, 0.0);
        EXPECT_LE(d, 1.0);
      }
    }
  }
}

//------------------------------------------------------------------------------
TEST(PhantomSource, NormalizedCoordinate)
{
  EXPECT_EQ(vtkRayMarchPhantomSource::NormalizedCoordinate(0, 1), 0.5);
  EXPECT_EQ(vtkRayMarchPhantomSource::NormalizedCoordinate(0, 2), 0.0);
  EXPECT_EQ(vtkRayMarchPhantomSource::NormalizedCoordinate(1, 2), 1.0);
  EXPECT_EQ(vtkRayMarchPhantomSource::NormalizedCoordinate(32, 65), 0.5);
  EXPECT_DOUBLE_EQ(vtkRayMarchPhantomSource::NormalizedCoordinate(21, 64), 1.0 / 3.0);
}

//------------------------------------------------------------------------------
TEST_P(PhantomSourceTypes, OutputFollowsSettings)
{
  const TypeCase tc = GetParam();
  auto source = MakeSource(17, 23, 9, tc.Type);
  source->SetSpacing(0.5, 0.75, 2.0);
  source->SetOrigin(-3.0, 1.5, 7.0);

  // RequestInformation's meta-data.
  source->UpdateInformation();
  vtkInformation* info = source->GetOutputInformation(0);
  int wholeExtent[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
  const int expectedExtent[6] = { 0, 16, 0, 22, 0, 8 };
  for (int a = 0; a < 6; ++a)
  {
    EXPECT_EQ(wholeExtent[a], expectedExtent[a]);
  }
  double spacing[3], origin[3];
  info->Get(vtkDataObject::SPACING(), spacing);
  info->Get(vtkDataObject::ORIGIN(), origin);
  EXPECT_EQ(spacing[0], 0.5);
  EXPECT_EQ(spacing[1], 0.75);
  EXPECT_EQ(spacing[2], 2.0);
  EXPECT_EQ(origin[0], -3.0);
  EXPECT_EQ(origin[1], 1.5);
  EXPECT_EQ(origin[2], 7.0);
  EXPECT_EQ(vtkImageData::GetScalarType(info), tc.Type);
  EXPECT_EQ(vtkImageData::GetNumberOfScalarComponents(info), 1);

  // The data.
  source->Update();
  vtkImageData* image = source->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 17);
  EXPECT_EQ(dims[1], 23);
  EXPECT_EQ(dims[2], 9);
  EXPECT_EQ(image->GetSpacing()[0], 0.5);
  EXPECT_EQ(image->GetSpacing()[1], 0.75);
  EXPECT_EQ(image->GetSpacing()[2], 2.0);
  EXPECT_EQ(image->GetOrigin()[0], -3.0);
  EXPECT_EQ(image->GetOrigin()[1], 1.5);
  EXPECT_EQ(image->GetOrigin()[2], 7.0);
  EXPECT_EQ(image->GetScalarType(), tc.Type);
  vtkDataArray* density = Density(image);
  ASSERT_NE(density, nullptr);
  EXPECT_EQ(density, image->GetPointData()->GetScalars()) << "density is the active scalars";
  EXPECT_EQ(density->GetDataType(), tc.Type);
  EXPECT_EQ(density->GetNumberOfComponents(), 1);
  EXPECT_EQ(density->GetNumberOfTuples(), 17 * 23 * 9);
}

//------------------------------------------------------------------------------
TEST_P(PhantomSourceTypes, ScalarRangeIsExact)
{
  const TypeCase tc = GetParam();
  // Odd dimensions (a point at the centre) and even ones (none there), anisotropic too.
  for (const auto& d :
    std::vector<std::vector<int>>{ { 33, 33, 33 }, { 64, 64, 64 }, { 40, 25, 31 }, { 12, 12, 12 } })
  {
    auto source = MakeSource(d[0], d[1], d[2], tc.Type);
    source->Update();
    vtkDataArray* density = Density(source->GetOutput());
    ASSERT_NE(density, nullptr);
    double range[2];
    density->GetRange(range, 0);
    EXPECT_EQ(range[0], tc.Min) << d[0] << "x" << d[1] << "x" << d[2];
    EXPECT_EQ(range[1], tc.Max) << d[0] << "x" << d[1] << "x" << d[2];
  }
}

//------------------------------------------------------------------------------
TEST_P(PhantomSourceTypes, ValuesAtKnownPoints)
{
  const TypeCase tc = GetParam();
  const int n = 65; // u = i / 64, i = 32 at the centre
  auto source = MakeSource(n, n, n, tc.Type);
  source->Update();
  vtkImageData* image = source->GetOutput();
  ASSERT_NE(Density(image), nullptr);
  double range[2];
  Density(image)->GetRange(range, 0);
  const int m = n / 2;

  // Centre: bone core, the maximum; corners: air, the minimum.
  EXPECT_EQ(ValueAt(image, m, m, m), tc.Max);
  EXPECT_EQ(Normalize(ValueAt(image, m, m, m), range), 1.0);
  for (int corner = 0; corner < 8; ++corner)
  {
    const int i = (corner & 1) * (n - 1);
    const int j = ((corner >> 1) & 1) * (n - 1);
    const int k = ((corner >> 2) & 1) * (n - 1);
    EXPECT_EQ(ValueAt(image, i, j, k), tc.Min);
    EXPECT_EQ(Normalize(ValueAt(image, i, j, k), range), 0.0);
  }

  // Points along the axes from the centre, at the middle of each radial region; the geometry
  // of each chosen grid point is checked here before its value is.
  struct RadialCase
  {
    double R;
    double Low;
    double High; // the band [Low, High)
    const char* What;
  };
  using P = vtkRayMarchPhantomSource;
  const RadialCase radial[] = {
    { 0.5 * (P::BoneCoreRadius() + P::BoneSphereRadius()), BoneLow, 1.0, "bone" },
    { 0.5 * (P::BoneSphereRadius() + P::MuscleShellInnerRadius()), 0.0, MuscleLow, "tissue" },
    { 0.5 * (P::MuscleShellInnerRadius() + P::MuscleShellOuterRadius()),
      MuscleLow,
      BoneLow,
      "muscle" },
    { 0.5 * (P::MuscleShellOuterRadius() + P::BodySemiAxisX()), 0.0, MuscleLow, "tissue" },
  };
  for (const RadialCase& rc : radial)
  {
    for (int sign : { -1, 1 })
    {
      // Along x, then along z (the rod runs along z at u = v = 0.3, the plate at v ~ 0.71).
      const int ix = NearestIndex(0.5 + sign * rc.R, n);
      const double ux = P::NormalizedCoordinate(ix, n);
      const double r = std::abs(ux - 0.5);
      if (rc.Low == MuscleLow)
      {
        ASSERT_GE(r, P::MuscleShellInnerRadius());
        ASSERT_LE(r, P::MuscleShellOuterRadius());
      }
      ASSERT_LT(r, P::BodySemiAxisX());
      for (double s : { ValueAt(image, ix, m, m), ValueAt(image, m, m, ix) })
      {
        const double d = Normalize(s, range);
        EXPECT_GE(d, rc.Low) << rc.What << " at r = " << r;
        EXPECT_LT(d, rc.High) << rc.What << " at r = " << r;
        EXPECT_GT(d, 0.0) << rc.What << " is inside the body";
      }
    }
  }

  // The rod's axis and the plate's middle: bone band.
  const int ir = NearestIndex(P::RodX(), n);
  const int jr = NearestIndex(P::RodY(), n);
  ASSERT_LE(std::hypot(P::NormalizedCoordinate(ir, n) - P::RodX(),
              P::NormalizedCoordinate(jr, n) - P::RodY()),
    P::RodRadius());
  EXPECT_GE(Normalize(ValueAt(image, ir, jr, m), range), BoneLow) << "rod";
  const int jp = NearestIndex(0.5 * (P::PlateYMinimum() + P::PlateYMaximum()), n);
  ASSERT_GE(P::NormalizedCoordinate(jp, n), P::PlateYMinimum());
  ASSERT_LE(P::NormalizedCoordinate(jp, n), P::PlateYMaximum());
  EXPECT_GE(Normalize(ValueAt(image, m, jp, m), range), BoneLow) << "plate";
  // Just beyond the plate, on either side: tissue again.
  EXPECT_LT(Normalize(ValueAt(image, m, jp - 2, m), range), MuscleLow);
  EXPECT_LT(Normalize(ValueAt(image, m, jp + 2, m), range), MuscleLow);
}

//------------------------------------------------------------------------------
TEST_P(PhantomSourceTypes, EveryVoxelMatchesTheModel)
{
  const TypeCase tc = GetParam();
  const int dims[3] = { 31, 40, 27 };
  auto source = MakeSource(dims[0], dims[1], dims[2], tc.Type);
  source->SetSpacing(0.3, 1.7, 0.9);
  source->SetOrigin(5, -2, 11);
  source->Update();
  vtkImageData* image = source->GetOutput();
  vtkDataArray* density = Density(image);
  ASSERT_NE(density, nullptr);
  // Integer types: rounding to nearest; float: the float nearest to the double.
  const double tolerance = tc.Integral ? 0.5 : 1e-3;
  int mismatches = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        // u from the physical position, as the requirements define it.
        double x[3];
        int ijk[3] = { i, j, k };
        image->GetPoint(image->ComputePointId(ijk), x);
        double u[3];
        for (int a = 0; a < 3; ++a)
        {
          u[a] = (x[a] - image->GetOrigin()[a]) / ((dims[a] - 1) * image->GetSpacing()[a]);
          ASSERT_NEAR(u[a], vtkRayMarchPhantomSource::NormalizedCoordinate(ijk[a], dims[a]), 1e-12);
        }
        const double d = vtkRayMarchPhantomSource::DensityAt(
          vtkRayMarchPhantomSource::NormalizedCoordinate(i, dims[0]),
          vtkRayMarchPhantomSource::NormalizedCoordinate(j, dims[1]),
          vtkRayMarchPhantomSource::NormalizedCoordinate(k, dims[2]));
        const double expected = tc.Min + d * (tc.Max - tc.Min);
        const double value = ValueAt(image, i, j, k);
        if (std::abs(value - expected) > tolerance || (tc.Integral && value != std::round(value)))
        {
          ++mismatches;
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

INSTANTIATE_TEST_SUITE_P(AllTypes,
  PhantomSourceTypes,
  testing::ValuesIn(SupportedTypes()),
  TypeName);

//------------------------------------------------------------------------------
TEST(PhantomSource, BandSharesArePlausible)
{
  using P = vtkRayMarchPhantomSource;
  const int n = 101; // grid step 0.01 in u
  auto source = MakeSource(n, n, n, VTK_FLOAT);
  source->Update();
  vtkDataArray* density = Density(source->GetOutput());
  ASSERT_NE(density, nullptr);
  double range[2];
  density->GetRange(range, 0);

  vtkIdType air = 0, skin = 0, muscle = 0, bone = 0, core = 0;
  const vtkIdType total = density->GetNumberOfTuples();
  ASSERT_EQ(total, static_cast<vtkIdType>(n) * n * n);
  for (vtkIdType id = 0; id < total; ++id)
  {
    const double d = Normalize(density->GetComponent(id, 0), range);
    air += d == 0.0;
    core += d == 1.0;
    if (d < MuscleLow)
    {
      ++skin;
    }
    else if (d < BoneLow)
    {
      ++muscle;
    }
    else
    {
      ++bone;
    }
  }
  EXPECT_GT(air, 0);
  EXPECT_GT(skin - air, 0) << "soft tissue";
  EXPECT_GT(muscle, 0);
  EXPECT_GT(bone, 0);
  EXPECT_GT(core, 0);
  EXPECT_EQ(skin + muscle + bone, total);

  // The shares follow the analytic volumes (the unit cube has volume 1).
  const double pi = vtkMath::Pi();
  const double body = 4.0 / 3.0 * pi * P::BodySemiAxisX() * P::BodySemiAxisY() * P::BodySemiAxisZ();
  const double shell = 4.0 / 3.0 * pi *
    (std::pow(P::MuscleShellOuterRadius(), 3) - std::pow(P::MuscleShellInnerRadius(), 3));
  const double sphere = 4.0 / 3.0 * pi * std::pow(P::BoneSphereRadius(), 3);
  const double coreVolume = 4.0 / 3.0 * pi * std::pow(P::BoneCoreRadius(), 3);
  // Each grid point stands for a cell of volume h^3, h = 1 / (n - 1).
  const double cell = std::pow(1.0 / (n - 1), 3);
  EXPECT_NEAR((total - air) * cell, body, 0.02 * body);
  EXPECT_NEAR(core * cell, coreVolume, 0.15 * coreVolume);
  // The plate and the rod take a few percent of the shell.
  EXPECT_NEAR(muscle * cell, shell, 0.12 * shell);
  EXPECT_LT(muscle * cell, shell * 1.02);
  // Bone: the sphere plus the plate and the rod, all thin next to the body.
  EXPECT_GT(bone * cell, 0.95 * sphere);
  EXPECT_LT(bone * cell, sphere + 0.1 * body);
}

//------------------------------------------------------------------------------
TEST(PhantomSource, Deterministic)
{
  auto first = MakeSource(48, 37, 52, VTK_SHORT);
  auto second = MakeSource(48, 37, 52, VTK_SHORT);
  first->Update();
  second->Update();
  vtkDataArray* a = Density(first->GetOutput());
  vtkDataArray* b = Density(second->GetOutput());
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
  const size_t bytes = static_cast<size_t>(a->GetNumberOfTuples()) * sizeof(short);
  EXPECT_EQ(std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), bytes), 0);

  // A re-execution of the same source, and one with another spacing and origin (the content
  // is defined in normalized coordinates), give the same bytes.
  std::vector<short> kept(static_cast<const short*>(a->GetVoidPointer(0)),
    static_cast<const short*>(a->GetVoidPointer(0)) + a->GetNumberOfTuples());
  first->SetSpacing(0.25, 3.0, 1.5);
  first->SetOrigin(-10, 4, 2);
  first->Update();
  a = Density(first->GetOutput());
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(kept.size()));
  EXPECT_EQ(std::memcmp(a->GetVoidPointer(0), kept.data(), bytes), 0);
}

//------------------------------------------------------------------------------
TEST(PhantomSource, SubExtentMatchesWholeVolume)
{
  auto whole = MakeSource(30, 30, 30, VTK_UNSIGNED_SHORT);
  whole->Update();
  auto piece = MakeSource(30, 30, 30, VTK_UNSIGNED_SHORT);
  const int ext[6] = { 5, 20, 0, 29, 12, 17 };
  piece->UpdateExtent(ext);
  vtkImageData* part = piece->GetOutput();
  ASSERT_NE(Density(part), nullptr);
  int got[6];
  part->GetExtent(got);
  for (int a = 0; a < 6; ++a)
  {
    EXPECT_EQ(got[a], ext[a]);
  }
  for (int k = ext[4]; k <= ext[5]; ++k)
  {
    for (int j = ext[2]; j <= ext[3]; ++j)
    {
      for (int i = ext[0]; i <= ext[1]; ++i)
      {
        int ijk[3] = { i, j, k };
        ASSERT_EQ(Density(part)->GetComponent(part->ComputePointId(ijk), 0),
          ValueAt(whole->GetOutput(), i, j, k));
      }
    }
  }
}

//------------------------------------------------------------------------------
TEST(PhantomSource, FlatDimensions)
{
  // One point thick along one axis: that axis sits at u = 0.5 through the centre.
  for (int flat = 0; flat < 3; ++flat)
  {
    int dims[3] = { 33, 33, 33 };
    dims[flat] = 1;
    vtkNew<ErrorObserver> errors;
    auto source = MakeSource(dims[0], dims[1], dims[2], VTK_SHORT);
    source->AddObserver(vtkCommand::ErrorEvent, errors);
    source->Update();
    EXPECT_EQ(errors->Errors, 0) << errors->Message;
    vtkImageData* image = source->GetOutput();
    int got[3];
    image->GetDimensions(got);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(got[a], dims[a]);
    }
    vtkDataArray* density = Density(image);
    ASSERT_NE(density, nullptr);
    EXPECT_EQ(density->GetNumberOfTuples(), 33 * 33);
    double range[2];
    density->GetRange(range, 0);
    EXPECT_EQ(range[0], -1024.0);
    EXPECT_EQ(range[1], 3071.0);
    int centre[3] = { 16, 16, 16 };
    centre[flat] = 0;
    EXPECT_EQ(ValueAt(image, centre[0], centre[1], centre[2]), 3071.0);
    int corner[3] = { 0, 0, 0 };
    EXPECT_EQ(ValueAt(image, corner[0], corner[1], corner[2]), -1024.0);
  }

  // A single point: the centre, bone core.
  auto single = MakeSource(1, 1, 1, VTK_UNSIGNED_CHAR);
  single->Update();
  ASSERT_NE(Density(single->GetOutput()), nullptr);
  EXPECT_EQ(Density(single->GetOutput())->GetNumberOfTuples(), 1);
  EXPECT_EQ(ValueAt(single->GetOutput(), 0, 0, 0), 255.0);
}

//------------------------------------------------------------------------------
namespace
{
// Runs a source expected to fail; returns the number of errors it reported.
int UpdateExpectingFailure(vtkRayMarchPhantomSource* source, std::string* message = nullptr)
{
  vtkNew<ErrorObserver> errors;
  vtkNew<ErrorObserver> executiveErrors;
  source->AddObserver(vtkCommand::ErrorEvent, errors);
  source->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
  source->Update();
  source->RemoveObserver(errors);
  source->GetExecutive()->RemoveObserver(executiveErrors);
  if (message)
  {
    *message = errors->Message;
  }
  return errors->Errors;
}

bool IsEmpty(vtkImageData* image)
{
  return !image || (image->GetNumberOfPoints() == 0 && Density(image) == nullptr);
}
}

TEST(PhantomSource, InvalidDimensionsAreRefused)
{
  for (const auto& d : std::vector<std::vector<int>>{
         { 0, 10, 10 }, { 10, -1, 10 }, { 10, 10, 0 }, { 0, 0, 0 }, { -5, -5, -5 } })
  {
    auto source = MakeSource(d[0], d[1], d[2], VTK_SHORT);
    std::string message;
    EXPECT_GE(UpdateExpectingFailure(source, &message), 1) << d[0] << " " << d[1] << " " << d[2];
    EXPECT_NE(message.find("Dimensions"), std::string::npos) << message;
    EXPECT_TRUE(IsEmpty(source->GetOutput()));
  }
}

TEST(PhantomSource, InvalidSpacingIsRefused)
{
  for (const auto& s :
    std::vector<std::vector<double>>{ { 0, 1, 1 }, { 1, -2, 1 }, { 1, 1, std::nan("") } })
  {
    auto source = MakeSource(8, 8, 8, VTK_SHORT);
    source->SetSpacing(s[0], s[1], s[2]);
    std::string message;
    EXPECT_GE(UpdateExpectingFailure(source, &message), 1);
    EXPECT_NE(message.find("Spacing"), std::string::npos) << message;
    EXPECT_TRUE(IsEmpty(source->GetOutput()));
  }
}

TEST(PhantomSource, UnsupportedScalarTypesAreRefused)
{
  for (int type : { VTK_LONG_LONG, VTK_BIT, VTK_UNSIGNED_INT, VTK_SIGNED_CHAR, VTK_ID_TYPE, 12345 })
  {
    auto source = MakeSource(8, 8, 8, type);
    std::string message;
    EXPECT_GE(UpdateExpectingFailure(source, &message), 1) << type;
    EXPECT_NE(message.find("OutputScalarType"), std::string::npos) << message;
    EXPECT_TRUE(IsEmpty(source->GetOutput())) << type;
  }
}

TEST(PhantomSource, RecoversAfterAnError)
{
  auto source = MakeSource(0, 8, 8, VTK_LONG_LONG);
  EXPECT_GE(UpdateExpectingFailure(source), 1);
  EXPECT_TRUE(IsEmpty(source->GetOutput()));

  vtkNew<ErrorObserver> errors;
  source->AddObserver(vtkCommand::ErrorEvent, errors);
  source->SetDimensions(9, 9, 9);
  source->SetOutputScalarTypeToUnsignedChar();
  source->Update();
  EXPECT_EQ(errors->Errors, 0) << errors->Message;
  vtkDataArray* density = Density(source->GetOutput());
  ASSERT_NE(density, nullptr);
  EXPECT_EQ(density->GetNumberOfTuples(), 9 * 9 * 9);
  EXPECT_EQ(density->GetDataType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(density->GetRange(0)[1], 255.0);
}
