// Stability family "data": a constant volume (zero scalar range), NaN and Inf voxels, every
// VTK scalar type (also near the type's limits), 2- and 4-component input, no input, an empty
// image.
#include "TestStabilityCommon.h"

#include "vtkDoubleArray.h"

#include <limits>
#include <type_traits>

using namespace stability;

namespace
{
// The phantom's normalized density d times `scale` plus `offset`, as `type`.
vtkSmartPointer<vtkImageData> Scaled(int type, double scale, double offset, int n = 24)
{
  auto phantom = Phantom(n, VTK_DOUBLE);
  const double* r = phantom->GetScalarRange();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(type, 1);
  vtkDataArray* from = phantom->GetPointData()->GetScalars();
  vtkDataArray* to = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < from->GetNumberOfTuples(); ++i)
  {
    const double d = (from->GetComponent(i, 0) - r[0]) / (r[1] - r[0]);
    to->SetComponent(i, 0, offset + std::round(d * scale));
  }
  return image;
}

// The frame of `image` with the scene's Ramp over its own range.
Frame RenderRamp(vtkImageData* image, const std::string& label, bool alongRays = false)
{
  Scene scene(image, 48);
  // The exact model: every type holds the same densities (VTKCompatible reads 8-bit v as
  // 256 v / 255, as VTK 9.1 does, so 8-bit data would differ from float by design).
  scene.Mapper->VTKCompatibleOff();
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  scene.Ramp(range, 0.2);
  Frame frame = alongRays ? CheckedAlongRays(scene, label, 128) : Checked(scene, label);
  EXPECT_EQ(scene.Log->Errors, "") << label;
  return frame;
}

const std::vector<std::pair<int, const char*>>& AllTypes()
{
  static const std::vector<std::pair<int, const char*>> types = { { VTK_CHAR, "char" },
    { VTK_SIGNED_CHAR, "signed char" },
    { VTK_UNSIGNED_CHAR, "unsigned char" },
    { VTK_SHORT, "short" },
    { VTK_UNSIGNED_SHORT, "unsigned short" },
    { VTK_INT, "int" },
    { VTK_UNSIGNED_INT, "unsigned int" },
    { VTK_LONG, "long" },
    { VTK_UNSIGNED_LONG, "unsigned long" },
    { VTK_LONG_LONG, "long long" },
    { VTK_UNSIGNED_LONG_LONG, "unsigned long long" },
    { VTK_FLOAT, "float" },
    { VTK_DOUBLE, "double" },
    { VTK_ID_TYPE, "vtkIdType" } };
  return types;
}
}

TEST(Data, ConstantVolume)
{
  // Zero scalar range: density 0 everywhere (no division by zero), the table is the transfer
  // function at the one value; so a constant block along z is 1 - (1 - a)^(n ds). Grayscale
  // (d = 0) is transparent; shading and isosurfaces see a zero gradient. Never NaN.
  const double colour[3] = { 0.9, 0.6, 0.3 };
  for (int type : { VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_FLOAT, VTK_DOUBLE })
  {
    auto image = Constant(8, 8, 11, 77.0, type);
    Scene scene(image, 16);
    scene.Uniform(colour, 0.05);
    scene.Mapper->SetSampleDistance(0.3); // 10 / 0.3 = 33.3: 33 samples on the z chord
    scene.LookAlong(2, -1, 1.5);
    const std::string label = "constant " + std::to_string(type);
    Frame frame = CheckedAlongRays(scene, label, 64);
    EXPECT_NEAR(frame.Alpha(8, 8), 1.0 - std::pow(0.95, 33 * 0.3), 1e-5) << label;
    EXPECT_NEAR(frame.At(8, 8, 0), 0.9 * frame.Alpha(8, 8), 1e-5) << label;
    scene.Mapper->SetClassificationToGrayscale();
    EXPECT_EQ(Coverage(Checked(scene, label + " grayscale")), 0.0);
    scene.Mapper->SetClassificationToTransferFunction();
    scene.Property->ShadeOn();
    Checked(scene, label + " shaded");
    scene.Mapper->SetBlendModeToIsoSurface();
    scene.Property->GetIsoSurfaceValues()->SetValue(0, 77.0);
    Checked(scene, label + " isosurface");
    EXPECT_EQ(scene.Log->Errors, "") << label;
    Frame theirs = scene.FloatWith(VTKMapper(image, 0.3));
    EXPECT_EQ(NonFinite(theirs), 0u) << label;
  }
}

TEST(Data, NaNAndInfVoxelsAreReplacedByTheFiniteRangeEnds)
{
  // Float and double phantoms with NaN, +Inf and -Inf voxels render as the same phantom with
  // NaN and -Inf replaced by the finite minimum and +Inf by the finite maximum (documented),
  // exactly. All-NaN is a constant volume. vtkGPUVolumeRayCastMapper is measured too.
  std::string figures;
  for (int type : { VTK_FLOAT, VTK_DOUBLE })
  {
    auto clean = Scaled(type, 1000.0, 0.0);
    auto dirty = vtkSmartPointer<vtkImageData>::New();
    dirty->DeepCopy(clean);
    auto replaced = vtkSmartPointer<vtkImageData>::New();
    replaced->DeepCopy(clean);
    vtkDataArray* d = dirty->GetPointData()->GetScalars();
    vtkDataArray* r = replaced->GetPointData()->GetScalars();
    const double specials[3] = { std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity() };
    const double replacements[3] = { 0.0, 1000.0, 0.0 };
    for (vtkIdType i = 0; i < d->GetNumberOfTuples(); i += 7)
    {
      d->SetComponent(i, 0, specials[(i / 7) % 3]);
      r->SetComponent(i, 0, replacements[(i / 7) % 3]);
    }
    const std::string name = type == VTK_FLOAT ? "float" : "double";
    Scene a(dirty, 48);
    Scene b(replaced, 48);
    const double range[2] = { 0.0, 1000.0 };
    a.Ramp(range, 0.2);
    b.Ramp(range, 0.2);
    Frame got = CheckedAlongRays(a, name + " with NaN/Inf", 128);
    Frame expected = Checked(b, name + " replaced");
    EXPECT_EQ(a.Log->Errors, "");
    EXPECT_LE(MaxDifference(got, expected), 1e-6) << name;
    Frame theirs = a.FloatWith(VTKMapper(dirty, 0.5));
    Frame theirsReplaced = b.FloatWith(VTKMapper(replaced, 0.5));
    EXPECT_EQ(theirs.GLError, static_cast<unsigned int>(GL_NO_ERROR));
    figures += "\n  " + name + ": ours vs replaced " + Fmt(MaxDifference(got, expected) * 255, 3) +
      "/255; vtkGPUVolumeRayCastMapper: " + std::to_string(NonFinite(theirs)) +
      " non-finite values, max difference to its replaced frame " +
      Fmt(MaxDifference(theirs, theirsReplaced) * 255, 3) + "/255";
    // Every voxel NaN: no finite value, a constant volume at 0.
    auto nan = Constant(8, 8, 8, std::numeric_limits<double>::quiet_NaN(), type);
    Scene c(nan, 16);
    const double grey[3] = { 0.5, 0.5, 0.5 };
    c.Uniform(grey, 0.1);
    Frame allNaN = CheckedAlongRays(c, name + " all NaN", 32);
    EXPECT_EQ(c.Log->Errors, "");
    EXPECT_GT(Coverage(allNaN), 0.1);
  }
  Report("NaN and Inf voxels:" + figures);
}

TEST(Data, EveryScalarType)
{
  // The phantom as d * 100 (0 ... 100, exact in every type) renders as the float reference to
  // 1/255 in every type (8-bit, 16-bit and 32-bit float storage).
  const Frame reference = RenderRamp(Scaled(VTK_FLOAT, 100.0, 0.0), "float reference");
  std::string figures;
  for (const auto& type : AllTypes())
  {
    Frame frame = RenderRamp(Scaled(type.first, 100.0, 0.0), type.second, type.first == VTK_CHAR);
    EXPECT_LE(MaxDifference(frame, reference), Level) << type.second;
    figures += "\n  " + std::string(type.second) + ": " +
      Fmt(MaxDifference(frame, reference) * 255, 3) + "/255";
  }
  Report("every scalar type, 0..100, against float (max difference):" + figures);
}

TEST(Data, EveryScalarTypeAtItsLimits)
{
  // A two-level volume at the type's limits (d = 0 -> lowest, d = 1 -> highest value, written
  // in the type's own arithmetic) renders as its float reference (0 and 1): densities 0 and 1.
  const Frame twoLevels = RenderRamp(Scaled(VTK_FLOAT, 1.0, 0.0), "two levels reference");
  std::string figures;
  for (const auto& type : AllTypes())
  {
    auto limits = Scaled(type.first, 1.0, 0.0);
    double lo = 0.0, hi = 0.0;
    vtkDataArray* s = limits->GetPointData()->GetScalars();
    switch (type.first)
    {
      vtkTemplateMacro({
        auto* p = static_cast<VTK_TT*>(s->GetVoidPointer(0));
        // For double, a quarter of its limits: VTK's transfer functions (vtkPiecewiseFunction,
        // vtkColorTransferFunction) divide by their nodes' span, which overflows beyond
        // DBL_MAX; the mapper itself copes (vtkRayMarchVolumeTexture::NormalizedDensity).
        const double shrink = (std::is_same<VTK_TT, double>::value) ? 0.25 : 1.0;
        const VTK_TT low = static_cast<VTK_TT>(std::numeric_limits<VTK_TT>::lowest() * shrink);
        const VTK_TT high = static_cast<VTK_TT>(std::numeric_limits<VTK_TT>::max() * shrink);
        for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
        {
          p[i] = p[i] > 0 ? high : low;
        }
        lo = static_cast<double>(low);
        hi = static_cast<double>(high);
      });
    }
    s->Modified();
    const std::string label = std::string(type.second) + " at its limits";
    Frame extreme = RenderRamp(limits, label);
    const double difference = MaxDifference(extreme, twoLevels);
    EXPECT_LE(difference, Level) << label;
    figures += "\n  " + std::string(type.second) + " [" + Fmt(lo, 4) + ", " + Fmt(hi, 4) +
      "]: " + Fmt(difference * 255, 3) + "/255, non-finite values " +
      std::to_string(NonFinite(extreme));
  }
  Report("every scalar type at its limits against float 0/1 (max difference):" + figures);
}

TEST(Data, NarrowRangeFarFromZero)
{
  // A range of 4095 far from zero: 2e9 + (0 ... 4095) in int and unsigned int, 2^40 + ...
  // in the 64-bit integers and vtkIdType, 1e9 + ... in double (all exact as doubles). The
  // density is (v - min) / (max - min): the frame must be the one at offset 0. Storing the
  // values themselves as 32-bit floats (ulp 128 at 2e9) would quantize the density to 1/32.
  const Frame reference = RenderRamp(Scaled(VTK_FLOAT, 4095.0, 0.0), "float reference");
  std::string figures;
  const std::vector<std::pair<int, double>> cases = { { VTK_INT, 2e9 },
    { VTK_UNSIGNED_INT, 4e9 },
    { VTK_LONG, 1099511627776.0 },
    { VTK_UNSIGNED_LONG, 1099511627776.0 },
    { VTK_LONG_LONG, 1099511627776.0 },
    { VTK_UNSIGNED_LONG_LONG, 1099511627776.0 },
    { VTK_ID_TYPE, 1099511627776.0 },
    { VTK_DOUBLE, 1e9 } };
  for (const auto& c : cases)
  {
    const char* name = "";
    for (const auto& t : AllTypes())
    {
      if (t.first == c.first)
      {
        name = t.second;
      }
    }
    Frame frame = RenderRamp(Scaled(c.first, 4095.0, c.second), name);
    const double difference = MaxDifference(frame, reference);
    EXPECT_LE(difference, Level) << name << " at offset " << c.second;
    figures += "\n  " + std::string(name) + " + " + Fmt(c.second, 4) + ": " +
      Fmt(difference * 255, 3) + "/255";
  }
  Report("a range of 4095 far from zero, max difference to offset 0:" + figures);
}

TEST(Data, TwoAndFourComponentsRenderAsVTK)
{
  // Refused before issue #17; VTK 9.1 renders them. Independent components (VTK's default):
  // the phantom in every component, 1000 d, the scene's ramp on component 0 and VTK's default
  // functions on the others; ours must match vtkGPUVolumeRayCastMapper's frame to 2/255.
  std::string figures;
  for (int components : { 2, 4 })
  {
    auto one = Scaled(VTK_FLOAT, 1000.0, 0.0);
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(one->GetDimensions());
    image->AllocateScalars(VTK_FLOAT, components);
    vtkDataArray* from = one->GetPointData()->GetScalars();
    vtkDataArray* to = image->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < from->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < components; ++c)
      {
        to->SetComponent(i, c, from->GetComponent(i, 0));
      }
    }
    Scene scene(image, 48);
    const double range[2] = { 0.0, 1000.0 };
    scene.Ramp(range, 0.2);
    scene.Mapper->SetSampleDistance(0.5);
    const std::string label = std::to_string(components) + " components";
    Frame ours = Checked(scene, label);
    EXPECT_EQ(scene.Log->Errors, "") << label;
    EXPECT_GT(Coverage(ours), 0.05) << label;
    Frame theirs = scene.FloatWith(VTKMapper(image, 0.5));
    EXPECT_LE(MaxDifference(ours, theirs), 2.0 / 255) << label;
    figures += "\n  " + label + ": max difference to vtkGPUVolumeRayCastMapper " +
      Fmt(MaxDifference(ours, theirs) * 255, 3) + "/255";
  }
  Report("2 and 4 independent components:" + figures);
}

TEST(Data, FiveComponentsAreRefused)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(8, 8, 8);
  image->AllocateScalars(VTK_FLOAT, 5);
  image->GetPointData()->GetScalars()->Fill(1.0);
  Scene scene(image, 16);
  Frame frame = Checked(scene, "5 components");
  EXPECT_NE(scene.Log->Errors.find("5 components"), std::string::npos) << scene.Log->Errors;
  EXPECT_EQ(Coverage(frame), 0.0);
}

TEST(Data, NoInputAndEmptyImage)
{
  {
    // No input: the pipeline culls the volume; called directly, the mapper says so.
    Scene scene(nullptr, 16);
    Frame frame = Checked(scene, "no input");
    EXPECT_EQ(Coverage(frame), 0.0);
    scene.Log->Clear();
    scene.Window->MakeCurrent();
    scene.Mapper->Render(scene.Renderer, scene.Volume);
    EXPECT_NE(scene.Log->Errors.find("no input"), std::string::npos) << scene.Log->Errors;
    EXPECT_EQ(DrainGLErrors(), static_cast<unsigned int>(GL_NO_ERROR));
  }
  {
    vtkNew<vtkImageData> empty;
    Scene scene(empty, 16);
    Frame frame = Checked(scene, "empty image");
    EXPECT_NE(scene.Log->Errors.find("empty"), std::string::npos) << scene.Log->Errors;
    EXPECT_EQ(Coverage(frame), 0.0);
  }
  {
    // Dimensions set, no scalars allocated.
    vtkNew<vtkImageData> bare;
    bare->SetDimensions(4, 4, 4);
    Scene scene(bare, 16);
    Checked(scene, "no scalars");
    EXPECT_NE(scene.Log->Errors.find("no scalars"), std::string::npos) << scene.Log->Errors;
  }
}
