/**
 * @class   vtkRayMarchFrameSignature
 * @brief   Everything a volume's frame depends on, as numbers: two frames whose signatures
 *          match draw the same image (progressive refinement accumulates them).
 *
 * Times holds modification times (MTime) and identities (addresses), compared exactly: the
 * mapper (every setting, its clipping-plane collection) and each clipping plane, the
 * vtkVolume and its matrix, the vtkVolumeProperty (its time includes its transfer
 * functions'), the input image and its scalars, the mask image (its time includes its
 * scalars'), the renderer's lights and its lighting switches, every other 3D prop of the
 * renderer (its visibility and VTK's redraw time, which includes an actor's mapper and
 * input: opaque geometry stops the rays), the viewport's size and origin and the frame's
 * step. 2D props are drawn over the frame after the volumes (VTK's
 * overlay) and are left out.
 *
 * View holds the active camera's composite projection matrix (world to NDC) by value,
 * compared to within 1e-6 of each entry's size: vtkWindowToImageFilter sets the camera's
 * window centre and view angle around its render, which moves the matrix by about 1e-8
 * (float rounding) and back; a change that small moves no ray by a visible amount.
 */
#ifndef vtkRayMarchFrameSignature_h
#define vtkRayMarchFrameSignature_h

#include "vtkRayMarchMapperModule.h" // for export macro

#include <vector> // for std::vector

class vtkAbstractVolumeMapper;
class vtkDataArray;
class vtkImageData;
class vtkRenderer;
class vtkVolume;

struct VTKRAYMARCHMAPPER_EXPORT vtkRayMarchFrameSignature
{
  std::vector<double> Times;
  std::vector<double> View;

  /// The signature of `volume`'s frame in `renderer`; `viewport` is (x, y, width, height);
  /// `mask` the mapper's mask input (SetMaskInput), if any.
  static vtkRayMarchFrameSignature Of(vtkRenderer* renderer,
    vtkVolume* volume,
    vtkAbstractVolumeMapper* mapper,
    vtkImageData* image,
    vtkDataArray* scalars,
    const int viewport[4],
    double step,
    vtkImageData* mask = nullptr);

  /// Times equal, View within 1e-6 relative, entry by entry.
  bool Matches(const vtkRayMarchFrameSignature& other) const;

  /// The relative tolerance of View.
  static constexpr double ViewTolerance = 1e-6;
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchFrameSignature.h
