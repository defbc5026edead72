/**
 * @class   vtkRayMarchFeatureSelector
 * @brief   What one frame asks of the ray marcher: the mapper's settings, the volume's
 *          property and the scene turned into a vtkRayMarchFeatureSet.
 *
 * A pure function of its inputs (no OpenGL): vtkRayMarchVolumeMapper calls Select() each
 * frame, and the unit tests call it the same way. The feature set is the key of the shader
 * variant (vtkRayMarchShaderComposer); the iso values are those the isosurface blends use.
 */
#ifndef vtkRayMarchFeatureSelector_h
#define vtkRayMarchFeatureSelector_h

#include "vtkRayMarchFeatureSet.h"
#include "vtkRayMarchMapperModule.h" // for export macro

#include <string> // for std::string
#include <vector> // for std::vector

class vtkRayMarchVolumeMapper;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

struct vtkRayMarchFeatureSelection
{
  vtkRayMarchFeatureSet Features;
  /// Iso values in scalar units, in the order the blend uses them (sorted for VTK's model;
  /// the first value alone for the lab's).
  std::vector<double> IsoValues;
  /// Iso values no density of the data can reach or pass (the mapper warns about them).
  std::vector<double> UnreachableIsoValues;
  /// Why the scene cannot be drawn, when Select() returns false.
  std::string Error;
};

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchFeatureSelector
{
public:
  /**
   * The features of a frame: `mapper`'s settings, component 0 of `property`, whether other
   * props may have drawn opaque geometry, the number of clipping planes, the data's scalar
   * range, the samples per pixel of the frame drawn into (0 or 1: not multisampled) and the
   * renderer's light complexity as VTK 9.1 counts it (vtkRayMarchLighting::Complexity)
   * and the scalars' number of components (1 to 4; the property's IndependentComponents
   * says how 2 to 4 are classified). Returns false (and sets selection.Error) for a scene
   * that cannot be drawn.
   */
  static bool Select(vtkRayMarchVolumeMapper* mapper,
    vtkVolumeProperty* property,
    bool sceneHasOtherProps,
    int clippingPlaneCount,
    const double scalarRange[2],
    vtkRayMarchFeatureSelection& selection,
    int frameSamples = 0,
    int lightComplexity = 1,
    int components = 1);

  /**
   * Whether anything else in the renderer may have drawn opaque geometry before the volume:
   * only then is the depth buffer copied and read.
   */
  static bool SceneHasOtherProps(vtkRenderer* ren, vtkVolume* vol);

  /// The projection a vtkVolumeMapper blend mode asks for, or Composite for the others.
  static vtkRayMarchFeatureSet::BlendKind ProjectionOf(int blendMode);

private:
  // The first setting that is not a composite, opacity-corrected frame with VTK's transfer
  // functions, unshaded unless `shadingAllowed` (what several components and TF_2D are
  // rendered with), or null.
  static const char* UnlessCompositeUnshaded(vtkRayMarchVolumeMapper* mapper,
    vtkVolumeProperty* property,
    bool shadingAllowed = false);
  static bool SameLightingCoefficients(vtkVolumeProperty* property, int components);
  // Whether the property's gradient-opacity function (component 0's) can change an opacity.
  static bool GradientOpacityMatters(vtkVolumeProperty* property);
  static bool SelectTransferFunction2D(vtkRayMarchVolumeMapper* mapper,
    vtkVolumeProperty* property,
    int components,
    vtkRayMarchFeatureSelection& selection);
  static bool SelectComponents(vtkRayMarchVolumeMapper* mapper,
    vtkVolumeProperty* property,
    int components,
    vtkRayMarchFeatureSelection& selection);
  static bool SelectLabelMap(vtkRayMarchVolumeMapper* mapper,
    vtkVolumeProperty* property,
    vtkRayMarchFeatureSelection& selection);
  static bool SelectClipping(vtkRayMarchVolumeMapper* mapper,
    int planeCount,
    vtkRayMarchFeatureSelection& selection);
  static bool SelectIsoSurface(vtkRayMarchVolumeMapper* mapper,
    vtkVolumeProperty* property,
    const double scalarRange[2],
    vtkRayMarchFeatureSelection& selection);
  // Whether the gradient reads the property's ClippedVoxelIntensity on the planes' far side.
  /// Whether the mapper's PrecomputedGradients applies: a gradient is used (shading or
  /// gradient opacity) and no tap reads ClippedVoxelIntensity (the texture holds the data's).
  static bool PrecomputedGradients(vtkRayMarchVolumeMapper* mapper,
    const vtkRayMarchFeatureSet& features);
  /// The specular power as the shader's constant (vtkRayMarchFeatureSet::SpecularPower).
  static int WholeSpecularPower(vtkVolumeProperty* property, const vtkRayMarchFeatureSet& features);
  static bool ClippedVoxelIntensity(vtkVolumeProperty* property,
    const vtkRayMarchFeatureSet& features);
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchFeatureSelector.h
