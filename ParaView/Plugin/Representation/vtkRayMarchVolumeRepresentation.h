/**
 * @class   vtkRayMarchVolumeRepresentation
 * @brief   ParaView's image volume representation, drawn by vtkRayMarchVolumeMapper.
 *
 * The representation "Ray March Volume" of image data (RayMarchVolumeRepresentation.xml):
 * everything vtkImageVolumeRepresentation does (the volume property, its transfer functions,
 * the blend mode, cropping, and across ranks the ordered compositing of the pieces by their
 * bounds), with vtkRayMarchVolumeMapper instead of vtkSmartVolumeMapper, and the mapper's own
 * settings as properties.
 *
 * Each rank's piece is marched on the sample lattice of the whole data set (the mapper's
 * WholeExtent, set to the representation's whole extent), so that the composited image of the
 * pieces is the image of the whole. It asks its input for one layer of ghost cells and, unlike
 * its superclass, which crops them, gives them to the mapper, which reads them for
 * interpolation and gradients across the faces between pieces but does not march them.
 */
#ifndef vtkRayMarchVolumeRepresentation_h
#define vtkRayMarchVolumeRepresentation_h

#include "vtkImageVolumeRepresentation.h"
#include "vtkRayMarchRepresentationModule.h" // for export macro

class vtkRayMarchVolumeMapper;

class VTKRAYMARCHREPRESENTATION_EXPORT vtkRayMarchVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkRayMarchVolumeRepresentation* New();
  vtkTypeMacro(vtkRayMarchVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mapper that draws the volume.
  vtkRayMarchVolumeMapper* GetRayMarchMapper() const { return this->RayMarchMapper; }

  ///@{
  /// The mapper's settings (vtkRayMarchVolumeMapper's of the same names).
  void SetSampleDistance(double distance);
  void SetAutoAdjustSampleDistances(int on);
  void SetUseJittering(int on);
  void SetJitterNoise(int noise);
  void SetPreIntegration(int on);
  void SetEmptySpaceSkipping(int on);
  void SetInteriorEmptySpaceSkipping(int on);
  void SetAutomaticEmptySpaceSkipping(int on);
  void SetTableLookup(int lookup);
  void SetMaximumBrickSize(int points);
  void SetGPUMemoryBudget(vtkIdType bytes);
  /// The bricks the mapper drew this rank's piece in, last frame (1: one texture).
  int GetNumberOfBricks() const;
  void SetProgressiveRefinement(int on);
  void SetProgressiveFrames(int frames);
  void SetProgressiveHalvings(int halvings);
  ///@}

protected:
  vtkRayMarchVolumeRepresentation();
  ~vtkRayMarchVolumeRepresentation() override;

  /// The superclass's, then the whole extent of the data that this rank holds a piece of.
  void UpdateMapperParameters() override;

  /// The superclass's request, with one layer of ghost cells.
  int RequestUpdateExtent(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /// The superclass's, then the piece with its ghost layers (the superclass crops them).
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkRayMarchVolumeRepresentation(const vtkRayMarchVolumeRepresentation&) = delete;
  void operator=(const vtkRayMarchVolumeRepresentation&) = delete;

  vtkRayMarchVolumeMapper* RayMarchMapper; // the same object as VolumeMapper
};

#endif
