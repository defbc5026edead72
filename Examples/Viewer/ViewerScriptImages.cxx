#include "ViewerScriptImages.h"

#include <vtkExtractVOI.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

/** The part [x, x + w) x [y, y + h) (rows from the top) of a bottom-up RGB image. */
vtkSmartPointer<vtkImageData> Crop(vtkImageData* image, const int box[4])
{
  int dims[3];
  image->GetDimensions(dims);
  const int y0 = dims[1] - box[1] - box[3];
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(image);
  voi->SetVOI(box[0], box[0] + box[2] - 1, y0, y0 + box[3] - 1, 0, 0);
  voi->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(voi->GetOutput());
  out->SetOrigin(0, 0, 0);
  out->SetExtent(0, box[2] - 1, 0, box[3] - 1, 0, 0);
  return out;
}

/** Mean absolute difference (levels) over the RGB channels of two images of one size. */
double MeanDifference(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!pa || !pb || pa->GetNumberOfTuples() != pb->GetNumberOfTuples())
  {
    return -1.0;
  }
  const int ca = pa->GetNumberOfComponents();
  const int cb = pb->GetNumberOfComponents();
  double sum = 0.0;
  const vtkIdType n = pa->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      sum += std::abs(static_cast<int>(pa->GetValue(i * ca + c)) - pb->GetValue(i * cb + c));
    }
  }
  return n > 0 ? sum / (3.0 * n) : 0.0;
}

double Mean(vtkImageData* image, const std::string& channel, bool& known)
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  known = p && (channel == "r" || channel == "g" || channel == "b" || channel == "gray");
  if (!known)
  {
    return 0.0;
  }
  const int c = channel == "g" ? 1 : (channel == "b" ? 2 : 0);
  const int nc = p->GetNumberOfComponents();
  double sum = 0.0;
  const vtkIdType n = p->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (channel == "gray")
    {
      sum += (p->GetValue(i * nc) + p->GetValue(i * nc + 1) + p->GetValue(i * nc + 2)) / 3.0;
    }
    else
    {
      sum += p->GetValue(i * nc + c);
    }
  }
  return n > 0 ? sum / n : 0.0;
}

/** Paint the rectangles (x, y, w, h from the top-left) black, in place. */
void MaskBoxes(vtkImageData* image, const std::vector<std::array<int, 4>>& boxes)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int nc = p->GetNumberOfComponents();
  for (const auto& box : boxes)
  {
    for (int y = std::max(0, box[1]); y < std::min(dims[1], box[1] + box[3]); ++y)
    {
      for (int x = std::max(0, box[0]); x < std::min(dims[0], box[0] + box[2]); ++x)
      {
        const vtkIdType row = dims[1] - 1 - y;
        for (int c = 0; c < nc; ++c)
        {
          p->SetValue((row * dims[0] + x) * nc + c, 0);
        }
      }
    }
  }
}

bool WritePng(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  return writer->GetErrorCode() == 0;
}
