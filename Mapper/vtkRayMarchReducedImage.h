/**
 * @class   vtkRayMarchReducedImage
 * @brief   Rays drawn offscreen: a target of the viewport's size divided by the image sample
 *          distance (RGBA8), or the float sum of progressive refinement (RGBA32F), drawn back
 *          over the viewport.
 *
 * vtkGPUVolumeRayCastMapper 9.1's ImageSampleDistance d: the viewport's width and height are
 * divided by d (truncated), the volume is drawn into a texture of that size, and the
 * texture is drawn over the whole viewport with bilinear filtering, blended over what is
 * there (premultiplied colour), without a depth test (BeginImageSample / EndImageSample).
 * Progressive refinement keeps the sum of its frames in a float target (not cleared between
 * them) and draws it back scaled by 1 / frames: the mean. The target is single-sampled; in a
 * multisampled frame it is drawn as a full-screen quad, every sample of a pixel getting the
 * pixel's value.
 */
#ifndef vtkRayMarchReducedImage_h
#define vtkRayMarchReducedImage_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer
#include "vtkType.h"                 // for VTK_UNSIGNED_CHAR

#include <memory> // for std::unique_ptr

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchReducedImage
{
public:
  /// The target's texel type: VTK_UNSIGNED_CHAR (RGBA8) or VTK_FLOAT (RGBA32F).
  explicit vtkRayMarchReducedImage(int texelType = VTK_UNSIGNED_CHAR);
  ~vtkRayMarchReducedImage();

  /// The reduced size of a `width` x `height` viewport at image sample distance `distance`.
  static void ReducedSize(int width, int height, double distance, int size[2]);

  /**
   * Bind the offscreen target of `size` pixels with the viewport on it, cleared to
   * transparent (or to `clearValue`, a float target's RGBA) when `clear` or when it was
   * (re)made at this size. Returns false (nothing bound) when the target cannot be made.
   */
  bool Begin(vtkOpenGLRenderWindow* window,
    const int size[2],
    bool clear = true,
    const float* clearValue = nullptr);

  /// Bind the window's framebuffer again, drawing nothing (the target is kept as it is).
  void Finish(vtkOpenGLRenderWindow* window);

  /**
   * Whether a shader may read the target while drawing into it, each fragment its own texel
   * (texelFetch at gl_FragCoord), the next draw seeing the last one's writes once
   * TextureBarrier is called between them (OpenGL 4.5, ARB_ or NV_texture_barrier). The
   * window's context must be current. The environment variable RAYMARCH_NO_TEXTURE_BARRIER
   * makes it false (what a context without a barrier gets, for tests and comparisons).
   */
  static bool CanReadWhileDrawing();

  /// Make this draw's writes visible to the next draw's reads (CanReadWhileDrawing).
  static void TextureBarrier();

  /// The target's colour texture (null before the first Begin).
  vtkTextureObject* GetTexture() const;

  /// The target's size in pixels.
  const int* GetSize() const { return this->Size; }

  /**
   * Bind the window's framebuffer again and draw the target over the viewport at
   * (originX, originY), width x height, its colour times `weight` (Draw).
   */
  void End(vtkOpenGLRenderWindow* window,
    int originX,
    int originY,
    int width,
    int height,
    double weight = 1.0);

  /**
   * Draw the target as it is, times `weight`, over the viewport: premultiplied, blended
   * ONE, ONE_MINUS_SRC_ALPHA (with `add`, ONE, ONE: added to what is there), no depth test;
   * bilinear when its size is not the viewport's.
   * Does nothing when there is no target yet.
   */
  void Draw(vtkOpenGLRenderWindow* window,
    int originX,
    int originY,
    int width,
    int height,
    double weight = 1.0,
    bool add = false);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  int TexelType;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Colour;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  int Size[2] = { 0, 0 };
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchReducedImage.h
