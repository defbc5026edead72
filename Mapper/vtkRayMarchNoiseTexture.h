/**
 * @class   vtkRayMarchNoiseTexture
 * @brief   The tiling 2D noise texture that jitters the first sample of each ray.
 *
 * Values in [0, 1), one float per texel, repeat wrap, nearest filtering, read at
 * gl_FragCoord.xy / size. Three kinds:
 * - blue noise, made by the project with Ulichney's void-and-cluster method (1993): a
 *   deterministic 64 x 64 ranking whose low spatial frequencies are far weaker than white
 *   noise's, so jitter reads as fine grain rather than blotches;
 * - white noise from a fixed-seed generator;
 * - a user's 2D vtkImageData, component 0: integer types map their type's range to
 *   [0, 1) (an 8-bit blue-noise PNG works as it is), float types are used as they are;
 *   values are clamped to [0, 1).
 * Every kind is deterministic, so a jittered image is reproducible.
 */
#ifndef vtkRayMarchNoiseTexture_h
#define vtkRayMarchNoiseTexture_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer
#include "vtkTimeStamp.h"            // for vtkTimeStamp

#include <string> // for std::string
#include <vector> // for std::vector

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchNoiseTexture
{
public:
  enum Kind
  {
    BLUE = 0,
    WHITE = 1,
    USER = 2,
    VTK_PERLIN = 3
  };

  /// Side of the generated square textures.
  static constexpr int Size = 64;

  /// size x size uniform values in [0, 1), row-major, from a fixed seed.
  static std::vector<float> WhiteNoise(int size, unsigned int seed = 1u);

  /**
   * size x size blue noise by void-and-cluster (Gaussian filter, sigma 1.5, toroidal):
   * every value (rank + 0.5) / size^2 appears once. Deterministic.
   */
  static std::vector<float> BlueNoise(int size);

  /**
   * VTK 9.1's jitter noise (vtkOpenGLRenderWindow::GetNoiseTextureUnit): vtkPerlinNoise of
   * frequency (64, 64, 1) and amplitude 0.5 at the integer points (x, y, 0), plus 0.5, so in
   * [0, 1]; 64 x 64.
   */
  static std::vector<float> VTKPerlinNoise();

  /**
   * A user's image as noise values: component 0 of a 2D image (dimension z = 1), mapped to
   * [0, 1) as described above. Returns false (and sets `error`) for an unusable image.
   */
  static bool FromImage(vtkImageData* image,
    std::vector<float>& values,
    int& width,
    int& height,
    std::string& error);

  vtkRayMarchNoiseTexture();
  ~vtkRayMarchNoiseTexture();

  /// Create or refresh the texture for this kind (and image, for USER).
  bool Update(vtkOpenGLRenderWindow* window, int kind, vtkImageData* userImage, std::string& error);

  vtkTextureObject* GetTexture() const;

  /**
   * Activate the noise and set in_noiseTexture, in_noiseSize and in_jitterRotation (the
   * Cranley-Patterson rotation of the offsets, jitter_noise.glsl).
   */
  void Bind(vtkShaderProgram* program, double rotation) const;
  void Unbind() const;
  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  int BuiltKind = -1;
  vtkImageData* BuiltImage = nullptr; // identity only
  vtkTimeStamp BuildTime;
  int Width = 0;
  int Height = 0;
};

#endif
