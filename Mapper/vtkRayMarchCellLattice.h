/**
 * @class   vtkRayMarchCellLattice
 * @brief   An input's cell scalars as point scalars of the lattice of its cell centres.
 *
 * VTK 9.1 renders the cell scalars of an image as a 3D texture of the cell dimensions
 * (N - 1 per axis; vtkVolumeTexture::AdjustExtentForCell) whose texel centres are the cell
 * centres, stretched over the box of the points (vtkVolumeTexture::ComputeBounds: the cell
 * data's texture coordinates 0 and 1 are the first and last points, no half-texel inset).
 * This class makes that lattice: an image of N - 1 points per axis, the input's spacing and
 * direction, its origin moved half a cell in along every axis, the cell scalars as its point
 * scalars (the same array, not a copy). The mapper renders it as point data, over the
 * input's box (vtkRayMarchRaySetup's cell-data box), so that every step after validation
 * (the texture, the gradient's texel step, the occupancy grid) sees texels as VTK does.
 *
 * The lattice is rebuilt only when the input or its scalars changed, so that the texture
 * is not uploaded again on every frame.
 */
#ifndef vtkRayMarchCellLattice_h
#define vtkRayMarchCellLattice_h

#include "vtkNew.h"       // for vtkNew
#include "vtkTimeStamp.h" // for vtkTimeStamp

#include <string> // for std::string

class vtkDataArray;
class vtkImageData;

class vtkRayMarchCellLattice
{
public:
  /**
   * The lattice of `image`'s cells holding `cellScalars`; null, with `error` set, when an
   * axis has a single point (no cell along it: VTK 9.1 would upload a texture of no texels).
   */
  vtkImageData* Update(vtkImageData* image, vtkDataArray* cellScalars, std::string& error);

private:
  vtkNew<vtkImageData> Lattice;
  vtkTimeStamp BuildTime;
  vtkImageData* BuiltFrom = nullptr;    // identity only, never dereferenced
  vtkDataArray* BuiltScalars = nullptr; // identity only, never dereferenced
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchCellLattice.h
