// What the mapper's settings, the property and the scene ask of the shader: the feature
// set each frame is drawn with, worked out without OpenGL.
#include "vtkRayMarchFeatureSelector.h"
#include "vtkRayMarchLighting.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkActor.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <functional>

namespace
{
using Blend = vtkRayMarchFeatureSet::BlendKind;
using Clip = vtkRayMarchFeatureSet::ClipKind;
using Components = vtkRayMarchFeatureSet::ComponentKind;
const double Range[2] = { 0.0, 100.0 };

struct Scene
{
  vtkNew<vtkRayMarchVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  bool OtherProps = false;
  int Planes = 0;
  int Components = 1;
  int LightComplexity = 1; // VTK's headlight

  vtkRayMarchFeatureSelection Select(bool expectOk = true)
  {
    vtkRayMarchFeatureSelection selection;
    const bool ok = vtkRayMarchFeatureSelector::Select(this->Mapper,
      this->Property,
      this->OtherProps,
      this->Planes,
      Range,
      selection,
      0,
      this->LightComplexity,
      this->Components);
    EXPECT_EQ(ok, expectOk) << selection.Error;
    EXPECT_EQ(ok, selection.Error.empty());
    return selection;
  }
};
}

TEST(FeatureSelector, DefaultsAreVTKsCompositeBlend)
{
  Scene scene;
  const vtkRayMarchFeatureSet f = scene.Select().Features;
  EXPECT_EQ(f.Blend, Blend::Composite);
  EXPECT_TRUE(f.TransferFunction);
  EXPECT_TRUE(f.OpacityCorrected);
  EXPECT_FALSE(f.Jitter);
  EXPECT_FALSE(f.OpaqueDepth);
  EXPECT_EQ(f.Clip, Clip::None);
  EXPECT_EQ(f.ClippingPlanes, 0);
  EXPECT_FALSE(f.Shading);
  EXPECT_FALSE(f.PreIntegrated);
  // Skipping to the ray's bounds is ours, on by default (the same image); its interior leaps
  // are not (issue #19's figures).
  EXPECT_TRUE(f.EmptySpaceSkipping);
  EXPECT_FALSE(f.InteriorEmptySpaceSkipping);
  EXPECT_EQ(f.Components, Components::One);
  EXPECT_EQ(f.ComponentCount, 1);
}

TEST(FeatureSelector, MapperSettingsTurnFeaturesOn)
{
  Scene scene;
  scene.Mapper->SetClassificationToGrayscale();
  scene.Mapper->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER);
  scene.Mapper->UseJitteringOn();
  scene.OtherProps = true;
  const vtkRayMarchFeatureSet f = scene.Select().Features;
  EXPECT_FALSE(f.TransferFunction);
  EXPECT_FALSE(f.OpacityCorrected);
  EXPECT_TRUE(f.Jitter);
  EXPECT_TRUE(f.OpaqueDepth);
  scene.Mapper->SetClassificationToLookupTable();
  EXPECT_TRUE(scene.Select().Features.TransferFunction);
}

TEST(FeatureSelector, ClippingKinds)
{
  Scene scene;
  scene.Planes = 3;
  EXPECT_EQ(scene.Select().Features.Clip, Clip::PlanesVTK); // VTKCompatible by default
  EXPECT_EQ(scene.Select().Features.ClippingPlanes, 3);
  scene.Mapper->VTKCompatibleOff();
  EXPECT_EQ(scene.Select().Features.Clip, Clip::Planes);
  scene.Mapper->SetClipMode(vtkRayMarchVolumeMapper::CLIP_WEDGE);
  EXPECT_EQ(scene.Select().Features.Clip, Clip::Wedge);
  EXPECT_EQ(scene.Select().Features.ClippingPlanes, 0);
  scene.Planes = 1;
  EXPECT_NE(scene.Select(false).Error.find("wedge"), std::string::npos);
  scene.Planes = 0; // no planes: nothing to clip, whatever the mode
  EXPECT_EQ(scene.Select().Features.Clip, Clip::None);
  scene.Mapper->SetClipMode(vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
  scene.Planes = 9;
  EXPECT_NE(scene.Select(false).Error.find("at most 8"), std::string::npos);
}

TEST(FeatureSelector, UnsupportedBlendModeIsAnError)
{
  Scene scene;
  scene.Mapper->SetBlendMode(vtkVolumeMapper::SLICE_BLEND);
  EXPECT_NE(scene.Select(false).Error.find("blend mode"), std::string::npos);
}

TEST(FeatureSelector, ProjectionsAreUnshadedAndUncorrected)
{
  // VTK 9.1 shades only composite and isosurface blends, and its projections read the
  // table's opacity as it is; skipping and pre-integration are the composite blend's.
  const std::pair<int, Blend> modes[] = {
    { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, Blend::MaximumIntensity },
    { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, Blend::MinimumIntensity },
    { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, Blend::AverageIntensity },
    { vtkVolumeMapper::ADDITIVE_BLEND, Blend::Additive },
  };
  for (const auto& mode : modes)
  {
    Scene scene;
    scene.Property->ShadeOn();
    scene.Mapper->EmptySpaceSkippingOn();
    scene.Mapper->PreIntegrationOn();
    scene.Mapper->SetBlendMode(mode.first);
    const auto features = scene.Select().Features;
    EXPECT_EQ(features.Blend, mode.second) << mode.first;
    EXPECT_FALSE(features.Shading) << mode.first;
    EXPECT_FALSE(features.OpacityCorrected) << mode.first;
    EXPECT_FALSE(features.EmptySpaceSkipping) << mode.first;
    EXPECT_FALSE(features.PreIntegrated) << mode.first;
  }
}

TEST(FeatureSelector, ShadingAndPreIntegrationAndSkipping)
{
  Scene scene;
  scene.Mapper->PreIntegrationOn();
  scene.Mapper->EmptySpaceSkippingOn();
  vtkRayMarchFeatureSet f = scene.Select().Features;
  EXPECT_TRUE(f.PreIntegrated);
  EXPECT_FALSE(f.EmptySpaceSkipping); // pre-integration replaces skipping
  scene.Property->ShadeOn();
  f = scene.Select().Features;
  EXPECT_TRUE(f.Shading);
  EXPECT_FALSE(f.PreIntegrated); // pre-integration is unshaded only
  EXPECT_TRUE(f.EmptySpaceSkipping);
  EXPECT_FALSE(f.InteriorEmptySpaceSkipping); // the mapper's default
  scene.Mapper->InteriorEmptySpaceSkippingOn();
  EXPECT_TRUE(scene.Select().Features.InteriorEmptySpaceSkipping);
  scene.Mapper->EmptySpaceSkippingOff();
  EXPECT_FALSE(scene.Select().Features.InteriorEmptySpaceSkipping); // only with skipping
  scene.Mapper->InteriorEmptySpaceSkippingOff();
  scene.Mapper->EmptySpaceSkippingOn();
  scene.Property->ShadeOff();
  scene.Mapper->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER);
  EXPECT_FALSE(scene.Select().Features.PreIntegrated); // needs opacity correction
}

TEST(FeatureSelector, AWholeSpecularPowerIsTheShadersConstant)
{
  Scene scene;
  EXPECT_EQ(scene.Select().Features.SpecularPower, -1); // unshaded: no specular term
  scene.Property->ShadeOn();
  EXPECT_EQ(scene.Select().Features.SpecularPower, 10); // vtkVolumeProperty's default
  for (double p : { 0.0, 1.0, 37.0, 127.0 })
  {
    scene.Property->SetSpecularPower(p);
    EXPECT_EQ(scene.Select().Features.SpecularPower, static_cast<int>(p)) << p;
  }
  for (double p : { 10.5, 0.25, 128.0, 1e6 })
  {
    scene.Property->SetSpecularPower(p);
    EXPECT_EQ(scene.Select().Features.SpecularPower, -1) << p; // GLSL's pow
  }
  scene.Property->SetSpecularPower(10.0);
  for (int lights : { 2, 3 })
  {
    scene.LightComplexity = lights;
    EXPECT_EQ(scene.Select().Features.SpecularPower, 10) << lights; // the scene's lights too
  }
  scene.LightComplexity = 0; // no light on: nothing is lit
  EXPECT_EQ(scene.Select().Features.SpecularPower, -1);
  scene.LightComplexity = 1;
  scene.Mapper->SetBlendModeToIsoSurface();
  EXPECT_EQ(scene.Select().Features.SpecularPower, 10); // VTK's isosurface, shaded
  scene.Mapper->SetIsoSurfaceModel(vtkRayMarchVolumeMapper::LAB_ISOSURFACE);
  EXPECT_EQ(scene.Select().Features.SpecularPower, -1); // the lab's model has no power
}

TEST(FeatureSelector, IsoSurfaceNeedsValues)
{
  Scene scene;
  scene.Mapper->SetBlendModeToIsoSurface();
  scene.Property->GetIsoSurfaceValues()->SetNumberOfContours(0); // a new property has one
  EXPECT_NE(scene.Select(false).Error.find("iso values"), std::string::npos);
}

TEST(FeatureSelector, VTKIsoSurfaceSortsItsValuesAndNamesUnreachableOnes)
{
  Scene scene;
  scene.Mapper->SetBlendModeToIsoSurface();
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 70.0);
  scene.Property->GetIsoSurfaceValues()->SetValue(1, 30.0);
  scene.Property->GetIsoSurfaceValues()->SetValue(2, 100.0); // VTK's model: never passed
  scene.Mapper->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER);
  scene.Mapper->SetIsoSurfaceRefinementSteps(3);
  const vtkRayMarchFeatureSelection s = scene.Select();
  EXPECT_EQ(s.Features.Blend, Blend::IsoSurfaceVTK);
  EXPECT_EQ(s.IsoValues, (std::vector<double>{ 30.0, 70.0, 100.0 }));
  EXPECT_EQ(s.Features.IsoValues, 3);
  EXPECT_EQ(s.UnreachableIsoValues, (std::vector<double>{ 100.0 }));
  EXPECT_TRUE(s.Features.OpacityCorrected); // crossings composite with "over"
  EXPECT_FALSE(s.Features.Shading);
  EXPECT_EQ(s.Features.RefinementSteps, 3);
  EXPECT_FALSE(s.Features.PreIntegrated);
  EXPECT_FALSE(s.Features.EmptySpaceSkipping);
}

TEST(FeatureSelector, LabIsoSurfaceTakesTheFirstValueShaded)
{
  Scene scene;
  scene.Mapper->SetBlendModeToIsoSurface();
  scene.Mapper->SetIsoSurfaceModel(vtkRayMarchVolumeMapper::LAB_ISOSURFACE);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 70.0);
  scene.Property->GetIsoSurfaceValues()->SetValue(1, 30.0);
  scene.Property->GetIsoSurfaceValues()->SetValue(2, 100.0); // the lab's model reaches it
  const vtkRayMarchFeatureSelection s = scene.Select();
  EXPECT_EQ(s.Features.Blend, Blend::IsoSurfaceLab);
  EXPECT_EQ(s.IsoValues, (std::vector<double>{ 70.0 }));
  EXPECT_EQ(s.Features.IsoValues, 1);
  EXPECT_TRUE(s.Features.Shading);
  EXPECT_TRUE(s.UnreachableIsoValues.empty());
}

TEST(FeatureSelector, IsoSurfaceDepthReadsTheOpaqueDepth)
{
  Scene scene;
  scene.Mapper->SetBlendModeToIsoSurface();
  scene.Mapper->RenderIsoSurfaceDepthOn();
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 50.0);
  const vtkRayMarchFeatureSet f = scene.Select().Features;
  EXPECT_TRUE(f.IsoSurfaceDepth);
  EXPECT_TRUE(f.OpaqueDepth);
}

TEST(FeatureSelector, OtherPropsAreVisibleNonVolumes)
{
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkVolume> volume, otherVolume;
  ren->AddViewProp(volume);
  ren->AddViewProp(otherVolume);
  EXPECT_FALSE(vtkRayMarchFeatureSelector::SceneHasOtherProps(ren, volume));
  vtkNew<vtkActor> actor;
  actor->VisibilityOff();
  ren->AddViewProp(actor);
  EXPECT_FALSE(vtkRayMarchFeatureSelector::SceneHasOtherProps(ren, volume));
  actor->VisibilityOn();
  EXPECT_TRUE(vtkRayMarchFeatureSelector::SceneHasOtherProps(ren, volume));
}

TEST(FeatureSelector, GradientOpacityOnlyWhereItChangesSomething)
{
  Scene scene;
  EXPECT_FALSE(scene.Select().Features.GradientOpacity); // a new property has none
  scene.Property->GetGradientOpacity(); // reading it makes VTK's default, 1 everywhere
  EXPECT_FALSE(scene.Select().Features.GradientOpacity);
  vtkNew<vtkPiecewiseFunction> ramp;
  ramp->AddPoint(0, 0.2);
  ramp->AddPoint(100, 1.0);
  scene.Property->SetGradientOpacity(ramp);
  EXPECT_TRUE(scene.Select().Features.GradientOpacity);
  scene.Mapper->PreIntegrationOn(); // pre-integration has no gradient: it steps aside
  EXPECT_FALSE(scene.Select().Features.PreIntegrated);
  scene.Property->DisableGradientOpacityOn();
  EXPECT_FALSE(scene.Select().Features.GradientOpacity);
  scene.Property->DisableGradientOpacityOff();
  scene.Mapper->SetBlendModeToMaximumIntensity();
  EXPECT_NE(scene.Select(false).Error.find("gradient opacity"), std::string::npos);
}

TEST(FeatureSelector, CroppingOnlyWhereItRemovesARegion)
{
  Scene scene;
  scene.Mapper->CroppingOn();
  scene.Mapper->SetCroppingRegionFlags(0x7ffffff); // every region kept: nothing to test
  EXPECT_FALSE(scene.Select().Features.Cropping);
  scene.Mapper->SetCroppingRegionFlagsToSubVolume();
  EXPECT_TRUE(scene.Select().Features.Cropping);
  scene.Mapper->CroppingOff();
  EXPECT_FALSE(scene.Select().Features.Cropping);
  scene.Mapper->CroppingOn();
  scene.Mapper->SetClipMode(vtkRayMarchVolumeMapper::CLIP_WEDGE);
  scene.Planes = 2;
  EXPECT_NE(scene.Select(false).Error.find("cropping"), std::string::npos);
}

TEST(FeatureSelector, TwoDimensionalTransferFunctions)
{
  // TF_2D (rendered as VTK since issue #17): its own feature, composite, shaded or not, no
  // 1D gradient opacity, no skipping; refused without a usable 2D function or with what it
  // is not rendered with.
  Scene scene;
  scene.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
  EXPECT_NE(scene.Select(false).Error.find("SetTransferFunction2D"), std::string::npos)
    << "no 2D function set";
  // (vtkVolumeProperty itself takes only 2D images of 4 float components.)
  vtkNew<vtkImageData> function;
  function->SetDimensions(8, 4, 1);
  function->AllocateScalars(VTK_FLOAT, 4);
  scene.Property->SetTransferFunction2D(function);
  scene.Mapper->EmptySpaceSkippingOn();
  const vtkRayMarchFeatureSet f = scene.Select().Features;
  EXPECT_TRUE(f.TransferFunction2D);
  EXPECT_FALSE(f.GradientOpacity);
  EXPECT_FALSE(f.EmptySpaceSkipping);
  scene.Property->ShadeOn();
  EXPECT_TRUE(scene.Select().Features.Shading);
  EXPECT_TRUE(scene.Select().Features.TransferFunction2D);
  scene.Property->ShadeOff();
  scene.Mapper->SetBlendModeToMaximumIntensity();
  EXPECT_NE(scene.Select(false).Error.find("blend mode"), std::string::npos);
  scene.Mapper->SetBlendModeToComposite();
  scene.Components = 2;
  EXPECT_NE(scene.Select(false).Error.find("several components"), std::string::npos);
  scene.Components = 1;
  scene.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  EXPECT_FALSE(scene.Select().Features.TransferFunction2D);
}

TEST(FeatureSelector, LightComplexityAsVTKCountsIt)
{
  // vtkOpenGLGPUVolumeRayCastMapper 9.1 (PreLoadData): 1 for one headlight of intensity 1,
  // 2 for anything else directional, 3 with a positional light; its tests run for every
  // light, switched off or not (a switched-off positional light beside the headlight: 3).
  vtkNew<vtkRenderer> ren;
  int count = -1;
  EXPECT_EQ(vtkRayMarchLighting::Complexity(ren, count), 0); // no light yet
  EXPECT_EQ(count, 0);
  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  ren->AddLight(headlight);
  EXPECT_EQ(vtkRayMarchLighting::Complexity(ren, count), 1);
  EXPECT_EQ(count, 1);
  headlight->SetIntensity(0.5);
  EXPECT_EQ(vtkRayMarchLighting::Complexity(ren, count), 2);
  headlight->SetIntensity(1.0);
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->PositionalOn();
  spot->SwitchOff();
  ren->AddLight(spot);
  EXPECT_EQ(vtkRayMarchLighting::Complexity(ren, count), 3);
  EXPECT_EQ(count, 1); // only the headlight is on
  ren->RemoveLight(spot);
  vtkNew<vtkLight> scene;
  scene->SetLightTypeToSceneLight();
  ren->AddLight(scene);
  EXPECT_EQ(vtkRayMarchLighting::Complexity(ren, count), 2);
  EXPECT_EQ(count, 2);
}

TEST(FeatureSelector, PrecomputedGradientsOnlyWhereAGradientIsTakenFromTheData)
{
  Scene scene;
  scene.Mapper->PrecomputedGradientsOn();
  // Unshaded, no gradient opacity: no gradient, nothing to precompute.
  EXPECT_FALSE(scene.Select().Features.PrecomputedGradients);
  scene.Property->ShadeOn();
  EXPECT_TRUE(scene.Select().Features.PrecomputedGradients);
  // Shaded isosurface: its hits' gradients too.
  scene.Mapper->SetBlendModeToIsoSurface();
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 50.0);
  EXPECT_TRUE(scene.Select().Features.PrecomputedGradients);
  scene.Mapper->SetBlendModeToComposite();
  // ClippedVoxelIntensity replaces the taps beyond a clipping plane: the texture holds the
  // data's gradient, so the taps are kept.
  scene.Property->SetUseClippedVoxelIntensity(1);
  scene.Planes = 1;
  const vtkRayMarchFeatureSet clipped = scene.Select().Features;
  EXPECT_TRUE(clipped.ClippedVoxelIntensity);
  EXPECT_FALSE(clipped.PrecomputedGradients);
  // Off by default.
  scene.Property->SetUseClippedVoxelIntensity(0);
  scene.Mapper->PrecomputedGradientsOff();
  EXPECT_FALSE(scene.Select().Features.PrecomputedGradients);
}

TEST(FeatureSelector, ComponentModesAsVTK)
{
  // VTK 9.1's modes: independent (its default) for 2 to 4, dependent 2 (colour, opacity)
  // and 4 (RGBA); the feature set keys on the mode and the count.
  Scene scene;
  for (int n : { 2, 3, 4 })
  {
    scene.Components = n;
    const vtkRayMarchFeatureSet f = scene.Select().Features;
    EXPECT_EQ(f.Components, Components::Independent) << n;
    EXPECT_EQ(f.ComponentCount, n);
  }
  scene.Property->IndependentComponentsOff();
  scene.Components = 2;
  EXPECT_EQ(scene.Select().Features.Components, Components::ColorOpacity);
  scene.Components = 4;
  const vtkRayMarchFeatureSet rgba = scene.Select().Features;
  EXPECT_EQ(rgba.Components, Components::RGBA);
  scene.Property->IndependentComponentsOn();
  EXPECT_NE(scene.Select().Features, rgba);
  // Skipping classifies one component: off for several (the same image, only slower).
  scene.Mapper->EmptySpaceSkippingOn();
  EXPECT_FALSE(scene.Select().Features.EmptySpaceSkipping);
  scene.Components = 1;
  EXPECT_TRUE(scene.Select().Features.EmptySpaceSkipping);
}

TEST(FeatureSelector, ComponentsAreShadedAsVTKShadesThem)
{
  // Shading is a feature of several components (each lit with its own gradient), with the
  // renderer's lights; its precomputed gradients are one component's, so not for them.
  Scene scene;
  scene.Components = 2;
  scene.Property->ShadeOn();
  scene.Mapper->PrecomputedGradientsOn();
  vtkRayMarchFeatureSet f = scene.Select().Features;
  EXPECT_TRUE(f.Shading);
  EXPECT_EQ(f.Components, Components::Independent);
  EXPECT_EQ(f.LightComplexity, 1);
  EXPECT_FALSE(f.PrecomputedGradients);
  scene.Property->IndependentComponentsOff();
  EXPECT_TRUE(scene.Select().Features.Shading);
  // Dependent components are lit with component 0's coefficients only, as VTK's.
  scene.Property->SetAmbient(1, 0.5);
  EXPECT_TRUE(scene.Select().Features.Shading);
}

TEST(FeatureSelector, WhatComponentsCannotBeRenderedWithIsRefused)
{
  auto refusal = [](const std::function<void(Scene&)>& set, int components)
  {
    Scene scene;
    scene.Components = components;
    set(scene);
    return scene.Select(false).Error;
  };
  const auto none = [](Scene&) {};
  EXPECT_NE(refusal(none, 5).find("1 to 4 components"), std::string::npos);
  EXPECT_NE(refusal([](Scene& s) { s.Property->IndependentComponentsOff(); }, 3)
              .find("IndependentComponents off"),
    std::string::npos);
  EXPECT_NE(
    refusal([](Scene& s) { s.Mapper->SetBlendModeToMaximumIntensity(); }, 2).find("blend mode"),
    std::string::npos);
  EXPECT_NE(refusal(
              [](Scene& s)
              {
                s.Property->ShadeOn();
                s.Property->SetAmbient(1, 0.5); // VTK lights component 1 with its own
              },
              2)
              .find("lighting coefficients"),
    std::string::npos);
  EXPECT_NE(
    refusal([](Scene& s) { s.Mapper->SetClassificationToGrayscale(); }, 4).find("GRAYSCALE"),
    std::string::npos);
  EXPECT_NE(refusal([](Scene& s) { s.Mapper->PreIntegrationOn(); }, 2).find("pre-integration"),
    std::string::npos);
  EXPECT_NE(
    refusal([](Scene& s) { s.Mapper->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER); }, 2)
      .find("first-order"),
    std::string::npos);
  EXPECT_NE(refusal(
              [](Scene& s)
              {
                vtkNew<vtkPiecewiseFunction> gradient;
                gradient->AddPoint(0.0, 0.0);
                gradient->AddPoint(10.0, 1.0);
                s.Property->SetGradientOpacity(gradient);
              },
              2)
              .find("gradient opacity"),
    std::string::npos);
}

TEST(FeatureSelector, MasksAsVTKsTypes)
{
  // A binary mask is a feature of every blend.
  Scene scene;
  EXPECT_FALSE(scene.Select().Features.BinaryMask);
  vtkNew<vtkImageData> mask;
  scene.Mapper->SetMaskInput(mask);
  scene.Mapper->SetMaskTypeToBinary();
  EXPECT_TRUE(scene.Select().Features.BinaryMask);
  EXPECT_FALSE(scene.Select().Features.LabelMap);
  scene.Mapper->SetBlendModeToMaximumIntensity();
  EXPECT_TRUE(scene.Select().Features.BinaryMask);
  scene.Mapper->SetMaskInput(nullptr);
  EXPECT_FALSE(scene.Select().Features.BinaryMask);
}

TEST(FeatureSelector, LabelMapsWhereVTKReadsThem)
{
  // A label map (VTK's default mask type) changes a sample only in the composite blend, with
  // a label that has a function and MaskBlendFactor > 0 (VTK 9.1 draws every sample unmasked
  // otherwise): only then is it a feature, and skipping (whose occupancy knows only the 1D
  // table) and pre-integration are off.
  Scene scene;
  scene.Mapper->EmptySpaceSkippingOn();
  vtkNew<vtkImageData> mask;
  scene.Mapper->SetMaskInput(mask);
  EXPECT_FALSE(scene.Select().Features.LabelMap); // no label functions yet
  EXPECT_TRUE(scene.Select().Features.EmptySpaceSkipping);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(100.0, 0.5);
  scene.Property->SetLabelScalarOpacity(2, opacity);
  vtkRayMarchFeatureSet f = scene.Select().Features;
  EXPECT_TRUE(f.LabelMap);
  EXPECT_FALSE(f.BinaryMask);
  EXPECT_FALSE(f.LabelGradientOpacity);
  EXPECT_FALSE(f.EmptySpaceSkipping);
  scene.Mapper->PreIntegrationOn();
  EXPECT_FALSE(scene.Select().Features.PreIntegrated);
  scene.Mapper->SetMaskBlendFactor(0.0f);
  EXPECT_FALSE(scene.Select().Features.LabelMap);
  scene.Mapper->SetMaskBlendFactor(0.5f);
  EXPECT_TRUE(scene.Select().Features.LabelMap);

  // A label's gradient opacity needs a gradient: precomputed when asked.
  vtkNew<vtkPiecewiseFunction> gradient;
  gradient->AddPoint(0.0, 0.0);
  gradient->AddPoint(10.0, 1.0);
  scene.Property->SetLabelGradientOpacity(1, gradient);
  scene.Mapper->PrecomputedGradientsOn();
  f = scene.Select().Features;
  EXPECT_TRUE(f.LabelGradientOpacity);
  EXPECT_TRUE(f.PrecomputedGradients);
  EXPECT_FALSE(f.Shading);

  // VTK's projections and isosurfaces ignore it; so do ours.
  scene.Mapper->SetBlendModeToMaximumIntensity();
  f = scene.Select().Features;
  EXPECT_FALSE(f.LabelMap);
  EXPECT_FALSE(f.BinaryMask);
}

TEST(FeatureSelector, WhatLabelMapsCannotBeRenderedWithIsRefused)
{
  auto refusal = [](const std::function<void(Scene&)>& set, int components)
  {
    Scene scene;
    scene.Components = components;
    vtkNew<vtkImageData> mask;
    scene.Mapper->SetMaskInput(mask);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, 0.3);
    scene.Property->SetLabelScalarOpacity(1, opacity);
    set(scene);
    return scene.Select(false).Error;
  };
  const auto none = [](Scene&) {};
  EXPECT_NE(refusal(none, 2).find("label-map masks"), std::string::npos);
  EXPECT_NE(refusal(none, 2).find("several components"), std::string::npos);
  EXPECT_NE(refusal([](Scene& s) { s.Mapper->SetClassificationToGrayscale(); }, 1)
              .find("GRAYSCALE or LOOKUP_TABLE"),
    std::string::npos);
  EXPECT_NE(
    refusal([](Scene& s) { s.Mapper->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER); }, 1)
      .find("first-order"),
    std::string::npos);
}
