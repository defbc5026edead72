/**
 * @class   vtkRayMarchVolumeMapper
 * @brief   A GPU volume mapper with its own GLSL ray marcher.
 *
 * vtkRayMarchVolumeMapper renders a 1-component vtkImageData (point scalars) by marching one
 * ray per pixel through the volume's box, in the volume's texture coordinates. It reads the
 * settings VTK already expresses, with VTK's meaning, so that swapping
 * vtkGPUVolumeRayCastMapper for this class is all a VTK user has to do:
 *
 * - the vtkVolumeProperty's colour and scalar-opacity functions, its interpolation type and
 *   its ScalarOpacityUnitDistance (opacity correction as VTK does it);
 * - SampleDistance, in the input's physical (model) units; there is no automatic adjustment,
 *   the step is always the one set;
 * - the blend mode (composite), the clipping planes of vtkAbstractMapper, UseJittering;
 * - opaque geometry already drawn in the frame stops the rays.
 *
 * Beyond VTK it offers the lab's grayscale classification (colour = opacity = density, the
 * density being the scalar normalized to [0, 1] by the scalar range) and a cap on the number
 * of samples per ray (MaximumNumberOfSamples).
 *
 * The mapper is made of small parts, one job each: vtkRayMarchVolumeTexture (the 3D texture),
 * vtkRayMarchTransferFunctionTable (the lookup table), vtkRayMarchRaySetup (matrices and box),
 * vtkRayMarchShaderComposer (the GLSL, from Mapper/glsl/).
 *
 * @sa vtkGPUVolumeRayCastMapper vtkRayMarchPhantomSource
 */
#ifndef vtkRayMarchVolumeMapper_h
#define vtkRayMarchVolumeMapper_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkVolumeMapper.h"

#include <memory> // for std::unique_ptr

class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkRayMarchVolumeMapper* New();
  vtkTypeMacro(vtkRayMarchVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How a density becomes a colour and an opacity.
  enum Classification
  {
    /// The vtkVolumeProperty's colour and scalar-opacity functions (VTK's behaviour).
    TRANSFER_FUNCTION = 0,
    /// The lab's grayscale: (r, g, b, a) = (d, d, d, d) with d the normalized density.
    GRAYSCALE = 1
  };

  ///@{
  /**
   * Distance between two samples along a ray, in the input's physical units (VTK's
   * SampleDistance). Default 1.0, as vtkGPUVolumeRayCastMapper. Must be > 0.
   */
  vtkSetClampMacro(SampleDistance, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /**
   * Largest number of samples a ray takes (the lab's cap, default 1000). Rays longer than
   * MaximumNumberOfSamples * SampleDistance stop early; the mapper warns once per setting
   * when that happens. 0 means as many as the longest ray through the box needs, itself
   * bounded by HardSampleLimit so that no setting can hang the GPU.
   */
  vtkSetClampMacro(MaximumNumberOfSamples, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfSamples, int);
  ///@}

  /// The most samples a ray may take whatever MaximumNumberOfSamples says.
  static constexpr int HardSampleLimit = 1 << 20;

  ///@{
  /**
   * Offset the first sample of each ray by a random fraction of the step (VTK's name).
   * Off by default.
   */
  vtkSetMacro(UseJittering, vtkTypeBool);
  vtkGetMacro(UseJittering, vtkTypeBool);
  vtkBooleanMacro(UseJittering, vtkTypeBool);
  ///@}

  ///@{
  /** Classification: TRANSFER_FUNCTION (default) or GRAYSCALE. */
  vtkSetClampMacro(Classification, int, TRANSFER_FUNCTION, GRAYSCALE);
  vtkGetMacro(Classification, int);
  void SetClassificationToTransferFunction() { this->SetClassification(TRANSFER_FUNCTION); }
  void SetClassificationToGrayscale() { this->SetClassification(GRAYSCALE); }
  ///@}

  /**
   * Draw the volume into the current frame. Called by vtkVolume; not meant to be called
   * directly.
   */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  /** Free every OpenGL object the mapper holds for this window. */
  void ReleaseGraphicsResources(vtkWindow* window) override;

  ///@{
  /**
   * What the mapper did, for tests and benchmarks: how many times the volume texture and
   * the transfer-function table were uploaded, and the last composed fragment shader.
   */
  int GetVolumeUploadCount() const;
  int GetTableBuildCount() const;
  const char* GetLastFragmentShaderSource() const;
  ///@}

protected:
  vtkRayMarchVolumeMapper();
  ~vtkRayMarchVolumeMapper() override;

  double SampleDistance = 1.0;
  int MaximumNumberOfSamples = 1000;
  vtkTypeBool UseJittering = 0;
  int Classification = TRANSFER_FUNCTION;

private:
  vtkRayMarchVolumeMapper(const vtkRayMarchVolumeMapper&) = delete;
  void operator=(const vtkRayMarchVolumeMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
