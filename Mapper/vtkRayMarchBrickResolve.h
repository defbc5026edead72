/**
 * @class   vtkRayMarchBrickResolve
 * @brief   The projections (maximum, minimum, average intensity, additive) of a volume drawn
 *          in bricks: the bricks' partial results combined in one float target, then
 *          classified once, as one texture's ray classifies its own.
 *
 * A projection's colour is not a blend of its pieces' colours: the maximum intensity is
 * classified after the maximum is taken, the average divides one sum by one count. So each
 * brick writes its part of the whole ray (blendPartial() in the blend's GLSL file: its
 * extreme with a flag, or its sums) into a float target; the parts combine there, in any
 * order, by the blend equation (CombineMode: MAX for the extremes, the minimum as the
 * maximum of -d, a sum for the others), from the value ClearValue clears it to. Resolve then
 * draws the blend's resolvePartial() of each texel (brick_resolve_fs.glsl, composed by
 * vtkRayMarchShaderComposer with the scene's classification) into a second float target,
 * which is drawn over the frame as one volume's image is (premultiplied "over", bilinear at
 * ImageSampleDistance's size). In a multisampled frame the composited bricks are drawn on
 * the samples the whole box covers (DrawCovered).
 */
#ifndef vtkRayMarchBrickResolve_h
#define vtkRayMarchBrickResolve_h

#include "vtkRayMarchFeatureSet.h"
#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkRayMarchProxyQuad.h"    // for vtkRayMarchProxyQuad::BlendMode
#include "vtkRayMarchReducedImage.h" // for the resolved target

#include <array>  // for std::array
#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRayMarchRaySetup;
class vtkRayMarchTransferFunctionTable;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchBrickResolve
{
public:
  vtkRayMarchBrickResolve();
  ~vtkRayMarchBrickResolve();

  /// Whether bricks of `blend` write partial results to resolve: the projections.
  static bool Resolves(vtkRayMarchFeatureSet::BlendKind blend)
  {
    return vtkRayMarchFeatureSet::IsProjection(blend);
  }

  /// How the bricks' partial results of `blend` combine in the target.
  static vtkRayMarchProxyQuad::BlendMode CombineMode(vtkRayMarchFeatureSet::BlendKind blend);

  /// What the target holds before the first brick: nothing combined yet.
  static std::array<float, 4> ClearValue(vtkRayMarchFeatureSet::BlendKind blend);

  /**
   * Classify the combined partial results of `partial` (a float target, not bound) with
   * `features`' blend and classification (`table`, for a transfer function) into a float
   * target of its size, returned (not bound) to be drawn over the frame. Null when that
   * target cannot be made or the shader does not compile.
   */
  vtkRayMarchReducedImage* Resolve(vtkOpenGLRenderWindow* window,
    const vtkRayMarchReducedImage& partial,
    const vtkRayMarchFeatureSet& features,
    const vtkRayMarchTransferFunctionTable& table);

  /**
   * Draw `bricks` (the bricks' composited float image of the viewport's size, not bound)
   * over a frame of `samples` (> 1) samples a pixel with `quad`: on each pixel's samples
   * whose rays hit the whole volume's box (`wholeRays`: its box and NDC -> TC matrix), as
   * one texture's fragment covers them, so that the box's edges are antialiased alike; with
   * `opaqueGeometry`, each sample depth-tested at the box's entry, as one texture's.
   * Returns false when the shader does not compile (nothing drawn).
   */
  static bool DrawCovered(vtkOpenGLRenderWindow* window,
    const vtkRayMarchReducedImage& bricks,
    const vtkRayMarchRaySetup& wholeRays,
    int samples,
    bool opaqueGeometry,
    vtkRayMarchProxyQuad& quad,
    int originX,
    int originY,
    int width,
    int height);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkRayMarchReducedImage Resolved{ VTK_FLOAT };
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  std::string Source; // the quad's fragment shader
};

#endif
