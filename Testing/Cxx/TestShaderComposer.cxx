// The composed GLSL holds exactly the features that are on.
#include "vtkRayMarchShaderComposer.h"

#include <gtest/gtest.h>

#include <string>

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
  EXPECT_TRUE(Has(table, "uniform sampler2D in_transferFunction;"));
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
  EXPECT_TRUE(Has(firstOrder, "uniform float in_stepLength;"));
  EXPECT_FALSE(Has(firstOrder, "RAYMARCH_OPACITY_CORRECTED"));
  features.OpacityCorrected = true;
  const std::string corrected = vtkRayMarchShaderComposer::FragmentShader(features);
  EXPECT_FALSE(Has(corrected, "in_stepLength"));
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
