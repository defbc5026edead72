/**
 * @class   vtkRayMarchProxyQuad
 * @brief   The rectangle the ray-marching fragments are drawn on: the screen rectangle of
 *          the volume's box, two pixels larger so that no edge pixel is missed.
 */
#ifndef vtkRayMarchProxyQuad_h
#define vtkRayMarchProxyQuad_h

#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array> // for std::array

class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;

class vtkRayMarchProxyQuad
{
public:
  vtkRayMarchProxyQuad();
  ~vtkRayMarchProxyQuad();

  /**
   * Draw the quad over `screenRectNDC` (x0, y0, x1, y1) with `program`, the viewport being
   * width x height pixels: premultiplied colour blended over the frame (ONE,
   * ONE_MINUS_SRC_ALPHA), no depth write unless DepthMode::Write (then the depth test
   * passes ALWAYS, so the shader's gl_FragDepth is written); DepthMode::Test tests the
   * shader's gl_FragDepth against each sample's depth with the renderer's depth function,
   * writing none (VTK's state for its box, vtkVolumeStateRAII); DepthMode::None: no test.
   * BlendMode::Add adds the colour to what is there instead (ONE, ONE: progressive
   * refinement's sum of frames, the bricks' partial sums); BlendMode::Maximum keeps the
   * larger of each channel (the MAX equation: the bricks' partial extremes);
   * BlendMode::Under draws it behind what is there (ONE_MINUS_DST_ALPHA, ONE: bricks front
   * to back).
   */
  enum class DepthMode
  {
    None,
    Test,
    Write
  };
  enum class BlendMode
  {
    Over,
    Add,
    Maximum,
    Under
  };
  void Draw(vtkOpenGLRenderWindow* window,
    vtkShaderProgram* program,
    const std::array<double, 4>& screenRectNDC,
    int width,
    int height,
    DepthMode depth,
    BlendMode blend = BlendMode::Over);

  /**
   * The uniforms of coverage_samples.glsl for a frame of `samples` samples a pixel: their
   * positions within the pixel (GL_SAMPLE_POSITION) and the viewport, in window pixels.
   */
  static void SetCoverageUniforms(vtkShaderProgram* program,
    int samples,
    int originX,
    int originY,
    int width,
    int height);

  /// Free the vertex array and buffer (in the context they were made in, current now).
  void ReleaseGraphicsResources();

private:
  vtkSmartPointer<vtkOpenGLVertexArrayObject> Quad;
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  vtkShaderProgram* BoundProgram = nullptr; // the program the attributes are bound to
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchProxyQuad.h
