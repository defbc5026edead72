#include "vtkRayMarchFeatureSelector.h"

#include "vtkRayMarchGradientOpacityTable.h"
#include "vtkRayMarchLabelMapTables.h"
#include "vtkRayMarchTransferFunction2DTable.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkContourValues.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

//------------------------------------------------------------------------------
vtkRayMarchFeatureSet::BlendKind vtkRayMarchFeatureSelector::ProjectionOf(int blendMode)
{
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  switch (blendMode)
  {
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return Blend::MaximumIntensity;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return Blend::MinimumIntensity;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return Blend::AverageIntensity;
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return Blend::Additive;
    default:
      return Blend::Composite;
  }
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::Select(vtkRayMarchVolumeMapper* mapper,
  vtkVolumeProperty* property,
  bool sceneHasOtherProps,
  int clippingPlaneCount,
  const double scalarRange[2],
  vtkRayMarchFeatureSelection& selection,
  int frameSamples,
  int lightComplexity,
  int components)
{
  selection = vtkRayMarchFeatureSelection();
  if (!SelectTransferFunction2D(mapper, property, components, selection))
  {
    return false;
  }
  selection.Features.CoverageSamples = frameSamples > 1 ? std::min(frameSamples, 32) : 0;
  vtkRayMarchFeatureSet& features = selection.Features;
  const int blendMode = mapper->GetBlendMode();
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  const Blend projection = ProjectionOf(blendMode);
  if (projection == Blend::Composite && blendMode != vtkVolumeMapper::COMPOSITE_BLEND &&
    blendMode != vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    std::ostringstream message;
    message << "blend mode " << blendMode
            << " is not supported (composite, maximum, minimum, average intensity, additive "
               "and isosurface are)";
    selection.Error = message.str();
    return false;
  }
  if (!SelectComponents(mapper, property, components, selection))
  {
    return false;
  }
  features.TransferFunction = mapper->GetClassification() != vtkRayMarchVolumeMapper::GRAYSCALE;
  features.OpacityCorrected =
    mapper->GetCompositing() == vtkRayMarchVolumeMapper::OPACITY_CORRECTED;
  features.Jitter = mapper->GetUseJittering() != 0;
  features.OpaqueDepth = sceneHasOtherProps;
  features.FirstSampleAlways = mapper->GetVTKCompatible() != 0; // VTK's first-sample rule
  if (!SelectClipping(mapper, clippingPlaneCount, selection))
  {
    return false;
  }
  // Cropping that keeps every one of the 27 regions removes nothing.
  features.Cropping =
    mapper->GetCropping() && (mapper->GetCroppingRegionFlags() & 0x7ffffff) != 0x7ffffff;
  // A label-map mask is the composite blend's (SelectLabelMap).
  features.BinaryMask =
    mapper->GetMaskInput() && mapper->GetMaskType() == vtkRayMarchVolumeMapper::BinaryMaskType;
  if (features.Cropping && features.Clip == vtkRayMarchFeatureSet::ClipKind::Wedge)
  {
    selection.Error = "cropping and the wedge clip (CLIP_WEDGE) cannot be used together";
    return false;
  }
  // VTK 9.1 multiplies every sample's opacity by the gradient-opacity function; a function
  // that is 1 everywhere (DisableGradientOpacity's) changes nothing and costs nothing here.
  // (Under TF_2D VTK reads no gradient-opacity function: its 2D table holds that opacity.)
  const bool gradientOpacity = !features.TransferFunction2D && GradientOpacityMatters(property);
  if (gradientOpacity && blendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    selection.Error = "gradient opacity (vtkVolumeProperty::SetGradientOpacity) is supported "
                      "with the composite blend only; turn it off (DisableGradientOpacityOn) "
                      "for this blend mode";
    return false;
  }
  if (blendMode == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    const bool ok = SelectIsoSurface(mapper, property, scalarRange, selection);
    // VTK's lights for VTK's model; the lab's isosurface has its own headlight.
    const bool vtkModel = features.Shading && features.Blend == Blend::IsoSurfaceVTK;
    features.LightComplexity = vtkModel ? lightComplexity : 0;
    features.PrecomputedGradients = PrecomputedGradients(mapper, features);
    features.SpecularPower = WholeSpecularPower(property, features);
    return ok;
  }
  if (projection != Blend::Composite)
  {
    // VTK 9.1 shades only composite and isosurface blends; its projections read the table's
    // opacity as it is. Skipping and pre-integration are the composite blend's.
    features.Blend = projection;
    features.OpacityCorrected = false;
    return true;
  }
  features.Shading = property->GetShade(0) != 0;
  features.LightComplexity = features.Shading ? lightComplexity : 0;
  features.GradientOpacity = gradientOpacity;
  if (!SelectLabelMap(mapper, property, selection))
  {
    return false;
  }
  features.PreIntegrated = mapper->GetPreIntegration() && !features.Shading &&
    !features.GradientOpacity && features.OpacityCorrected && !features.LabelMap;
  // The occupancy grid classifies one component with the 1D table (not the label map's).
  features.EmptySpaceSkipping = mapper->GetEmptySpaceSkipping() && !features.PreIntegrated &&
    features.ComponentCount == 1 && !features.TransferFunction2D && !features.LabelMap;
  features.InteriorEmptySpaceSkipping =
    features.EmptySpaceSkipping && mapper->GetInteriorEmptySpaceSkipping();
  features.ClippedVoxelIntensity = ClippedVoxelIntensity(property, features);
  if (features.ClippedVoxelIntensity && features.ComponentCount > 1)
  {
    selection.Error = "UseClippedVoxelIntensity with several components is not supported; turn "
                      "it off (vtkVolumeProperty::UseClippedVoxelIntensityOff)";
    return false;
  }
  features.PrecomputedGradients = PrecomputedGradients(mapper, features);
  features.SpecularPower = WholeSpecularPower(property, features);
  // Pre-integration, which VTK lacks, integrates the ray's ends instead.
  features.FirstSampleAlways = features.FirstSampleAlways && !features.PreIntegrated;
  return true;
}

//------------------------------------------------------------------------------
const char* vtkRayMarchFeatureSelector::UnlessCompositeUnshaded(vtkRayMarchVolumeMapper* mapper,
  vtkVolumeProperty* property,
  bool shadingAllowed)
{
  if (mapper->GetBlendMode() != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    return "a blend mode other than composite (SetBlendMode)";
  }
  if (mapper->GetClassification() != vtkRayMarchVolumeMapper::TRANSFER_FUNCTION)
  {
    return "GRAYSCALE or LOOKUP_TABLE classification";
  }
  if (property->GetShade(0) != 0 && !shadingAllowed)
  {
    return "shading (vtkVolumeProperty::ShadeOn)";
  }
  if (mapper->GetPreIntegration())
  {
    return "pre-integration (PreIntegration)";
  }
  if (mapper->GetCompositing() != vtkRayMarchVolumeMapper::OPACITY_CORRECTED)
  {
    return "first-order compositing (Compositing FIRST_ORDER)";
  }
  return nullptr;
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::SelectTransferFunction2D(vtkRayMarchVolumeMapper* mapper,
  vtkVolumeProperty* property,
  int components,
  vtkRayMarchFeatureSelection& selection)
{
  const int mode = property->GetTransferFunctionMode();
  if (mode == vtkVolumeProperty::TF_1D)
  {
    return true;
  }
  if (mode != vtkVolumeProperty::TF_2D)
  {
    selection.Error = "vtkVolumeProperty's TransferFunctionMode " + std::to_string(mode) +
      " is not supported (TF_1D and TF_2D are)";
    return false;
  }
  std::string why;
  if (!vtkRayMarchTransferFunction2DTable::IsUsable(property->GetTransferFunction2D(), why))
  {
    selection.Error = why;
    return false;
  }
  // What is rendered with it: one component, the composite blend, shaded or not.
  const char* unsupported =
    components != 1 ? "several components" : UnlessCompositeUnshaded(mapper, property, true);
  if (unsupported)
  {
    selection.Error = std::string("2D transfer functions (vtkVolumeProperty TF_2D) are rendered "
                                  "with one component and the composite blend: ") +
      unsupported + " is not supported with them";
    return false;
  }
  selection.Features.TransferFunction2D = true;
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::SelectComponents(vtkRayMarchVolumeMapper* mapper,
  vtkVolumeProperty* property,
  int components,
  vtkRayMarchFeatureSelection& selection)
{
  using Kind = vtkRayMarchFeatureSet::ComponentKind;
  vtkRayMarchFeatureSet& features = selection.Features;
  if (components == 1)
  {
    return true;
  }
  std::ostringstream message;
  message << "scalars of " << components << " components";
  const bool independent = property->GetIndependentComponents() != 0;
  if (components < 1 || components > 4)
  {
    message << " cannot be rendered: VTK 9.1 renders 1 to 4 components";
    selection.Error = message.str();
    return false;
  }
  // VTK 9.1's modes (vtkOpenGLGPUVolumeRayCastMapper GetComponentMode): independent, or two
  // dependent components (LA) or four (RGBA); three dependent ones it does not render.
  if (!independent && components == 3)
  {
    message << " with IndependentComponents off are not supported (as in VTK 9.1: 2 dependent "
               "components are colour and opacity, 4 are RGBA); turn IndependentComponents on";
    selection.Error = message.str();
    return false;
  }
  features.ComponentCount = components;
  features.Components =
    independent ? Kind::Independent : (components == 2 ? Kind::ColorOpacity : Kind::RGBA);
  // What is rendered for them: the composite blend with VTK's transfer functions, shaded
  // with component 0's lighting coefficients (VTK lights each independent component with
  // its own: they must be the same).
  const char* unsupported = GradientOpacityMatters(property)
    ? "gradient opacity (vtkVolumeProperty::SetGradientOpacity)"
    : UnlessCompositeUnshaded(mapper, property, true);
  if (!unsupported && independent && property->GetShade(0) &&
    !SameLightingCoefficients(property, components))
  {
    unsupported = "lighting coefficients (SetAmbient, SetDiffuse, SetSpecular, "
                  "SetSpecularPower) of a component that differ from component 0's";
  }
  if (unsupported)
  {
    message << " are rendered with the composite blend and transfer functions only, shaded "
               "with one set of lighting coefficients: "
            << unsupported << " is not supported with them";
    selection.Error = message.str();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::GradientOpacityMatters(vtkVolumeProperty* property)
{
  return property->HasGradientOpacity(0) &&
    vtkRayMarchGradientOpacityTable::Matters(property->GetGradientOpacity(0));
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::SameLightingCoefficients(vtkVolumeProperty* property,
  int components)
{
  for (int c = 1; c < components; ++c)
  {
    if (property->GetAmbient(c) != property->GetAmbient(0) ||
      property->GetDiffuse(c) != property->GetDiffuse(0) ||
      property->GetSpecular(c) != property->GetSpecular(0) ||
      property->GetSpecularPower(c) != property->GetSpecularPower(0))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::SelectLabelMap(vtkRayMarchVolumeMapper* mapper,
  vtkVolumeProperty* property,
  vtkRayMarchFeatureSelection& selection)
{
  // VTK 9.1 reads a label-map mask in its composite blend only (CompositeMaskImplementation;
  // its other blends draw every sample unmasked), and there not at all with MaskBlendFactor
  // 0 or without a label that has a function (in_labelMapNumLabels 0).
  vtkRayMarchFeatureSet& features = selection.Features;
  if (!mapper->GetMaskInput() ||
    mapper->GetMaskType() != vtkRayMarchVolumeMapper::LabelMapMaskType ||
    mapper->GetMaskBlendFactor() <= 0.0f || vtkRayMarchLabelMapTables::LargestLabel(property) == 0)
  {
    return true;
  }
  const char* unsupported = features.ComponentCount > 1 ? "several components"
    : features.TransferFunction2D                       ? "2D transfer functions (TF_2D)"
    : mapper->GetClassification() != vtkRayMarchVolumeMapper::TRANSFER_FUNCTION
    ? "GRAYSCALE or LOOKUP_TABLE classification"
    : !features.OpacityCorrected ? "first-order compositing (Compositing FIRST_ORDER)"
                                 : nullptr;
  if (unsupported)
  {
    selection.Error = std::string("label-map masks (MaskType LabelMapMaskType) are rendered "
                                  "with one component and the property's 1D transfer "
                                  "functions, as VTK 9.1 renders them: ") +
      unsupported + " is not supported with them";
    return false;
  }
  features.LabelMap = true;
  features.LabelGradientOpacity = vtkRayMarchLabelMapTables::HasGradientOpacity(property);
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::SelectClipping(vtkRayMarchVolumeMapper* mapper,
  int planeCount,
  vtkRayMarchFeatureSelection& selection)
{
  vtkRayMarchFeatureSet& features = selection.Features;
  std::ostringstream message;
  if (planeCount > 8)
  {
    message << "at most 8 clipping planes are supported, " << planeCount << " are set";
    selection.Error = message.str();
    return false;
  }
  if (planeCount == 0)
  {
    return true;
  }
  if (mapper->GetClipMode() == vtkRayMarchVolumeMapper::CLIP_WEDGE)
  {
    if (planeCount < 2)
    {
      message << "the wedge clip needs two clipping planes, " << planeCount << " is set";
      selection.Error = message.str();
      return false;
    }
    features.Clip = vtkRayMarchFeatureSet::ClipKind::Wedge;
    return true;
  }
  features.ClippingPlanes = planeCount;
  features.Clip = mapper->GetVTKCompatible() ? vtkRayMarchFeatureSet::ClipKind::PlanesVTK
                                             : vtkRayMarchFeatureSet::ClipKind::Planes;
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::SelectIsoSurface(vtkRayMarchVolumeMapper* mapper,
  vtkVolumeProperty* property,
  const double scalarRange[2],
  vtkRayMarchFeatureSelection& selection)
{
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  vtkRayMarchFeatureSet& features = selection.Features;
  vtkContourValues* values = property->GetIsoSurfaceValues();
  const int count = values ? values->GetNumberOfContours() : 0;
  if (count == 0)
  {
    selection.Error = "isosurface blend needs iso values: "
                      "vtkVolumeProperty::GetIsoSurfaceValues()->SetValue(0, value)";
    return false;
  }
  std::vector<double>& isoValues = selection.IsoValues;
  for (int i = 0; i < count; ++i)
  {
    isoValues.push_back(values->GetValue(i));
  }
  std::sort(isoValues.begin(), isoValues.end());
  const bool lab = mapper->GetIsoSurfaceModel() == vtkRayMarchVolumeMapper::LAB_ISOSURFACE;
  for (double v : isoValues)
  {
    // VTK's model needs the density to pass the value (strictly); the lab's to reach it.
    const bool unreachable =
      lab ? v > scalarRange[1] : (v <= scalarRange[0] || v >= scalarRange[1]);
    if (unreachable)
    {
      selection.UnreachableIsoValues.push_back(v);
    }
  }
  if (lab)
  {
    features.Blend = Blend::IsoSurfaceLab;
    features.Shading = true;
    isoValues.assign(1, values->GetValue(0)); // the lab's one threshold: the first iso value
  }
  else
  {
    features.Blend = Blend::IsoSurfaceVTK;
    features.Shading = property->GetShade(0) != 0;
    features.OpacityCorrected = true; // crossings composite with "over", no step opacity
  }
  features.ClippedVoxelIntensity = ClippedVoxelIntensity(property, features);
  features.IsoValues = static_cast<int>(isoValues.size());
  features.RefinementSteps = mapper->GetIsoSurfaceRefinementSteps();
  if (mapper->GetRenderIsoSurfaceDepth())
  {
    features.IsoSurfaceDepth = true;
    features.OpaqueDepth = true; // rays without a hit write back the depth that was there
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::ClippedVoxelIntensity(vtkVolumeProperty* property,
  const vtkRayMarchFeatureSet& features)
{
  // VTK 9.1 uses it in the gradient only, with its clipping planes (not the lab's wedge),
  // wherever it computes one: for shading, gradient opacity and TF_2D's magnitude.
  using Clip = vtkRayMarchFeatureSet::ClipKind;
  const bool gradient = features.Shading || features.GradientOpacity ||
    features.TransferFunction2D || features.LabelGradientOpacity;
  return property->GetUseClippedVoxelIntensity() != 0 && gradient &&
    (features.Clip == Clip::Planes || features.Clip == Clip::PlanesVTK);
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::PrecomputedGradients(vtkRayMarchVolumeMapper* mapper,
  const vtkRayMarchFeatureSet& features)
{
  // One component's: several components read their gradients from the volume's channels.
  return mapper->GetPrecomputedGradients() &&
    (features.Shading || features.GradientOpacity || features.LabelGradientOpacity) &&
    !features.ClippedVoxelIntensity && features.ComponentCount == 1;
}

//------------------------------------------------------------------------------
int vtkRayMarchFeatureSelector::WholeSpecularPower(vtkVolumeProperty* property,
  const vtkRayMarchFeatureSet& features)
{
  // VTK's model lights with pow(N.H, p) (its LightComplexity 1 to 3); the lab's has no
  // specular power, and with no light on nothing is lit.
  const bool vtkLighting = features.Shading && features.LightComplexity > 0 &&
    features.Blend != vtkRayMarchFeatureSet::BlendKind::IsoSurfaceLab;
  const double p = property->GetSpecularPower(0);
  const bool whole =
    p >= 0.0 && p <= vtkRayMarchFeatureSet::MaximumWholeSpecularPower && p == std::floor(p);
  return vtkLighting && whole ? static_cast<int>(p) : -1;
}

//------------------------------------------------------------------------------
bool vtkRayMarchFeatureSelector::SceneHasOtherProps(vtkRenderer* ren, vtkVolume* vol)
{
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop != vol && prop->GetVisibility() && !vtkVolume::SafeDownCast(prop))
    {
      return true;
    }
  }
  return false;
}
