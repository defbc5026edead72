/**
 * @class   vtkRayMarchLabelMapTables
 * @brief   The label map's tables (a label-map mask, SetMaskInput with LabelMapMaskType), as
 *          vtkGPUVolumeRayCastMapper 9.1 makes them.
 *
 * VTK 9.1 (vtkOpenGLVolumeMaskTransferFunction2D and
 * vtkOpenGLVolumeMaskGradientOpacityTransferFunction2D) gives the labels that have a function
 * (vtkVolumeProperty::SetLabelColor, SetLabelScalarOpacity, SetLabelGradientOpacity) one row
 * each of a 2D table, N + 1 rows for the largest label N, row 0 unused (zeros):
 * - colour and opacity: 1024 entries at x_i = min + i (max - min) / 1023 of the scalar range,
 *   the label's colour function (or the property's, when the label has none) and its scalar
 *   opacity function (or the property's), the opacity *not* corrected for the step;
 * - gradient opacity (only when some label has one): 1024 entries over gradient magnitudes
 *   [0, (max - min) / 4] of the label's function, 1 for labels without one.
 * Both are read nearest (blend_composite_label_map.glsl), whatever the property's
 * interpolation. Rebuilt only when the property, a function or the range changed.
 */
#ifndef vtkRayMarchLabelMapTables_h
#define vtkRayMarchLabelMapTables_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer
#include "vtkTimeStamp.h"            // for vtkTimeStamp

#include <vector> // for std::vector

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchLabelMapTables
{
public:
  /// VTK 9.1's table width (ComputeIdealTextureSize of both label tables).
  static constexpr int Width = 1024;

  /// The largest label with a function (0 when none): the rows are 0 to it.
  static int LargestLabel(vtkVolumeProperty* property);

  /// Whether some label's gradient-opacity function can change an opacity.
  static bool HasGradientOpacity(vtkVolumeProperty* property);

  /// The colour and opacity table, (LargestLabel + 1) rows of Width RGBA entries.
  static void BakeColorOpacity(vtkVolumeProperty* property,
    const double range[2],
    std::vector<float>& rgba);

  /// The gradient-opacity table, (LargestLabel + 1) rows of Width entries.
  static void BakeGradientOpacity(vtkVolumeProperty* property,
    const double range[2],
    std::vector<float>& values);

  vtkRayMarchLabelMapTables();
  ~vtkRayMarchLabelMapTables();

  /// Rebuild and upload the tables (the gradient-opacity one when `gradientOpacity`) when
  /// the property, one of its functions, the range or the window changed.
  void Update(vtkOpenGLRenderWindow* window,
    vtkVolumeProperty* property,
    const double range[2],
    bool gradientOpacity);

  /// Activate the tables and set in_labelMapTable (in_labelMapGradientOpacity) and
  /// in_labelCount (the largest label).
  void Bind(vtkShaderProgram* program, bool gradientOpacity) const;
  void Unbind(bool gradientOpacity) const;
  int GetBuildCount() const { return this->BuildCount; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> ColorOpacity;
  vtkSmartPointer<vtkTextureObject> GradientOpacity;
  vtkTimeStamp BuildTime;
  vtkVolumeProperty* BuiltProperty = nullptr; // identity only
  double BuiltRange[2] = { 0.0, 0.0 };
  bool BuiltGradientOpacity = false;
  int Labels = 0;
  int BuildCount = 0;

  bool NeedsBuild(vtkOpenGLRenderWindow* window,
    vtkVolumeProperty* property,
    const double range[2],
    bool gradientOpacity) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchLabelMapTables.h
