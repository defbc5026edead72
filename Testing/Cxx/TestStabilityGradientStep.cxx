// Stability family "gradient step": GradientStep h from 2 voxels down to 1e-4 and 0 (clamped
// to 1e-6), on 8-bit and float volumes, constant and linear ramps. The isosurface of a linear
// ramp is a plane of known normal N: its shading must be uniform, diffuse * N.L.
#include "TestStabilityCommon.h"

using namespace stability;

namespace
{
const double Steps[] = { 2.0, 1.0, 0.5, 0.1, 0.01, 1.0 / 256.0, 1e-4, 0.0 };

// 32^3 points, f = 8 i (along x) or 4 (i + j) (the diagonal of x and y): 0 ... 248, exact
// in 8 bits; the iso value 124 is the plane x = 15.5, or x + y = 31.
vtkSmartPointer<vtkImageData> Ramp(int type, bool diagonal)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 32);
  image->AllocateScalars(type, 1);
  for (int k = 0; k < 32; ++k)
  {
    for (int j = 0; j < 32; ++j)
    {
      for (int i = 0; i < 32; ++i)
      {
        image->SetScalarComponentFromDouble(i, j, k, 0, diagonal ? 4.0 * (i + j) : 8.0 * i);
      }
    }
  }
  return image;
}

struct Shading
{
  double Mean = 0.0;  // mean red over the hit pixels
  double Worst = 0.0; // largest |red - expected|
  double Hit = 0.0;   // share of pixels hit (alpha 1)
};

// Red channel statistics against `expected` over the pixels the surface covers.
Shading Measure(const Frame& frame, double expected)
{
  Shading s;
  size_t hit = 0;
  for (size_t p = 0; p < frame.RGBA.size(); p += 4)
  {
    if (frame.RGBA[p + 3] > 0.999f)
    {
      ++hit;
      s.Mean += frame.RGBA[p];
      s.Worst = std::max(s.Worst, std::abs(frame.RGBA[p] - expected));
    }
  }
  s.Hit = static_cast<double>(hit) / frame.Pixels();
  s.Mean = hit ? s.Mean / hit : 0.0;
  return s;
}
}

TEST(GradientStep, ZeroIsClampedToOneMillionth)
{
  vtkNew<vtkRayMarchVolumeMapper> mapper;
  mapper->SetGradientStep(0.0);
  EXPECT_EQ(mapper->GetGradientStep(), 1e-6);
  mapper->SetGradientStep(-5.0);
  EXPECT_EQ(mapper->GetGradientStep(), 1e-6);
  mapper->SetGradientStep(1e9);
  EXPECT_EQ(mapper->GetGradientStep(), 1000.0);
}

TEST(GradientStep, LinearRampIsoSurfaceIsUniformlyShaded)
{
  // The camera looks at the plane's centre at 30 degrees from its normal, parallel
  // projection, from far away (the headlight's direction, taken per ray from its entry point,
  // then varies by < 0.3 degree). Lighting: ambient 0, diffuse 1, specular 0, white light of
  // intensity 1, so red = c_r N.L = c_r cos 30 on every pixel (both isosurface models; the
  // lab's only has the diffuse term). Along an axis, g.y = g.z = 0 exactly and the normal is
  // exact for every h at which the central difference does not vanish; on the diagonal the
  // 8-bit sub-texel weights perturb its direction.
  const double colour[3] = { 1.0, 0.8, 0.6 };
  const double cosine = std::cos(vtkMath::RadiansFromDegrees(30.0));
  std::string figures;
  for (bool diagonal : { false, true })
  {
    for (int type : { VTK_UNSIGNED_CHAR, VTK_FLOAT })
    {
      auto image = Ramp(type, diagonal);
      for (int model :
        { vtkRayMarchVolumeMapper::VTK_ISOSURFACE, vtkRayMarchVolumeMapper::LAB_ISOSURFACE })
      {
        Scene scene(image, 32);
        // VTK's model composites the crossing with the opacity at the iso value (1 here);
        // the lab's composites what lies before the hit (transparent here), then the hit.
        scene.Uniform(colour, model == vtkRayMarchVolumeMapper::VTK_ISOSURFACE ? 1.0 : 0.0);
        scene.Property->ShadeOn();
        scene.Property->SetAmbient(0.0);
        scene.Property->SetDiffuse(1.0);
        scene.Property->SetSpecular(0.0);
        scene.Property->GetIsoSurfaceValues()->SetValue(0, 124.0);
        scene.Mapper->SetBlendModeToIsoSurface();
        scene.Mapper->SetIsoSurfaceModel(model);
        scene.Mapper->SetSampleDistance(0.25);
        // Normal N = -grad f / |grad f| (towards lower values); the camera on that side.
        const double n[3] = {
          diagonal ? -std::sqrt(0.5) : -1.0, diagonal ? -std::sqrt(0.5) : 0.0, 0.0
        };
        const double tilt = vtkMath::RadiansFromDegrees(30.0);
        const double toCamera[3] = { n[0] * std::cos(tilt), n[1] * std::cos(tilt), std::sin(tilt) };
        const double centre[3] = { diagonal ? 15.5 : 15.5, diagonal ? 15.5 : 15.5, 15.5 };
        vtkCamera* camera = scene.Renderer->GetActiveCamera();
        const double distance = 4000.0;
        camera->SetFocalPoint(centre[0], centre[1], centre[2]);
        camera->SetPosition(centre[0] + distance * toCamera[0],
          centre[1] + distance * toCamera[1],
          centre[2] + distance * toCamera[2]);
        camera->SetViewUp(0, 0, 1);
        camera->OrthogonalizeViewUp();
        camera->ParallelProjectionOn();
        camera->SetParallelScale(3.0);
        scene.Renderer->ResetCameraClippingRange();
        for (double h : Steps)
        {
          scene.Mapper->SetGradientStep(h);
          const std::string label = std::string(diagonal ? "diagonal" : "axis") + " ramp, " +
            (type == VTK_FLOAT ? "float" : "8-bit") + ", model " + std::to_string(model) + ", h " +
            Fmt(h);
          Frame frame = Checked(scene, label);
          const Shading s = Measure(frame, colour[0] * cosine);
          EXPECT_EQ(s.Hit, 1.0) << label;
          EXPECT_EQ(scene.Log->Errors, "") << label;
          // Where the central difference is resolved, the shading is exact (see the
          // report): float data at every h (on the diagonal from 1e-4, the float spacing of
          // texture coordinates near 0.5 is 6e-8), 8-bit data from 2 h |df| >= 1/255, the
          // quantum of llvmpipe's filtered 8-bit value (|df| = 8/255 per voxel on the axis,
          // 4/255 per axis on the diagonal).
          const double resolved =
            type == VTK_FLOAT ? (diagonal ? 1e-4 : 0.0) : (diagonal ? 0.5 : 0.1);
          if (h >= resolved)
          {
            EXPECT_LE(s.Worst, 2 * Level) << label << ": mean " << s.Mean;
          }
          figures += "\n  " + label + ": mean " + Fmt(s.Mean, 5) + " (expected " +
            Fmt(colour[0] * cosine, 5) + "), worst |error| " + Fmt(s.Worst * 255, 3) + "/255";
        }
        EXPECT_TRUE(AlphaNonDecreasing(scene, 256)) << "h 0";
      }
    }
  }
  Report(
    "isosurface of a linear ramp, red = cos 30 = " + Fmt(colour[0] * cosine, 5) + ":" + figures);
}

TEST(GradientStep, ConstantVolumeShadesWithoutNaN)
{
  // A constant volume has a zero gradient at every h: VTK's model then lights only the
  // ambient term (diffuse and specular need a normal), the lab's lights as if facing the
  // light. Composite with Shade on: every sample's colour is ambient * c, so the frame is the
  // unshaded frame times the ambient coefficient. SpecularPower 0 (pow(0, 0)) included.
  const double colour[3] = { 1.0, 0.8, 0.6 };
  for (int type : { VTK_UNSIGNED_CHAR, VTK_FLOAT })
  {
    auto image = Constant(16, 16, 16, 7.0, type);
    Scene scene(image, 32);
    scene.Uniform(colour, 0.2);
    Frame plain = Checked(scene, "constant, unshaded");
    scene.Property->ShadeOn();
    scene.Property->SetAmbient(0.25);
    scene.Property->SetDiffuse(0.7);
    scene.Property->SetSpecular(0.5);
    for (double power : { 10.0, 0.0 })
    {
      scene.Property->SetSpecularPower(power);
      for (double h : Steps)
      {
        scene.Mapper->SetGradientStep(h);
        const std::string label = std::string(type == VTK_FLOAT ? "float" : "8-bit") +
          " constant, composite shaded, specular power " + Fmt(power) + ", h " + Fmt(h);
        Frame frame = Checked(scene, label);
        double worst = 0.0;
        for (size_t p = 0; p < frame.RGBA.size(); p += 4)
        {
          worst =
            std::max(worst, static_cast<double>(std::abs(frame.RGBA[p + 3] - plain.RGBA[p + 3])));
          if (power > 0.0)
          {
            for (int c = 0; c < 3; ++c)
            {
              worst = std::max(worst, std::abs(frame.RGBA[p + c] - 0.25 * plain.RGBA[p + c]));
            }
          }
        }
        EXPECT_LE(worst, 1e-5) << label;
      }
    }
    EXPECT_TRUE(AlphaNonDecreasing(scene, 64));
    // Both isosurface models at the constant value and next to it: no NaN either.
    scene.Property->SetSpecularPower(10.0);
    scene.Mapper->SetBlendModeToIsoSurface();
    for (double iso : { 7.0, 6.5 })
    {
      scene.Property->GetIsoSurfaceValues()->SetValue(0, iso);
      for (int model :
        { vtkRayMarchVolumeMapper::VTK_ISOSURFACE, vtkRayMarchVolumeMapper::LAB_ISOSURFACE })
      {
        scene.Mapper->SetIsoSurfaceModel(model);
        for (double h : Steps)
        {
          scene.Mapper->SetGradientStep(h);
          Checked(scene, "constant, iso " + Fmt(iso) + ", model " + std::to_string(model));
        }
      }
    }
    scene.Mapper->SetBlendModeToComposite();
  }
}

TEST(GradientStep, PhantomShadedAtEveryStep)
{
  // The phantom (flat regions, steps of one voxel), composite shaded and both isosurface
  // models, every h, 8-bit and float: bounded, alpha non-decreasing at the extremes of h.
  for (int type : { VTK_UNSIGNED_CHAR, VTK_FLOAT })
  {
    auto image = Phantom(24, type);
    const double* range = image->GetScalarRange();
    Scene scene(image, 32);
    scene.Ramp(range, 0.3);
    scene.Property->ShadeOn();
    scene.Property->GetIsoSurfaceValues()->SetValue(0, range[0] + 0.4 * (range[1] - range[0]));
    for (int blend : { 0, 1, 2 })
    {
      scene.Mapper->SetBlendMode(
        blend == 0 ? vtkVolumeMapper::COMPOSITE_BLEND : vtkVolumeMapper::ISOSURFACE_BLEND);
      scene.Mapper->SetIsoSurfaceModel(blend == 2 ? vtkRayMarchVolumeMapper::LAB_ISOSURFACE
                                                  : vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
      for (double h : Steps)
      {
        scene.Mapper->SetGradientStep(h);
        const std::string label = std::string(type == VTK_FLOAT ? "float" : "8-bit") +
          " phantom, blend " + std::to_string(blend) + ", h " + Fmt(h);
        Frame frame = Checked(scene, label);
        EXPECT_GT(Coverage(frame), 0.01) << label;
        if (h == 2.0 || h == 0.0)
        {
          EXPECT_TRUE(AlphaNonDecreasing(scene, 128)) << label;
        }
      }
    }
  }
}

TEST(GradientStep, WholeSpecularPowersAreRaisedAsPowRaisesThem)
{
  // A whole specular power p is the shader's constant, x^p taken by multiplying squares
  // (vtkRayMarchFeatureSet::SpecularPower); p + 1e-3 is not whole, so GLSL's pow raises it.
  // The two agree within what 1e-3 in the power moves: |x^p (x^1e-3 - 1)| <= 1e-3 / (e p),
  // under 4e-4 for p >= 1, plus pow's own rounding. The specular term is made large
  // (Specular 1) and checked to show: without it the frame moves by more than 0.02 (0.06 at
  // p = 127, whose highlight is the smallest).
  auto image = Phantom(24, VTK_FLOAT);
  Scene scene(image, 48);
  scene.Ramp(image->GetScalarRange(), 0.3);
  scene.Property->ShadeOn();
  scene.Property->SetAmbient(0.1);
  scene.Property->SetDiffuse(0.3);
  scene.Property->SetSpecular(1.0);
  for (double p : { 1.0, 2.0, 10.0, 37.0, 127.0 })
  {
    const std::string label = "specular power " + Fmt(p);
    scene.Property->SetSpecularPower(p);
    const Frame whole = Checked(scene, label, 0);
    EXPECT_NE(std::string(scene.Mapper->GetLastFragmentShaderSource())
                .find("#define RAYMARCH_SPECULAR_POWER " + std::to_string(static_cast<int>(p))),
      std::string::npos)
      << label;
    scene.Property->SetSpecularPower(p + 1e-3);
    const Frame raised = Checked(scene, label + " + 1e-3", 0);
    EXPECT_EQ(std::string(scene.Mapper->GetLastFragmentShaderSource())
                .find("#define RAYMARCH_SPECULAR_POWER"),
      std::string::npos)
      << label;
    EXPECT_GT(Coverage(whole), 0.05) << label;
    const double difference = MaxDifference(whole, raised);
    EXPECT_LE(difference, 1e-3) << label;
    scene.Property->SetSpecular(0.0);
    const double specular = MaxDifference(whole, Checked(scene, label + ", no specular", 0));
    EXPECT_GT(specular, 0.02) << label;
    std::cout << label << ": largest difference from pow's " << difference
              << ", the specular term's " << specular << "\n";
    scene.Property->SetSpecular(1.0);
  }
}

TEST(GradientStep, PrecomputedGradientsGiveTheTapsNormalOnLinearRamps)
{
  // On a linear ramp both gradients are the ramp's slope wherever neither reaches the
  // volume's faces (the taps' central difference of a linear function, and the trilinear
  // interpolation of the same constant at the grid points), so the normals, and the shaded
  // images, agree to rounding. Ramps f = 8 i along x, y and z in turn (each axis's channel
  // of the texture); the opacity is 0 outside f in (80, 160) (i in (10, 20)), more than
  // h (32 / 31) texels, h <= 2, from the faces the ramp varies along, and the gradient
  // across the ramp is 0 up to the faces. (Across a diagonal ramp the taps differ by up to
  // 2.8/255 at h = 0.5, shrinking as 1 / h: llvmpipe's 8-bit filtering weights, amplified by
  // 1 / 2h in the taps, as docs/performance.md notes for the isosurface.)
  std::string figures;
  for (int axis = 0; axis < 3; ++axis)
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(32, 32, 32);
    image->AllocateScalars(VTK_FLOAT, 1);
    for (int k = 0; k < 32; ++k)
    {
      for (int j = 0; j < 32; ++j)
      {
        for (int i = 0; i < 32; ++i)
        {
          const int index[3] = { i, j, k };
          image->SetScalarComponentFromDouble(i, j, k, 0, 8.0 * index[axis]);
        }
      }
    }
    Scene scene(image, 48);
    scene.Opacity->RemoveAllPoints();
    scene.Opacity->AddPoint(0.0, 0.0);
    scene.Opacity->AddPoint(80.0, 0.0);
    scene.Opacity->AddPoint(120.0, 0.3);
    scene.Opacity->AddPoint(160.0, 0.0);
    scene.Opacity->AddPoint(248.0, 0.0);
    scene.Property->ShadeOn();
    for (double h : { 0.5, 1.0, 2.0 })
    {
      scene.Mapper->SetGradientStep(h);
      const std::string label = std::string("ramp along ") + "xyz"[axis] + ", h " + Fmt(h);
      scene.Mapper->PrecomputedGradientsOff();
      const Frame taps = Checked(scene, label + ", taps", 0);
      scene.Mapper->PrecomputedGradientsOn();
      const Frame texture = Checked(scene, label + ", precomputed", 0);
      EXPECT_NE(std::string(scene.Mapper->GetLastFragmentShaderSource()).find("in_gradients"),
        std::string::npos)
        << label << ": the precomputed gradients were not used";
      scene.Mapper->PrecomputedGradientsOff();
      const double difference = MaxDifference(taps, texture);
      EXPECT_GT(Coverage(taps), 0.05) << label;
      EXPECT_LE(difference, 1.0 / 255) << label;
      EXPECT_EQ(scene.Log->Errors, "") << label;
      figures += "\n  " + label + ": max |precomputed - taps| " + Fmt(difference * 255, 3) + "/255";
    }
  }
  Report("precomputed gradients vs taps:" + figures);
}
