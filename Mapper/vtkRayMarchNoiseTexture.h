/**
 * @class   vtkRayMarchNoiseTexture
 * @brief   The tiling 2D noise texture that jitters the first sample of each ray.
 *
 * Values in [0, 1), one float per texel, repeat wrap, nearest filtering, read at
 * gl_FragCoord.xy / size. The white noise is deterministic (a fixed-seed generator), so a
 * jittered image is reproducible.
 */
#ifndef vtkRayMarchNoiseTexture_h
#define vtkRayMarchNoiseTexture_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer

#include <vector> // for std::vector

class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchNoiseTexture
{
public:
  /// Side of the square texture.
  static constexpr int Size = 64;

  /// Size x Size uniform values in [0, 1), row-major, from a fixed seed.
  static std::vector<float> WhiteNoise(int size, unsigned int seed = 1u);

  vtkRayMarchNoiseTexture();
  ~vtkRayMarchNoiseTexture();

  /// Create the texture on first use (or for a new window).
  void Update(vtkOpenGLRenderWindow* window);

  vtkTextureObject* GetTexture() const;

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture;
};

#endif
