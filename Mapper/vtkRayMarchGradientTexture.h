/**
 * @class   vtkRayMarchGradientTexture
 * @brief   Precomputed gradients: the density's central differences at every grid point, as
 *          a 3D texture the shader reads with one trilinear lookup instead of six taps.
 *
 * At grid point i along texture axis a (N_a points, spacing s_a) the gradient is the
 * shader's own central difference (gradient.glsl), taken on the grid:
 *   g_a(i) = (f(i + h e_a) - f(i - h e_a)) / (2 h s_a N_a / (N_a - 1)),
 * with h = GradientStep in VTK's voxels (one cell of the point lattice, 1 / (N_a - 1) of the
 * texture, so h N_a / (N_a - 1) texels), f the normalized density
 * (vtkRayMarchVolumeTexture::NormalizedDensity) interpolated linearly between grid points
 * along a, and positions clamped to the grid as the texture's clamp-to-edge does. The
 * shader interpolates g trilinearly (gradient.glsl with RAYMARCH_PRECOMPUTED_GRADIENTS).
 * Where the data are linear in each cell this is the on-the-fly gradient; elsewhere it is
 * the gradient's trilinear interpolation instead of the interpolant's central difference,
 * an O(h^2 f''') change of the normal, so the image is not VTK's (off by default).
 *
 * Storage: GL_RGB16F, 6 bytes a voxel (the volume texture itself holds 1 to 4), rebuilt
 * when the volume or GradientStep change.
 */
#ifndef vtkRayMarchGradientTexture_h
#define vtkRayMarchGradientTexture_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer

#include <vector> // for std::vector

class vtkDataArray;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchGradientTexture
{
public:
  /**
   * The gradient (x, y, z per point, x-fastest) of component 0 of `scalars` over `dims`
   * points of `spacing`, normalized by `range`, with the tap distance `gradientStep` (h > 0).
   */
  static std::vector<float> Compute(vtkDataArray* scalars,
    const int dims[3],
    const double spacing[3],
    const double range[2],
    double gradientStep);

  vtkRayMarchGradientTexture();
  ~vtkRayMarchGradientTexture();

  /**
   * Upload the gradients when the volume (`volumeUpload`, the volume texture's upload count),
   * `gradientStep` or the window changed since the last upload.
   */
  void Update(vtkOpenGLRenderWindow* window,
    vtkDataArray* scalars,
    const int dims[3],
    const double spacing[3],
    const double range[2],
    double gradientStep,
    int volumeUpload);

  /// Activate the texture and set in_gradients (gradient.glsl).
  void Bind(vtkShaderProgram* program) const;
  void Unbind() const;
  int GetBuildCount() const { return this->BuildCount; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  int BuiltVolumeUpload = -1;
  double BuiltGradientStep = 0.0;
  int BuildCount = 0;
};

#endif
