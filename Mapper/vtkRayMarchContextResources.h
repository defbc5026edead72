/**
 * @class   vtkRayMarchContextResources
 * @brief   Everything the mapper keeps in one OpenGL context: the volume texture, the
 *          classification tables (one component's, or several components'), the noise, the
 * occupancy grid, the opaque depth, the quad, the offscreen targets and progressive refinement's
 * schedule.
 *
 * vtkRayMarchVolumeMapper keeps one per render window it draws in, so that one mapper in
 * several windows neither uploads its volume again at every switch nor frees one window's
 * objects in another's context.
 */
#ifndef vtkRayMarchContextResources_h
#define vtkRayMarchContextResources_h

#include "vtkRayMarchBrickResolve.h"
#include "vtkRayMarchComponentTables.h"
#include "vtkRayMarchFeatureSet.h"
#include "vtkRayMarchFrameSignature.h"
#include "vtkRayMarchGradientOpacityTable.h"
#include "vtkRayMarchGradientTexture.h"
#include "vtkRayMarchLabelMapTables.h"
#include "vtkRayMarchNoiseTexture.h"
#include "vtkRayMarchOccupancyGrid.h"
#include "vtkRayMarchOpaqueDepth.h"
#include "vtkRayMarchPreIntegrationTable.h"
#include "vtkRayMarchProgressiveRefinement.h"
#include "vtkRayMarchProxyQuad.h"
#include "vtkRayMarchReducedImage.h"
#include "vtkRayMarchTransferFunction2DTable.h"
#include "vtkRayMarchTransferFunctionTable.h"
#include "vtkRayMarchVolumeTexture.h"

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkShaderProgram;
class vtkWindow;

class vtkRayMarchContextResources
{
public:
  vtkRayMarchVolumeTexture Volume;
  vtkRayMarchTransferFunctionTable Table;
  vtkRayMarchComponentTables ComponentTables; // 2 to 4 components
  vtkRayMarchTransferFunction2DTable Table2D; // TF_2D
  vtkRayMarchVolumeTexture Mask;              // SetMaskInput's binary or label-map mask
  vtkRayMarchLabelMapTables LabelMap;         // the label map's colour, opacity tables
  vtkRayMarchGradientOpacityTable GradientOpacity;
  vtkRayMarchGradientTexture Gradients;
  vtkRayMarchNoiseTexture Noise;
  vtkRayMarchOccupancyGrid Occupancy;
  vtkRayMarchPreIntegrationTable PreIntegration;
  vtkRayMarchOpaqueDepth Depth;
  vtkRayMarchProxyQuad Quad;
  vtkRayMarchReducedImage Reduced;
  int OccupancyVolumeUpload = -1;          // the volume upload the block ranges belong to
  double OccupancyRange[2] = { 0.0, 0.0 }; // and the normalization range they were taken over
  // Progressive refinement: the sum of its frames, its schedule, the last frame's signature.
  vtkRayMarchReducedImage Accumulation{ VTK_FLOAT };
  vtkRayMarchProgressiveRefinement Progressive;
  vtkRayMarchFrameSignature ProgressiveSignature;
  // A bricked volume's: each brick's own volume side (texture, gradients, occupancy; the rest
  // of its set unused), and the float target the bricks are drawn into, back to front.
  std::vector<std::unique_ptr<vtkRayMarchContextResources>> Bricks;
  vtkRayMarchReducedImage BrickTarget{ VTK_FLOAT };
  vtkRayMarchBrickResolve BrickResolve; // the projections' partial results, classified

  /**
   * Activate the textures `features` needs and set their uniforms; those of the volume (its
   * texture, mask, gradients, occupancy) from `volume` when given (a brick's), else this.
   */
  void Bind(vtkShaderProgram* program,
    const vtkRayMarchFeatureSet& features,
    const int dims[3],
    double jitterRotation,
    const vtkRayMarchContextResources* volume = nullptr) const;
  void Unbind(const vtkRayMarchFeatureSet& features,
    const vtkRayMarchContextResources* volume = nullptr) const;

  /// Free every object, `window`'s context being current.
  void ReleaseGraphicsResources(vtkWindow* window);

  /**
   * Whether this context renders in software (NamesSoftwareRasterizer of its GL_RENDERER),
   * asked once; the context current.
   */
  bool RendersInSoftware();
  /// Whether a GL_RENDERER string names a software rasterizer: Mesa's llvmpipe, softpipe or
  /// swrast, SwiftShader, Windows' "GDI Generic" and "Microsoft Basic Render Driver", the
  /// "Apple Software Renderer" (case-insensitive; nullptr: no).
  static bool NamesSoftwareRasterizer(const char* renderer);

private:
  int SoftwareRasterizer = -1; // 1 software, 0 a GPU, -1 not asked yet
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchContextResources.h
