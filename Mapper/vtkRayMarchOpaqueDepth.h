/**
 * @class   vtkRayMarchOpaqueDepth
 * @brief   The depth of the opaque geometry drawn before the volume, as a texture the rays
 *          read (depth_opaque.glsl): where a surface is, the ray stops.
 */
#ifndef vtkRayMarchOpaqueDepth_h
#define vtkRayMarchOpaqueDepth_h

#include "vtkSmartPointer.h" // for vtkSmartPointer

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class vtkRayMarchOpaqueDepth
{
public:
  vtkRayMarchOpaqueDepth();
  ~vtkRayMarchOpaqueDepth();

  /// Copy the depth of the viewport (window pixels) from the framebuffer being drawn into.
  void Capture(vtkOpenGLRenderWindow* window, int originX, int originY, int width, int height);

  /**
   * The viewport the rays are drawn in (origin x, y, width, height): the captured one, or a
   * reduced one (ImageSampleDistance), whose fragments read the depth of the full-resolution
   * pixel under their centre.
   */
  void SetFragmentViewport(const int viewport[4]);

  /// Activate the copy; set in_opaqueDepth, in_viewport and in_fragmentViewport.
  void Bind(vtkShaderProgram* program) const;
  void Unbind() const;

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture; // the depth
  vtkSmartPointer<vtkTextureObject> Colour;  // completes the framebuffer
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  float Viewport[4] = { 0, 0, 0, 0 };
  float FragmentViewport[4] = { 0, 0, 0, 0 };
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchOpaqueDepth.h
