#include "vtkRayMarchTissuePreset.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkRayMarchTissuePreset);

//------------------------------------------------------------------------------
void vtkRayMarchTissuePreset::Classify(double density, double rgba[4])
{
  if (density < MuscleEdge)
  {
    rgba[0] = 1.0, rgba[1] = 0.0, rgba[2] = 0.0, rgba[3] = 0.5;
  }
  else if (density < BoneEdge)
  {
    rgba[0] = 0.0, rgba[1] = 1.0, rgba[2] = 0.0, rgba[3] = 0.7;
  }
  else
  {
    rgba[0] = 1.0, rgba[1] = 1.0, rgba[2] = 1.0, rgba[3] = 1.0;
  }
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkFloatArray> vtkRayMarchTissuePreset::CreateLookupTable(int size)
{
  auto table = vtkSmartPointer<vtkFloatArray>::New();
  FillLookupTable(table, size);
  return table;
}

//------------------------------------------------------------------------------
void vtkRayMarchTissuePreset::FillLookupTable(vtkFloatArray* table, int size)
{
  size = std::max(size, 1);
  table->SetName("lab tissue preset");
  table->SetNumberOfComponents(4);
  table->SetNumberOfTuples(size);
  for (int i = 0; i < size; ++i)
  {
    double rgba[4];
    Classify((i + 0.5) / size, rgba);
    table->SetTuple(i, rgba);
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchTissuePreset::ApplyToProperty(vtkVolumeProperty* property,
  const double scalarRange[2])
{
  const double lo = scalarRange[0];
  const double width = scalarRange[1] > scalarRange[0] ? scalarRange[1] - scalarRange[0] : 1.0;
  const double epsilon = 1e-6 * width;
  auto scalar = [&](double d) { return lo + d * width; };

  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  // Node pairs: the value just below each edge, then the value at the edge.
  const double nodes[] = { 0.0, MuscleEdge, BoneEdge, 1.0 };
  for (int band = 0; band < 3; ++band)
  {
    double rgba[4];
    Classify(0.5 * (nodes[band] + nodes[band + 1]), rgba);
    const double start = scalar(nodes[band]);
    const double end = band < 2 ? scalar(nodes[band + 1]) - epsilon : scalar(nodes[band + 1]);
    color->AddRGBPoint(start, rgba[0], rgba[1], rgba[2]);
    color->AddRGBPoint(end, rgba[0], rgba[1], rgba[2]);
    opacity->AddPoint(start, rgba[3]);
    opacity->AddPoint(end, rgba[3]);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
}
