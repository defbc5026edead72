/**
 * @class   vtkRayMarchGradientOpacityTable
 * @brief   The property's gradient-opacity function as a 1D texture, as VTK 9.1 samples it.
 *
 * vtkGPUVolumeRayCastMapper 9.1 (vtkOpenGLVolumeGradientOpacityTable) samples the function
 * over gradient magnitudes [0, (max - min) / 4] of the scalar range, W entries, W VTK's
 * table width (at least 1024), and reads it at m = |grad s| s_mean / ((max - min) / 4)
 * clamped to [0, 1], s_mean the mean spacing (gradient_opacity.glsl); a sample's opacity is
 * multiplied by the value (no opacity correction).
 */
#ifndef vtkRayMarchGradientOpacityTable_h
#define vtkRayMarchGradientOpacityTable_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer
#include "vtkTimeStamp.h"            // for vtkTimeStamp

#include <vector> // for std::vector

class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchGradientOpacityTable
{
public:
  /**
   * Whether the function can change an opacity: false when every node is 1 and it is clamped
   * (VTK's DisableGradientOpacity, or a property whose function was only read, holds such a
   * function: its factor is 1 everywhere, so no gradient need be computed).
   */
  static bool Matters(vtkPiecewiseFunction* function);

  /// `width` values of `function` at g_i = i (max - min) / (4 (W - 1)), as VTK's GetTable.
  static void Bake(vtkPiecewiseFunction* function,
    const double range[2],
    int width,
    std::vector<float>& values);

  vtkRayMarchGradientOpacityTable();
  ~vtkRayMarchGradientOpacityTable();

  /// Rebuild and upload the table when the function, the range or the window changed.
  void Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property, const double range[2]);

  /// Activate the table and set in_gradientOpacity to its unit.
  void Bind(vtkShaderProgram* program) const;
  void Unbind() const;
  int GetBuildCount() const { return this->BuildCount; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkTimeStamp BuildTime;
  vtkPiecewiseFunction* BuiltFunction = nullptr; // identity only
  double BuiltRange[2] = { 0.0, 0.0 };
  int BuildCount = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchGradientOpacityTable.h
