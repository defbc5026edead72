/**
 * @class   vtkRayMarchBrickImages
 * @brief   The input cut into its bricks' images (vtkRayMarchBrickLayout's stored extents),
 *          each with the input's origin, spacing and direction and a copy of its scalars.
 *
 * The copies keep the scalars' type and components (8- and 16-bit data stay 8/16-bit), so
 * each brick is uploaded as the whole would be. They are made again only when the scalars,
 * the image's geometry or the layout change; a brick's image keeps its identity between
 * frames, so its texture is not uploaded again either.
 */
#ifndef vtkRayMarchBrickImages_h
#define vtkRayMarchBrickImages_h

#include "vtkRayMarchBrickLayout.h"
#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer
#include "vtkType.h"                 // for vtkMTimeType

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkDataArray;
class vtkImageData;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchBrickImages
{
public:
  /// Cut `scalars` (point scalars of `image`) along `layout`, unless they were already.
  void Update(vtkImageData* image, vtkDataArray* scalars, const vtkRayMarchBrickLayout& layout);

  vtkImageData* GetImage(int brick) const { return this->Images[brick]; }
  vtkDataArray* GetScalars(int brick) const { return this->Scalars[brick]; }
  /// How many times the input was cut (for tests).
  int GetCutCount() const { return this->CutCount; }
  /// Free the copies.
  void Clear();

private:
  std::vector<vtkSmartPointer<vtkImageData>> Images;
  std::vector<vtkSmartPointer<vtkDataArray>> Scalars;
  vtkDataArray* CutArray = nullptr; // identity only, never dereferenced
  vtkMTimeType CutTime = 0;         // the scalars' and the image's MTime when cut
  std::vector<std::array<int, 6>> CutExtents;
  int CutCount = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchBrickImages.h
