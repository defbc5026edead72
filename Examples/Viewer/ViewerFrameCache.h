/**
 * @file ViewerFrameCache.h
 * @brief The last scene image, kept so that a frame where only the panel changed need not
 * march a single ray.
 *
 * Both calls come at the overlay renderer's StartEvent, after the layer-0 renderers, when the
 * window's render framebuffer holds the scene and not yet the panel: Keep() after a frame
 * that drew the scene (the panel's strip is cleared first: no renderer covers it), Restore()
 * in a panel-only frame (which drew no scene) to put that image back under the new panel.
 */
#ifndef ViewerFrameCache_h
#define ViewerFrameCache_h

#include <vtkOpenGLFramebufferObject.h>
#include <vtkSmartPointer.h>

class vtkOpenGLRenderWindow;
class vtkRenderWindow;

class ViewerFrameCache
{
public:
  /// Clear the strip [0, @p panelWidth) of the render framebuffer, then copy it.
  void Keep(vtkOpenGLRenderWindow* window, int panelWidth);
  /// Copy the kept image into the render framebuffer (black when none of its size is kept).
  void Restore(vtkOpenGLRenderWindow* window);
  /// Whether an image of the window's size @p size is kept.
  bool Fits(const int size[2]) const;
  /// Free the framebuffer (before the window goes).
  void Release(vtkRenderWindow* window);

private:
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  int Size[2] = { 0, 0 };
  bool Valid = false;
};

#endif
