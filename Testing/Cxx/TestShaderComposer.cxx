// The composed GLSL holds exactly the features that are on.
#include "vtkRayMarchShaderComposer.h"

#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace
{
bool Has(const std::string& source, const std::string& text)
{
  return source.find(text) != std::string::npos;
}
}

TEST(ShaderComposer, EveryHookIsFilledAndVTKsTagsRemain)
{
  vtkRayMarchFeatureSet features;
  const std::string fs = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(fs, "//RAYMARCH::"));
  EXPECT_TRUE(Has(fs, "//VTK::System::Dec"));
  EXPECT_TRUE(Has(fs, "//VTK::Output::Dec"));
  EXPECT_TRUE(Has(fs, "void main()"));
  EXPECT_TRUE(Has(vtkRayMarchShaderComposer::VertexShader(), "//VTK::System::Dec"));
}

TEST(ShaderComposer, ClassificationVariants)
{
  vtkRayMarchFeatureSet features;
  features.TransferFunction = true;
  const std::string table = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(table, "uniform sampler1D in_transferFunction;"));
  features.TransferFunction = false;
  const std::string gray = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(gray, "in_transferFunction"));
  EXPECT_TRUE(Has(gray, "vec3(d)"));
}

TEST(ShaderComposer, CompositingVariants)
{
  vtkRayMarchFeatureSet features;
  features.OpacityCorrected = false;
  const std::string firstOrder = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(firstOrder, "in_opacityExponent * src.a"));
  EXPECT_FALSE(Has(firstOrder, "RAYMARCH_OPACITY_CORRECTED"));
  features.OpacityCorrected = true;
  const std::string corrected = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(corrected, "in_opacityExponent * src.a"));
}

TEST(ShaderComposer, NoNoiseSamplerWithoutJitter)
{
  vtkRayMarchFeatureSet features;
  features.Jitter = false;
  EXPECT_FALSE(Has(vtkRayMarchShaderComposer::FragmentShader(features), "in_noiseTexture"));
  features.Jitter = true;
  EXPECT_TRUE(Has(vtkRayMarchShaderComposer::FragmentShader(features), "in_noiseTexture"));
}

TEST(ShaderComposer, NoPlaneLoopWithoutPlanes)
{
  vtkRayMarchFeatureSet features;
  features.ClippingPlanes = 0;
  const std::string none = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(none, "in_clippingPlanesTC"));
  EXPECT_FALSE(Has(none, "RAYMARCH_NUMBER_OF_PLANES"));
  features.Clip = vtkRayMarchFeatureSet::ClipKind::Planes;
  features.ClippingPlanes = 3;
  const std::string three = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(three, "#define RAYMARCH_NUMBER_OF_PLANES 3\n"));
  EXPECT_TRUE(Has(three, "uniform vec4 in_clippingPlanesTC[RAYMARCH_NUMBER_OF_PLANES];"));
}

TEST(ShaderComposer, NoDepthSamplerWithoutOpaqueGeometry)
{
  vtkRayMarchFeatureSet features;
  features.OpaqueDepth = false;
  EXPECT_FALSE(Has(vtkRayMarchShaderComposer::FragmentShader(features), "in_opaqueDepth"));
  features.OpaqueDepth = true;
  EXPECT_TRUE(Has(vtkRayMarchShaderComposer::FragmentShader(features), "in_opaqueDepth"));
}

TEST(ShaderComposer, EqualFeatureSetsGiveEqualSources)
{
  vtkRayMarchFeatureSet a, b;
  a.Jitter = b.Jitter = true;
  a.Clip = b.Clip = vtkRayMarchFeatureSet::ClipKind::Planes;
  a.ClippingPlanes = b.ClippingPlanes = 2;
  EXPECT_EQ(
    vtkRayMarchShaderComposer::FragmentShader(a), vtkRayMarchShaderComposer::FragmentShader(b));
  b.ClippingPlanes = 1;
  EXPECT_NE(
    vtkRayMarchShaderComposer::FragmentShader(a), vtkRayMarchShaderComposer::FragmentShader(b));
}

TEST(ShaderComposer, ReplaceHookOnlyTouchesItsLine)
{
  std::string source = "a\n//RAYMARCH::X\nb\n";
  EXPECT_TRUE(vtkRayMarchShaderComposer::ReplaceHook(source, "X", "code\n"));
  EXPECT_EQ(source, "a\ncode\nb\n");
  EXPECT_FALSE(vtkRayMarchShaderComposer::ReplaceHook(source, "Y", "other\n"));
  EXPECT_EQ(source, "a\ncode\nb\n");
}

namespace
{
// Every feature set the mapper can ask for.
std::vector<vtkRayMarchFeatureSet> AllFeatureSets()
{
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  std::vector<vtkRayMarchFeatureSet> all;
  for (int bits = 0; bits < 64; ++bits)
  {
    for (Blend blend : { Blend::Composite, Blend::IsoSurfaceVTK, Blend::IsoSurfaceLab })
    {
      for (int planes : { 0, 1, 8 })
      {
        vtkRayMarchFeatureSet f;
        f.TransferFunction = bits & 1;
        f.OpacityCorrected = (bits & 2) || blend == Blend::IsoSurfaceVTK;
        f.Jitter = bits & 4;
        f.OpaqueDepth = bits & 8;
        f.Shading = (bits & 16) || blend == Blend::IsoSurfaceLab;
        using Clip = vtkRayMarchFeatureSet::ClipKind;
        const bool wedge = (bits & 32) && planes == 0;
        f.Clip = wedge ? Clip::Wedge : (planes > 0 ? Clip::Planes : Clip::None);
        f.ClippingPlanes = wedge ? 0 : planes;
        f.Blend = blend;
        f.IsoValues = blend == Blend::Composite ? 0 : (bits % 3) + 1;
        all.push_back(f);
      }
    }
  }
  // The label map (composite blend), with each of the gradient's users.
  for (int bits = 0; bits < 8; ++bits)
  {
    vtkRayMarchFeatureSet f;
    f.LabelMap = true;
    f.Shading = bits & 1;
    f.GradientOpacity = bits & 2;
    f.LabelGradientOpacity = bits & 4;
    all.push_back(f);
  }
  return all;
}

// The names declared "uniform <type> <name>..." in a GLSL source.
std::vector<std::string> UniformNames(const std::string& source)
{
  std::vector<std::string> names;
  std::string::size_type at = 0;
  while ((at = source.find("\nuniform ", at)) != std::string::npos)
  {
    const auto typeEnd = source.find(' ', at + 9);
    auto nameEnd = source.find_first_of(";[", typeEnd + 1);
    names.push_back(source.substr(typeEnd + 1, nameEnd - typeEnd - 1));
    at = nameEnd;
  }
  return names;
}

size_t Count(const std::string& source, const std::string& word)
{
  size_t count = 0;
  for (auto at = source.find(word); at != std::string::npos; at = source.find(word, at + 1))
  {
    ++count;
  }
  return count;
}
}

TEST(ShaderComposer, NoVariantDeclaresAnUnusedUniform)
{
  for (const auto& features : AllFeatureSets())
  {
    const std::string fs = vtkRayMarchShaderComposer::FragmentShader(features);
    ASSERT_GE(UniformNames(fs).size(), 8u) << "the uniform parser found nothing";
    for (const std::string& name : UniformNames(fs))
    {
      EXPECT_GE(Count(fs, name), 2u) << name << " is declared but never used";
    }
  }
}

TEST(ShaderComposer, NoGradientCodeWithoutShading)
{
  vtkRayMarchFeatureSet features;
  features.Shading = false;
  const std::string plain = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(plain, "computeGradient"));
  EXPECT_FALSE(Has(plain, "in_gradientStepTC"));
  EXPECT_FALSE(Has(plain, "in_shading"));
  features.Shading = true;
  const std::string shaded = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(shaded, "computeGradient"));
  EXPECT_TRUE(Has(shaded, "uniform vec4 in_shading;"));
}

TEST(ShaderComposer, IsoSurfaceAndWedgeOnlyWhenAsked)
{
  vtkRayMarchFeatureSet features;
  const std::string composite = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(composite, "in_isoValues"));
  EXPECT_FALSE(Has(composite, "in_wedgePlanesTC"));
  features.Blend = vtkRayMarchFeatureSet::BlendKind::IsoSurfaceVTK;
  features.IsoValues = 2;
  const std::string iso = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(iso, "#define RAYMARCH_NUMBER_OF_ISO_VALUES 2\n"));
  EXPECT_TRUE(Has(iso, "in_isoValues"));
  features.Blend = vtkRayMarchFeatureSet::BlendKind::Composite;
  features.Clip = vtkRayMarchFeatureSet::ClipKind::Wedge;
  EXPECT_TRUE(Has(vtkRayMarchShaderComposer::FragmentShader(features), "in_wedgePlanesTC"));
}

TEST(ShaderComposer, EveryFeatureSetGivesItsOwnSource)
{
  // Different feature sets never share a source (so the cache cannot mix them up), and
  // composing twice gives the same text (so the cache compiles each variant once).
  const auto all = AllFeatureSets();
  std::set<std::string> sources;
  size_t distinct = 0;
  for (size_t i = 0; i < all.size(); ++i)
  {
    bool seen = false;
    for (size_t j = 0; j < i && !seen; ++j)
    {
      seen = all[j] == all[i];
    }
    distinct += !seen;
    sources.insert(vtkRayMarchShaderComposer::FragmentShader(all[i]));
    EXPECT_EQ(vtkRayMarchShaderComposer::FragmentShader(all[i]),
      vtkRayMarchShaderComposer::FragmentShader(all[i]));
  }
  EXPECT_EQ(sources.size(), distinct);
}

TEST(ShaderComposer, EveryFeatureTakesPartInEquality)
{
  // The shader cache keys on the source, the mapper recomposes when the feature set differs:
  // a member left out of the comparison would keep a stale shader.
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  const vtkRayMarchFeatureSet base;
  std::vector<std::function<void(vtkRayMarchFeatureSet&)>> changes = {
    [](vtkRayMarchFeatureSet& f) { f.TransferFunction = !f.TransferFunction; },
    [](vtkRayMarchFeatureSet& f) { f.OpacityCorrected = !f.OpacityCorrected; },
    [](vtkRayMarchFeatureSet& f) { f.Jitter = !f.Jitter; },
    [](vtkRayMarchFeatureSet& f) { f.ClippingPlanes = 3; },
    [](vtkRayMarchFeatureSet& f) { f.Clip = vtkRayMarchFeatureSet::ClipKind::Wedge; },
    [](vtkRayMarchFeatureSet& f) { f.Cropping = !f.Cropping; },
    [](vtkRayMarchFeatureSet& f) { f.OpaqueDepth = !f.OpaqueDepth; },
    [](vtkRayMarchFeatureSet& f) { f.Blend = Blend::IsoSurfaceLab; },
    [](vtkRayMarchFeatureSet& f) { f.IsoValues = 2; },
    [](vtkRayMarchFeatureSet& f) { f.Shading = !f.Shading; },
    [](vtkRayMarchFeatureSet& f) { f.LightComplexity = 3; },
    [](vtkRayMarchFeatureSet& f) { f.SpecularPower = 10; },
    [](vtkRayMarchFeatureSet& f) { f.GradientOpacity = !f.GradientOpacity; },
    [](vtkRayMarchFeatureSet& f) { f.RefinementSteps = 4; },
    [](vtkRayMarchFeatureSet& f) { f.IsoSurfaceDepth = !f.IsoSurfaceDepth; },
    [](vtkRayMarchFeatureSet& f) { f.EmptySpaceSkipping = !f.EmptySpaceSkipping; },
    [](vtkRayMarchFeatureSet& f) { f.InteriorEmptySpaceSkipping = !f.InteriorEmptySpaceSkipping; },
    [](vtkRayMarchFeatureSet& f) { f.PreIntegrated = !f.PreIntegrated; },
    [](vtkRayMarchFeatureSet& f) { f.FirstSampleAlways = !f.FirstSampleAlways; },
    [](vtkRayMarchFeatureSet& f) { f.ClippedVoxelIntensity = !f.ClippedVoxelIntensity; },
    [](vtkRayMarchFeatureSet& f) { f.CoverageSamples = 8; },
    [](vtkRayMarchFeatureSet& f) { f.PrecomputedGradients = !f.PrecomputedGradients; },
    [](vtkRayMarchFeatureSet& f) { f.Piece = !f.Piece; },
    [](vtkRayMarchFeatureSet& f) { f.Brick = !f.Brick; },
    [](vtkRayMarchFeatureSet& f) { f.BrickReadsFront = !f.BrickReadsFront; },
    [](vtkRayMarchFeatureSet& f) { f.Components = vtkRayMarchFeatureSet::ComponentKind::RGBA; },
    [](vtkRayMarchFeatureSet& f) { f.ComponentCount = 4; },
    [](vtkRayMarchFeatureSet& f) { f.TransferFunction2D = !f.TransferFunction2D; },
    [](vtkRayMarchFeatureSet& f) { f.BinaryMask = !f.BinaryMask; },
    [](vtkRayMarchFeatureSet& f) { f.LabelMap = !f.LabelMap; },
    [](vtkRayMarchFeatureSet& f) { f.LabelGradientOpacity = !f.LabelGradientOpacity; },
  };
  for (size_t i = 0; i < changes.size(); ++i)
  {
    vtkRayMarchFeatureSet changed = base;
    changes[i](changed);
    EXPECT_NE(changed, base) << "change " << i;
  }
  // ... and it must be all of them: the struct holds no member these changes miss.
  EXPECT_EQ(std::tuple_size<decltype(base.Tie())>::value, changes.size());
}

TEST(ShaderComposer, AWholeSpecularPowerIsAConstant)
{
  vtkRayMarchFeatureSet features;
  features.Shading = true;
  features.LightComplexity = 1;
  const std::string powered = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(powered, "#define RAYMARCH_SPECULAR_POWER"));
  EXPECT_TRUE(Has(powered, "pow(x, in_shading.w)"));
  features.SpecularPower = 10;
  EXPECT_TRUE(Has(
    vtkRayMarchShaderComposer::FragmentShader(features), "#define RAYMARCH_SPECULAR_POWER 10\n"));
  features.LightComplexity = 3; // the scene's lights take it too
  EXPECT_TRUE(Has(
    vtkRayMarchShaderComposer::FragmentShader(features), "#define RAYMARCH_SPECULAR_POWER 10\n"));
}

TEST(ShaderComposer, BricksMarchTheWholeRay)
{
  vtkRayMarchFeatureSet features;
  features.Piece = true;
  const std::string piece = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(piece, "#define RAYMARCH_BRICK"));
  features.Brick = true;
  const std::string brick = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(brick, "#define RAYMARCH_BRICK"));
  EXPECT_TRUE(Has(brick, "#define RAYMARCH_PIECE"));
  EXPECT_FALSE(Has(brick, "#define RAYMARCH_BRICK_READS_FRONT"));
  features.BrickReadsFront = true; // front to back, reading the opacity in front
  EXPECT_TRUE(
    Has(vtkRayMarchShaderComposer::FragmentShader(features), "#define RAYMARCH_BRICK_READS_FRONT"));
}

TEST(ShaderComposer, TheBricksProjectionsAreResolvedWithTheirClassification)
{
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  vtkRayMarchFeatureSet features;
  features.Blend = Blend::MinimumIntensity;
  features.TransferFunction = true;
  const std::string table = vtkRayMarchShaderComposer::BrickResolveShader(features);
  EXPECT_TRUE(Has(table, "vec4 resolvePartial(vec4 partial)"));
  EXPECT_TRUE(Has(table, "#define RAYMARCH_MINIMUM_INTENSITY"));
  EXPECT_TRUE(Has(table, "uniform sampler1D in_transferFunction"));
  EXPECT_FALSE(Has(table, "//RAYMARCH::"));
  features.TransferFunction = false;
  features.Blend = Blend::AverageIntensity;
  const std::string grey = vtkRayMarchShaderComposer::BrickResolveShader(features);
  EXPECT_FALSE(Has(grey, "in_transferFunction"));
  EXPECT_FALSE(Has(grey, "RAYMARCH_MINIMUM_INTENSITY"));
  EXPECT_TRUE(Has(grey, "averageColour"));
}

TEST(ShaderComposer, PrecomputedGradientsReplaceTheTaps)
{
  vtkRayMarchFeatureSet features;
  features.Shading = true;
  const std::string taps = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(taps, "#define RAYMARCH_PRECOMPUTED_GRADIENTS"));
  features.PrecomputedGradients = true;
  const std::string texture = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(texture, "#define RAYMARCH_PRECOMPUTED_GRADIENTS"));
  EXPECT_TRUE(Has(texture, "uniform sampler3D in_gradients;"));
}

TEST(ShaderComposer, SkippingAndPreIntegrationOnlyWhenAsked)
{
  vtkRayMarchFeatureSet features;
  const std::string plain = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(plain, "in_occupancy"));
  EXPECT_FALSE(Has(plain, "in_preIntegrated"));
  features.EmptySpaceSkipping = true;
  const std::string bounds = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(bounds, "uniform sampler3D in_occupancy;"));
  EXPECT_FALSE(Has(bounds, "#define RAYMARCH_SKIP_INTERIOR"));
  features.InteriorEmptySpaceSkipping = true;
  EXPECT_TRUE(
    Has(vtkRayMarchShaderComposer::FragmentShader(features), "#define RAYMARCH_SKIP_INTERIOR"));
  features.InteriorEmptySpaceSkipping = false;
  features.EmptySpaceSkipping = false;
  features.PreIntegrated = true;
  const std::string pre = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(pre, "uniform sampler2D in_preIntegrated;"));
  EXPECT_FALSE(Has(pre, "in_transferFunction"));
}

TEST(ShaderComposer, ComponentsOnlyWhenAsked)
{
  // One component: no component code at all (the bare source as before). 2 to 4: their
  // classification and blend, each mode declaring only the tables it reads, none unused.
  using Kind = vtkRayMarchFeatureSet::ComponentKind;
  vtkRayMarchFeatureSet features;
  const std::string plain = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(plain, "in_component"));
  EXPECT_FALSE(Has(plain, "RAYMARCH_COMPONENTS"));
  struct Mode
  {
    Kind Mode;
    int Count;
    const char* Define;
  };
  for (const Mode& mode : { Mode{ Kind::Independent, 2, "RAYMARCH_COMPONENTS_INDEPENDENT" },
         Mode{ Kind::Independent, 3, "RAYMARCH_COMPONENTS_INDEPENDENT" },
         Mode{ Kind::Independent, 4, "RAYMARCH_COMPONENTS_INDEPENDENT" },
         Mode{ Kind::ColorOpacity, 2, "RAYMARCH_COMPONENTS_COLOR_OPACITY" },
         Mode{ Kind::RGBA, 4, "RAYMARCH_COMPONENTS_RGBA" } })
  {
    features.Components = mode.Mode;
    features.ComponentCount = mode.Count;
    const std::string fs = vtkRayMarchShaderComposer::FragmentShader(features);
    EXPECT_TRUE(Has(fs, "#define RAYMARCH_COMPONENTS " + std::to_string(mode.Count) + "\n"));
    EXPECT_TRUE(Has(fs, std::string("#define ") + mode.Define + "\n"));
    EXPECT_TRUE(Has(fs, "classifyComponents(d)"));
    EXPECT_FALSE(Has(fs, "in_transferFunction")) << "the one-component table";
    EXPECT_FALSE(Has(fs, "void composite(inout vec4 acc, vec4 src)\n"))
      << "the blend composites premultiplied colour itself";
    EXPECT_TRUE(Has(fs, "uniform sampler1D in_componentTable0;"));
    // Shaded, each colour is lit before the components combine.
    features.Shading = true;
    features.LightComplexity = 1;
    const std::string shaded = vtkRayMarchShaderComposer::FragmentShader(features);
    EXPECT_TRUE(Has(shaded, "#define RAYMARCH_SHADING\n"));
    EXPECT_TRUE(Has(shaded, "componentGradients(posTC, g);"));
    features.Shading = false;
    features.LightComplexity = 0;
  }
}

TEST(ShaderComposer, TransferFunction2DOnlyWhenAsked)
{
  // TF_2D: the 2D table, the gradient's magnitude and its blend; without it none of them.
  vtkRayMarchFeatureSet features;
  const std::string plain = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(plain, "in_transferFunction2D"));
  EXPECT_FALSE(Has(plain, "vec4 classify2D(float density, vec3 gradientTextureAxes)"));
  features.TransferFunction2D = true;
  const std::string fs = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(fs, "uniform sampler2D in_transferFunction2D;"));
  EXPECT_TRUE(Has(fs, "uniform vec3 in_gradientMagnitudeScale;"));
  EXPECT_TRUE(Has(fs, "classify2D(density, gradient)"));
  EXPECT_FALSE(Has(fs, "uniform sampler1D in_transferFunction;")) << "the 1D table";
  EXPECT_FALSE(Has(fs, "in_gradientOpacity")) << "VTK reads no 1D gradient opacity under TF_2D";
  for (const std::string& name : UniformNames(fs))
  {
    EXPECT_GE(Count(fs, name), 2u) << name << " is declared but never used";
  }
}

TEST(ShaderComposer, BinaryMaskOnlyWhenAsked)
{
  // The mask tests its texel before what the ClipSample file removes (cropping here), which
  // keeps its own test under another name; without a mask neither the sampler nor the name.
  vtkRayMarchFeatureSet features;
  features.Cropping = true;
  const std::string plain = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(plain, "in_mask"));
  EXPECT_FALSE(Has(plain, "sampleIsClippedUnmasked"));
  features.BinaryMask = true;
  const std::string masked = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(masked, "uniform sampler3D in_mask;"));
  EXPECT_TRUE(Has(masked, "#define sampleIsClipped sampleIsClippedUnmasked\n"));
  EXPECT_TRUE(Has(masked, "return mask <= 0.0 || sampleIsClippedUnmasked(posTC);"));
  EXPECT_TRUE(Has(masked, "in_cropFlags")) << "cropping kept";
}

TEST(ShaderComposer, LabelMapOnlyWhenAsked)
{
  // The label map's blend reads the mask, its table and (only with a label's gradient
  // opacity) the gradient-opacity table; a plain composite blend has none of them.
  vtkRayMarchFeatureSet features;
  const std::string plain = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(plain, "in_mask"));
  EXPECT_FALSE(Has(plain, "in_labelMapTable"));
  features.LabelMap = true;
  const std::string labels = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(labels, "uniform sampler3D in_mask;"));
  EXPECT_TRUE(Has(labels, "uniform sampler2D in_labelMapTable;"));
  EXPECT_FALSE(Has(labels, "in_labelMapGradientOpacity"));
  EXPECT_FALSE(Has(labels, "vec3 computeGradientTextureAxes(vec3 posTC)"))
    << "no gradient without its users";
  features.LabelGradientOpacity = true;
  const std::string gradient = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_TRUE(Has(gradient, "uniform sampler2D in_labelMapGradientOpacity;"));
  EXPECT_TRUE(Has(gradient, "vec3 computeGradientTextureAxes(vec3 posTC)"));
  EXPECT_FALSE(Has(gradient, "#define RAYMARCH_GRADIENT_OPACITY")) << "not the property's table";
}
