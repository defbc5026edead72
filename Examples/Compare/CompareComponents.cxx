// raymarch-compare's scalars: the volume's values as cell scalars, or several components
// built from them, and the functions and weights of each component (scene keys scalars,
// components, independent-components, component-weights).

#include "CompareCommon.h"

#include "raymarchCommandLine.h"

#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolumeProperty.h>

#include <algorithm>

#include <array>

namespace raymarchCompare
{
namespace
{

/// What one built component holds, from the volume's value v at (i, j, k).
enum class Shape
{
  Same,        // v
  RangeMirror, // min + max - v
  MirrorX,     // v at (N - 1 - i, j, k)
  MirrorY,
  MirrorZ
};

/// Independent components and two dependent ones: the volume, then the volume mirrored
/// along x, y, z (the same range, a different picture each). Four dependent ones (RGBA):
/// red the volume, green its range mirror, blue the volume mirrored along x, alpha the
/// volume (the opacity function, over the volume's range). Three dependent ones (which VTK
/// 9.1 does not render): the volume, mirrored along x, its range mirror.
std::array<Shape, 4> Shapes(const Options& o)
{
  if (o.IndependentComponents || o.Components == 2)
  {
    return { Shape::Same, Shape::MirrorX, Shape::MirrorY, Shape::MirrorZ };
  }
  if (o.Components == 3)
  {
    return { Shape::Same, Shape::MirrorX, Shape::RangeMirror, Shape::Same };
  }
  return { Shape::Same, Shape::RangeMirror, Shape::MirrorX, Shape::Same };
}

vtkSmartPointer<vtkDataArray> BuildComponents(const Options& o, vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  double range[2];
  scalars->GetFiniteRange(range, 0);
  int dims[3];
  image->GetDimensions(dims);
  vtkSmartPointer<vtkDataArray> out;
  out.TakeReference(scalars->NewInstance());
  out->SetName("components");
  out->SetNumberOfComponents(o.Components);
  out->SetNumberOfTuples(scalars->GetNumberOfTuples());
  const auto shapes = Shapes(o);
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const vtkIdType id =
          i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k);
        for (int c = 0; c < o.Components; ++c)
        {
          int at[3] = { i, j, k };
          const Shape shape = shapes[c];
          if (shape == Shape::MirrorX || shape == Shape::MirrorY || shape == Shape::MirrorZ)
          {
            const int axis = shape == Shape::MirrorX ? 0 : (shape == Shape::MirrorY ? 1 : 2);
            at[axis] = dims[axis] - 1 - at[axis];
          }
          const vtkIdType from = at[0] +
            static_cast<vtkIdType>(dims[0]) * (at[1] + static_cast<vtkIdType>(dims[1]) * at[2]);
          const double v = scalars->GetComponent(from, 0);
          out->SetComponent(id, c, shape == Shape::RangeMirror ? range[0] + range[1] - v : v);
        }
      }
    }
  }
  return out;
}

/// The image one point larger along each axis whose cell centres are @p image's points, the
/// array as its cell scalars.
vtkSmartPointer<vtkImageData> AsCellScalars(vtkImageData* image, vtkDataArray* array)
{
  auto cells = vtkSmartPointer<vtkImageData>::New();
  int extent[6];
  image->GetExtent(extent);
  cells->SetExtent(extent[0], extent[1] + 1, extent[2], extent[3] + 1, extent[4], extent[5] + 1);
  cells->SetSpacing(image->GetSpacing());
  cells->SetDirectionMatrix(image->GetDirectionMatrix());
  double origin[3];
  image->TransformContinuousIndexToPhysicalPoint(-0.5, -0.5, -0.5, origin);
  cells->SetOrigin(origin);
  cells->GetCellData()->SetScalars(array);
  return cells;
}

/// @p function with its colours' channels turned `turns` times (r, g, b) -> (g, b, r).
vtkSmartPointer<vtkColorTransferFunction> TurnedColours(vtkColorTransferFunction* function,
  int turns)
{
  auto turned = vtkSmartPointer<vtkColorTransferFunction>::New();
  for (int n = 0; n < function->GetSize(); ++n)
  {
    double node[6]; // x, r, g, b, midpoint, sharpness
    function->GetNodeValue(n, node);
    const double* rgb = node + 1;
    turned->AddRGBPoint(
      node[0], rgb[turns % 3], rgb[(turns + 1) % 3], rgb[(turns + 2) % 3], node[4], node[5]);
  }
  return turned;
}

/// An unsigned char mask on @p image's structure, of its points or (@p cells) its cells: 1
/// inside the ball of radius 0.3 about the centre in fractions of each axis, 0 outside;
/// with @p labels also 2 outside it where the x fraction is > 0.2, and 3 at the other points
/// where the y fraction is < -0.25.
vtkSmartPointer<vtkImageData> SphereMask(vtkImageData* image, bool cells, bool labels)
{
  auto mask = vtkSmartPointer<vtkImageData>::New();
  mask->CopyStructure(image);
  int n[3];
  image->GetDimensions(n);
  for (int a = 0; a < 3 && cells; ++a)
  {
    n[a] = std::max(n[a] - 1, 1);
  }
  vtkNew<vtkUnsignedCharArray> values;
  values->SetName("mask");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n[0]) * n[1] * n[2]);
  vtkIdType id = 0;
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i, ++id)
      {
        const double u[3] = {
          (i + 0.5) / n[0] - 0.5, (j + 0.5) / n[1] - 0.5, (k + 0.5) / n[2] - 0.5
        };
        unsigned char label = u[0] * u[0] + u[1] * u[1] + u[2] * u[2] < 0.09 ? 1 : 0;
        if (labels && label == 0)
        {
          label = u[0] > 0.2 ? 2 : (u[1] < -0.25 ? 3 : 0);
        }
        values->SetValue(id, label);
      }
    }
  }
  if (cells)
  {
    mask->GetCellData()->SetScalars(values);
  }
  else
  {
    mask->GetPointData()->SetScalars(values);
  }
  return mask;
}

} // namespace

void ShapeScalars(const Options& o, Scene& scene)
{
  vtkImageData* image = scene.Image;
  vtkSmartPointer<vtkDataArray> array = image->GetPointData()->GetScalars();
  if (o.Components > 1)
  {
    array = BuildComponents(o, image);
  }
  if (o.Scalars == "cells")
  {
    scene.Image = AsCellScalars(image, array);
    scene.VolumeText += ", as cell scalars";
  }
  else if (o.Components > 1)
  {
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->CopyStructure(image);
    copy->GetPointData()->SetScalars(array);
    scene.Image = copy;
  }
  if (o.Mask != "none")
  {
    scene.Mask = SphereMask(scene.Image, o.Scalars == "cells", o.Mask == "labels");
    scene.VolumeText += ", a " + o.MaskType + " " + o.Mask + " mask";
  }
  if (o.Components > 1)
  {
    scene.VolumeText += ", " + std::to_string(o.Components) +
      (o.IndependentComponents ? " independent" : " dependent") + " components";
  }
}

void ApplyComponentFunctions(const Options& o, const Scene&, vtkVolumeProperty* property)
{
  if (o.Components < 2)
  {
    return;
  }
  property->SetIndependentComponents(o.IndependentComponents ? 1 : 0);
  if (!o.IndependentComponents)
  {
    return;
  }
  // Component c: component 0's opacity, its colours turned c times, the scene's weight.
  for (int c = 0; c < o.Components; ++c)
  {
    if (c > 0)
    {
      property->SetColor(c, TurnedColours(property->GetRGBTransferFunction(0), c));
      property->SetScalarOpacity(c, property->GetScalarOpacity(0));
    }
    property->SetComponentWeight(c, o.ComponentWeights[c]);
  }
}

void ApplyLabelFunctions(const Options& o, const Scene& scene, vtkVolumeProperty* property)
{
  if (o.LabelFunctions == "none")
  {
    return;
  }
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  vtkNew<vtkPiecewiseFunction> fainter;
  for (int n = 0; n < opacity->GetSize(); ++n)
  {
    double node[4];
    opacity->GetNodeValue(n, node);
    fainter->AddPoint(node[0], 0.6 * node[1], node[2], node[3]);
  }
  property->SetLabelColor(1, TurnedColours(property->GetRGBTransferFunction(0), 1));
  property->SetLabelScalarOpacity(1, fainter);
  property->SetLabelColor(2, TurnedColours(property->GetRGBTransferFunction(0), 2));
  if (o.LabelFunctions == "gradient")
  {
    // 0 where the scalar is flat, 1 from half of VTK's gradient-magnitude range
    // ((max - min) / 4) on: label 1's surfaces kept, its interior faint.
    const double top = 0.25 * (scene.Range[1] - scene.Range[0]);
    vtkNew<vtkPiecewiseFunction> gradient;
    gradient->AddPoint(0.0, 0.0);
    gradient->AddPoint(0.5 * top, 1.0);
    property->SetLabelGradientOpacity(1, gradient);
  }
}

} // namespace raymarchCompare
