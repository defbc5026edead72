#include "vtkRayMarchCellLattice.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

//------------------------------------------------------------------------------
vtkImageData* vtkRayMarchCellLattice::Update(vtkImageData* image,
  vtkDataArray* cellScalars,
  std::string& error)
{
  int extent[6];
  image->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    if (extent[2 * a + 1] <= extent[2 * a])
    {
      error = "cell scalars need at least two points along each axis (a cell between them); "
              "this image has one along axis " +
        std::to_string(a);
      return nullptr;
    }
  }
  const bool current = image == this->BuiltFrom && cellScalars == this->BuiltScalars &&
    image->GetMTime() <= this->BuildTime && cellScalars->GetMTime() <= this->BuildTime;
  if (current)
  {
    return this->Lattice;
  }
  // Cell (i, j, k) of the extent's points i .. i + 1 has its centre at the continuous
  // index (i + 1/2, j + 1/2, k + 1/2): the lattice's point i, with the same spacing and
  // direction and the origin at the index (1/2, 1/2, 1/2).
  double origin[3];
  image->TransformContinuousIndexToPhysicalPoint(0.5, 0.5, 0.5, origin);
  this->Lattice->Initialize();
  this->Lattice->SetExtent(
    extent[0], extent[1] - 1, extent[2], extent[3] - 1, extent[4], extent[5] - 1);
  this->Lattice->SetSpacing(image->GetSpacing());
  this->Lattice->SetDirectionMatrix(image->GetDirectionMatrix());
  this->Lattice->SetOrigin(origin);
  this->Lattice->GetPointData()->SetScalars(cellScalars);
  this->BuiltFrom = image;
  this->BuiltScalars = cellScalars;
  this->BuildTime.Modified();
  return this->Lattice;
}
