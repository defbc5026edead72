#include "vtkRayMarchBrickImages.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>

//------------------------------------------------------------------------------
void vtkRayMarchBrickImages::Update(vtkImageData* image,
  vtkDataArray* scalars,
  const vtkRayMarchBrickLayout& layout)
{
  const auto& bricks = layout.GetBricks();
  std::vector<std::array<int, 6>> extents;
  for (const auto& brick : bricks)
  {
    extents.push_back(brick.Stored);
  }
  const vtkMTimeType time = std::max(scalars->GetMTime(), image->GetMTime());
  if (scalars == this->CutArray && time == this->CutTime && extents == this->CutExtents)
  {
    return;
  }
  this->Clear();
  int extent[6];
  image->GetExtent(extent);
  const vtkIdType rowLength = extent[1] - extent[0] + 1;
  const vtkIdType sliceLength = rowLength * (extent[3] - extent[2] + 1);
  for (const auto& stored : extents)
  {
    vtkNew<vtkImageData> piece;
    piece->SetExtent(const_cast<int*>(stored.data()));
    piece->SetOrigin(image->GetOrigin());
    piece->SetSpacing(image->GetSpacing());
    piece->SetDirectionMatrix(image->GetDirectionMatrix());
    vtkSmartPointer<vtkDataArray> copy =
      vtkSmartPointer<vtkDataArray>::Take(scalars->NewInstance());
    copy->SetName(scalars->GetName());
    copy->SetNumberOfComponents(scalars->GetNumberOfComponents());
    copy->SetNumberOfTuples(piece->GetNumberOfPoints());
    // Row by row (x is contiguous in both).
    const vtkIdType width = stored[1] - stored[0] + 1;
    vtkIdType destination = 0;
    for (int k = stored[4]; k <= stored[5]; ++k)
    {
      for (int j = stored[2]; j <= stored[3]; ++j, destination += width)
      {
        const vtkIdType source =
          (k - extent[4]) * sliceLength + (j - extent[2]) * rowLength + (stored[0] - extent[0]);
        copy->InsertTuples(destination, width, source, scalars);
      }
    }
    piece->GetPointData()->SetScalars(copy);
    this->Images.emplace_back(piece);
    this->Scalars.push_back(copy);
  }
  this->CutArray = scalars;
  this->CutTime = time;
  this->CutExtents = extents;
  ++this->CutCount;
}

//------------------------------------------------------------------------------
void vtkRayMarchBrickImages::Clear()
{
  this->Images.clear();
  this->Scalars.clear();
  this->CutArray = nullptr;
  this->CutTime = 0;
  this->CutExtents.clear();
}
