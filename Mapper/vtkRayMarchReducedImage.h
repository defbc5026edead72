/**
 * @class   vtkRayMarchReducedImage
 * @brief   Rays at a reduced resolution: an offscreen RGBA8 target of the viewport's size
 *          divided by the image sample distance, drawn back over the viewport.
 *
 * vtkGPUVolumeRayCastMapper 9.1's ImageSampleDistance d: the viewport's width and height are
 * divided by d (truncated), the volume is drawn into a texture of that size, and the
 * texture is drawn over the whole viewport with bilinear filtering, blended over what is
 * there (premultiplied colour), without a depth test (BeginImageSample / EndImageSample).
 */
#ifndef vtkRayMarchReducedImage_h
#define vtkRayMarchReducedImage_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer

#include <memory> // for std::unique_ptr

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchReducedImage
{
public:
  vtkRayMarchReducedImage();
  ~vtkRayMarchReducedImage();

  /// The reduced size of a `width` x `height` viewport at image sample distance `distance`.
  static void ReducedSize(int width, int height, double distance, int size[2]);

  /**
   * Bind the offscreen target of `size` pixels, cleared to transparent, with the viewport
   * on it. Returns false (nothing bound) when the target cannot be made.
   */
  bool Begin(vtkOpenGLRenderWindow* window, const int size[2]);

  /**
   * Bind the window's framebuffer again and draw the target over the viewport at
   * (originX, originY), width x height.
   */
  void End(vtkOpenGLRenderWindow* window, int originX, int originY, int width, int height);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Colour;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  int Size[2] = { 0, 0 };
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchReducedImage.h
