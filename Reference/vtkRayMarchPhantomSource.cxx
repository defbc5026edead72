#include "vtkRayMarchPhantomSource.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolumeProperty.h"

#include <algorithm>   // for std::min, std::max
#include <cmath>       // for std::floor
#include <type_traits> // for std::is_integral
#include <vector>      // for std::vector

vtkStandardNewMacro(vtkRayMarchPhantomSource);

namespace
{
// s = min + d * (max - min), rounded to nearest and clamped to [min, max] for integer types.
template<typename T>
T DensityToScalar(double d, double smin, double smax)
{
  const double s = smin + d * (smax - smin);
  if (std::is_integral<T>::value)
  {
    return static_cast<T>(std::min(smax, std::max(smin, std::floor(s + 0.5))));
  }
  return static_cast<T>(s);
}

// Fills the scalars of extent ext (global indices) of a grid of dims points.
template<typename T>
void FillPhantom(T* out, const int ext[6], const int dims[3], double smin, double smax)
{
  const vtkIdType nx = ext[1] - ext[0] + 1;
  const vtkIdType ny = ext[3] - ext[2] + 1;
  const vtkIdType nz = ext[5] - ext[4] + 1;
  std::vector<double> u(nx), v(ny), w(nz);
  for (vtkIdType i = 0; i < nx; ++i)
  {
    u[i] = vtkRayMarchPhantomSource::NormalizedCoordinate(ext[0] + static_cast<int>(i), dims[0]);
  }
  for (vtkIdType j = 0; j < ny; ++j)
  {
    v[j] = vtkRayMarchPhantomSource::NormalizedCoordinate(ext[2] + static_cast<int>(j), dims[1]);
  }
  for (vtkIdType k = 0; k < nz; ++k)
  {
    w[k] = vtkRayMarchPhantomSource::NormalizedCoordinate(ext[4] + static_cast<int>(k), dims[2]);
  }

  // Each voxel depends on its own coordinates only: any split of the slices gives the same data.
  vtkSMPTools::For(0,
    nz,
    [&](vtkIdType kBegin, vtkIdType kEnd)
    {
      for (vtkIdType k = kBegin; k < kEnd; ++k)
      {
        T* slice = out + k * nx * ny;
        for (vtkIdType j = 0; j < ny; ++j)
        {
          T* row = slice + j * nx;
          for (vtkIdType i = 0; i < nx; ++i)
          {
            row[i] =
              DensityToScalar<T>(vtkRayMarchPhantomSource::DensityAt(u[i], v[j], w[k]), smin, smax);
          }
        }
      }
    });
}

bool ValidDimensions(const int dims[3])
{
  return dims[0] >= 1 && dims[1] >= 1 && dims[2] >= 1;
}

bool ValidSpacing(const double spacing[3])
{
  // Written so that NaN is refused too.
  return spacing[0] > 0.0 && spacing[1] > 0.0 && spacing[2] > 0.0;
}
}

//------------------------------------------------------------------------------
vtkRayMarchPhantomSource::vtkRayMarchPhantomSource()
{
  this->SetNumberOfInputPorts(0);
  this->Dimensions[0] = this->Dimensions[1] = this->Dimensions[2] = 64;
  this->Spacing[0] = this->Spacing[1] = this->Spacing[2] = 1.0;
  this->Origin[0] = this->Origin[1] = this->Origin[2] = 0.0;
  this->OutputScalarType = VTK_SHORT;
}

//------------------------------------------------------------------------------
bool vtkRayMarchPhantomSource::IsSupportedScalarType(int scalarType)
{
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
    case VTK_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_FLOAT:
    case VTK_DOUBLE:
      return true;
    default:
      return false;
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchPhantomSource::GetScalarRange(int scalarType, double range[2])
{
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
      range[0] = 0.0;
      range[1] = 255.0;
      break;
    case VTK_CHAR:
      range[0] = -128.0;
      range[1] = 127.0;
      break;
    case VTK_UNSIGNED_SHORT:
      range[0] = 0.0;
      range[1] = 4095.0;
      break;
    case VTK_SHORT:
    case VTK_INT:
    case VTK_FLOAT:
    case VTK_DOUBLE:
      range[0] = -1024.0;
      range[1] = 3071.0;
      break;
    default:
      range[0] = 0.0;
      range[1] = -1.0;
      break;
  }
}

//------------------------------------------------------------------------------
double vtkRayMarchPhantomSource::NormalizedCoordinate(int i, int dim)
{
  return dim > 1 ? static_cast<double>(i) / static_cast<double>(dim - 1) : 0.5;
}

//------------------------------------------------------------------------------
double vtkRayMarchPhantomSource::DensityAt(double u, double v, double w)
{
  const double c = Center();
  const double x = u - c;
  const double y = v - c;
  const double z = w - c;

  // Body: (x/ax)^2 + (y/ay)^2 + (z/az)^2 <= 1; everything else is clipped to it.
  const double ex = x / BodySemiAxisX();
  const double ey = y / BodySemiAxisY();
  const double ez = z / BodySemiAxisZ();
  if (!(ex * ex + ey * ey + ez * ez <= 1.0))
  {
    return AirDensity();
  }

  // Later features win: rod > plate > bone sphere > muscle shell > tissue.
  const double rx = u - RodX();
  const double ry = v - RodY();
  if (rx * rx + ry * ry <= RodRadius() * RodRadius())
  {
    return RodDensity();
  }
  if (v >= PlateYMinimum() && v <= PlateYMaximum())
  {
    return PlateDensity();
  }
  const double r2 = x * x + y * y + z * z;
  if (r2 < BoneCoreRadius() * BoneCoreRadius())
  {
    return BoneCoreDensity();
  }
  if (r2 <= BoneSphereRadius() * BoneSphereRadius())
  {
    return BoneDensity();
  }
  if (r2 >= MuscleShellInnerRadius() * MuscleShellInnerRadius() &&
    r2 <= MuscleShellOuterRadius() * MuscleShellOuterRadius())
  {
    return MuscleDensity();
  }
  return TissueDensity();
}

//------------------------------------------------------------------------------
int vtkRayMarchPhantomSource::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);

  // Bad dimensions give an empty extent here; RequestData reports them.
  int wholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  if (ValidDimensions(this->Dimensions))
  {
    for (int a = 0; a < 3; ++a)
    {
      wholeExtent[2 * a + 1] = this->Dimensions[a] - 1;
    }
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent, 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, this->OutputScalarType, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkRayMarchPhantomSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("No vtkImageData output.");
    return 0;
  }

  if (!ValidDimensions(this->Dimensions))
  {
    output->Initialize();
    vtkErrorMacro("Dimensions must be >= 1, got ("
      << this->Dimensions[0] << ", " << this->Dimensions[1] << ", " << this->Dimensions[2] << ").");
    return 0;
  }
  if (!ValidSpacing(this->Spacing))
  {
    output->Initialize();
    vtkErrorMacro("Spacing must be > 0, got (" << this->Spacing[0] << ", " << this->Spacing[1]
                                               << ", " << this->Spacing[2] << ").");
    return 0;
  }
  if (!IsSupportedScalarType(this->OutputScalarType))
  {
    output->Initialize();
    vtkErrorMacro("Unsupported OutputScalarType "
      << this->OutputScalarType << " (" << vtkImageScalarTypeNameMacro(this->OutputScalarType)
      << ").");
    return 0;
  }

  // The requested piece, within the whole extent.
  int ext[6] = {
    0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0, this->Dimensions[2] - 1
  };
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    const int* uExt = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT());
    for (int a = 0; a < 3; ++a)
    {
      ext[2 * a] = std::max(ext[2 * a], uExt[2 * a]);
      ext[2 * a + 1] = std::min(ext[2 * a + 1], uExt[2 * a + 1]);
    }
  }

  output->SetExtent(ext);
  output->SetSpacing(this->Spacing);
  output->SetOrigin(this->Origin);
  output->AllocateScalars(this->OutputScalarType, 1);
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  if (!scalars)
  {
    // An empty update extent: nothing to fill.
    return 1;
  }
  scalars->SetName("density");
  if (scalars->GetNumberOfTuples() == 0)
  {
    return 1;
  }

  double range[2];
  GetScalarRange(this->OutputScalarType, range);
  void* ptr = scalars->GetVoidPointer(0);
  switch (this->OutputScalarType)
  {
    case VTK_UNSIGNED_CHAR:
      FillPhantom(static_cast<unsigned char*>(ptr), ext, this->Dimensions, range[0], range[1]);
      break;
    case VTK_CHAR:
      FillPhantom(static_cast<char*>(ptr), ext, this->Dimensions, range[0], range[1]);
      break;
    case VTK_SHORT:
      FillPhantom(static_cast<short*>(ptr), ext, this->Dimensions, range[0], range[1]);
      break;
    case VTK_UNSIGNED_SHORT:
      FillPhantom(static_cast<unsigned short*>(ptr), ext, this->Dimensions, range[0], range[1]);
      break;
    case VTK_INT:
      FillPhantom(static_cast<int*>(ptr), ext, this->Dimensions, range[0], range[1]);
      break;
    case VTK_FLOAT:
      FillPhantom(static_cast<float*>(ptr), ext, this->Dimensions, range[0], range[1]);
      break;
    case VTK_DOUBLE:
      FillPhantom(static_cast<double*>(ptr), ext, this->Dimensions, range[0], range[1]);
      break;
    default:
      break; // refused above
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkRayMarchPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: (" << this->Dimensions[0] << ", " << this->Dimensions[1] << ", "
     << this->Dimensions[2] << ")\n";
  os << indent << "Spacing: (" << this->Spacing[0] << ", " << this->Spacing[1] << ", "
     << this->Spacing[2] << ")\n";
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "OutputScalarType: " << this->OutputScalarType << " ("
     << vtkImageScalarTypeNameMacro(this->OutputScalarType) << ")\n";
}

//------------------------------------------------------------------------------
void vtkRayMarchPhantomSource::ApplyTransferFunction2D(vtkVolumeProperty* property)
{
  if (!property)
  {
    return;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(128, 64, 1);
  image->AllocateScalars(VTK_FLOAT, 4);
  auto* p = static_cast<float*>(image->GetScalarPointer());
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 128; ++x, p += 4)
    {
      const float d = x / 127.0f, g = y / 63.0f;
      p[0] = d;
      p[1] = 0.5f * (d + g);
      p[2] = 1.0f - d;
      p[3] = d < 0.15f ? 0.0f : 0.05f * d * (0.2f + 0.8f * g);
    }
  }
  property->SetTransferFunction2D(image);
  property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
}

//------------------------------------------------------------------------------
void vtkRayMarchPhantomSource::ApplyTransferFunction(vtkVolumeProperty* property,
  const double range[2],
  bool isoSurface)
{
  if (!property)
  {
    return;
  }
  auto s = [&](double d) { return range[0] + d * (range[1] - range[0]); };
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(s(0.0), 0.0, 0.0, 0.0);
  color->AddRGBPoint(s(0.15), 0.8, 0.3, 0.2);
  color->AddRGBPoint(s(0.265), 0.3, 0.8, 0.3);
  color->AddRGBPoint(s(0.6), 1.0, 1.0, 0.9);
  color->AddRGBPoint(s(1.0), 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  if (isoSurface)
  {
    opacity->AddPoint(s(0.0), 0.0);
    opacity->AddPoint(s(0.2), 0.35);
    opacity->AddPoint(s(1.0), 1.0);
  }
  else
  {
    opacity->AddPoint(s(0.0), 0.0);
    opacity->AddPoint(s(0.05), 0.0);
    opacity->AddPoint(s(0.15), 0.02);
    opacity->AddPoint(s(0.265), 0.08);
    opacity->AddPoint(s(0.6), 0.3);
    opacity->AddPoint(s(1.0), 0.6);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
}
