// vtkRayMarchReferenceRenderer: the public API, Prepare's phases (check the input, then the
// geometry, the volume, the classification, the marching settings, the iso values, the
// clipping planes), Render, TraceRay and the result. One ray: vtkRayMarchReferenceTrace.cxx;
// the volume's copy and blocks: vtkRayMarchReferenceInternals.cxx.
#include "vtkRayMarchReferenceRenderer.h"
#include "vtkRayMarchReferenceInternals.h"

#include "vtkCellData.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <memory>

using namespace raymarch_reference;

vtkStandardNewMacro(vtkRayMarchReferenceRenderer);

//------------------------------------------------------------------------------
vtkRayMarchReferenceRenderer::vtkRayMarchReferenceRenderer()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkRayMarchReferenceRenderer::~vtkRayMarchReferenceRenderer() = default;

//------------------------------------------------------------------------------
void vtkRayMarchReferenceRenderer::SetInputData(vtkImageData* image)
{
  if (this->Internals->Input != image)
  {
    this->Internals->Input = image;
    this->Modified();
  }
}

vtkImageData* vtkRayMarchReferenceRenderer::GetInput() const
{
  return this->Internals->Input;
}

void vtkRayMarchReferenceRenderer::SetProperty(vtkVolumeProperty* property)
{
  if (this->Internals->Property != property)
  {
    this->Internals->Property = property;
    this->Modified();
  }
}

vtkVolumeProperty* vtkRayMarchReferenceRenderer::GetProperty() const
{
  return this->Internals->Property;
}

void vtkRayMarchReferenceRenderer::SetCamera(vtkCamera* camera)
{
  if (this->Internals->Camera != camera)
  {
    this->Internals->Camera = camera;
    this->Modified();
  }
}

vtkCamera* vtkRayMarchReferenceRenderer::GetCamera() const
{
  return this->Internals->Camera;
}

void vtkRayMarchReferenceRenderer::SetVolumeMatrix(vtkMatrix4x4* matrix)
{
  if (!matrix)
  {
    this->Internals->VolumeMatrix = nullptr;
  }
  else
  {
    this->Internals->VolumeMatrix = vtkSmartPointer<vtkMatrix4x4>::New();
    this->Internals->VolumeMatrix->DeepCopy(matrix);
  }
  this->Modified();
}

vtkMatrix4x4* vtkRayMarchReferenceRenderer::GetVolumeMatrix() const
{
  return this->Internals->VolumeMatrix;
}

void vtkRayMarchReferenceRenderer::SetClippingPlanes(vtkPlaneCollection* planes)
{
  if (this->Internals->Planes != planes)
  {
    this->Internals->Planes = planes;
    this->Modified();
  }
}

vtkPlaneCollection* vtkRayMarchReferenceRenderer::GetClippingPlanes() const
{
  return this->Internals->Planes;
}

const std::vector<float>& vtkRayMarchReferenceRenderer::GetRGBA() const
{
  return this->Internals->RGBA;
}

const std::vector<double>& vtkRayMarchReferenceRenderer::GetRayLengths() const
{
  return this->Internals->Lengths;
}

double vtkRayMarchReferenceRenderer::GetNumberOfSamples() const
{
  return this->Internals->SampleCount;
}

//------------------------------------------------------------------------------
// Prepare: check the input, then take the scene in, phase by phase, into vtkInternals.
bool vtkRayMarchReferenceRenderer::Prepare(bool needCamera)
{
  std::vector<double> isoValues;
  if (!this->CheckInput(needCamera) || !this->CollectIsoValues(isoValues) ||
    !this->PrepareGeometry())
  {
    return false;
  }
  this->PrepareVolume();
  this->PrepareClassification();
  this->PrepareMarching();
  this->PrepareIsoValues(isoValues);
  this->PrepareClippingPlanes();
  this->Internals->BuildSkipFlags();
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchReferenceRenderer::CheckInput(bool needCamera)
{
  vtkInternals& in = *this->Internals;
  vtkImageData* image = in.Input;
  if (!image)
  {
    vtkErrorMacro("no input: call SetInputData with a vtkImageData");
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (image->GetNumberOfPoints() < 1 || dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    vtkErrorMacro("the input image is empty");
    return false;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    if (image->GetCellData()->GetScalars())
    {
      vtkErrorMacro("cell scalars are not supported; use point scalars");
    }
    else
    {
      vtkErrorMacro("the input has no point scalars to render");
    }
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("the scalars have " << scalars->GetNumberOfComponents()
                                      << " components; only 1-component data is supported");
    return false;
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    vtkErrorMacro("the scalars have " << scalars->GetNumberOfTuples() << " tuples for "
                                      << image->GetNumberOfPoints() << " points");
    return false;
  }
  const bool iso = this->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  if (this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND && !iso)
  {
    vtkErrorMacro(
      "blend mode " << this->BlendMode << " is not supported (composite and isosurface are)");
    return false;
  }
  if (!in.Property && (this->Classification == TRANSFER_FUNCTION || iso))
  {
    vtkErrorMacro("no volume property: call SetProperty (needed for transfer functions and "
                  "isosurfaces)");
    return false;
  }
  if (needCamera && !in.Camera)
  {
    vtkErrorMacro("no camera: call SetCamera");
    return false;
  }
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1)
  {
    vtkErrorMacro("bad image size " << this->ImageSize[0] << " x " << this->ImageSize[1]);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// The property's iso values for ISOSURFACE_BLEND: sorted for VTK's model, the first as
// given for the lab's (its one threshold). Empty for composite.
bool vtkRayMarchReferenceRenderer::CollectIsoValues(std::vector<double>& isoValues)
{
  isoValues.clear();
  if (this->BlendMode != vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    return true;
  }
  vtkContourValues* values = this->Internals->Property->GetIsoSurfaceValues();
  const int count = values ? values->GetNumberOfContours() : 0;
  if (count == 0)
  {
    vtkErrorMacro("isosurface blend needs iso values: "
                  "vtkVolumeProperty::GetIsoSurfaceValues()->SetValue(0, value)");
    return false;
  }
  for (int i = 0; i < count; ++i)
  {
    isoValues.push_back(values->GetValue(i));
  }
  if (this->IsoSurfaceModel == LAB_ISOSURFACE)
  {
    isoValues.resize(1); // the lab's one threshold: the first value as given
  }
  else
  {
    std::sort(isoValues.begin(), isoValues.end());
  }
  return true;
}

//------------------------------------------------------------------------------
// Matrices: 0-based index -> model (origin, spacing, direction) -> world (volume matrix),
// the normal matrix, and the box in index space.
bool vtkRayMarchReferenceRenderer::PrepareGeometry()
{
  vtkInternals& in = *this->Internals;
  vtkImageData* image = in.Input;
  int extent[6];
  image->GetExtent(extent);
  Mat4 shift{};
  for (int a = 0; a < 4; ++a)
  {
    shift[5 * a] = 1.0;
  }
  for (int a = 0; a < 3; ++a)
  {
    shift[4 * a + 3] = extent[2 * a];
  }
  const Mat4 indexToMC = Multiply(FromVTK(image->GetIndexToPhysicalMatrix()), shift);
  Mat4 modelToWorld{};
  if (in.VolumeMatrix)
  {
    modelToWorld = FromVTK(in.VolumeMatrix);
  }
  else
  {
    for (int a = 0; a < 4; ++a)
    {
      modelToWorld[5 * a] = 1.0;
    }
  }
  in.IndexToWorld = Multiply(modelToWorld, indexToMC);
  if (!AllFinite(in.IndexToWorld) ||
    std::abs(vtkMatrix4x4::Determinant(in.IndexToWorld.data())) < 1e-300)
  {
    vtkErrorMacro("the image's spacing or direction, or the volume matrix, is degenerate");
    return false;
  }
  vtkMatrix4x4::Invert(in.IndexToWorld.data(), in.WorldToIndex.data());
  double linear[3][3], inverse[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      in.IndexToMC[3 * r + c] = indexToMC[4 * r + c];
      linear[r][c] = in.IndexToWorld[4 * r + c];
    }
  }
  vtkMath::Invert3x3(linear, inverse);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      in.NormalMatrix[3 * r + c] = inverse[c][r]; // transpose
    }
  }
  int dims[3];
  image->GetDimensions(dims);
  for (int a = 0; a < 3; ++a)
  {
    in.Lo[a] = dims[a] > 1 ? 0.0 : -0.5;
    in.Hi[a] = dims[a] > 1 ? dims[a] - 1.0 : 0.5;
  }
  return true;
}

//------------------------------------------------------------------------------
// The volume, copied again only when it changed.
void vtkRayMarchReferenceRenderer::PrepareVolume()
{
  vtkInternals& in = *this->Internals;
  vtkImageData* image = in.Input;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  int dims[3];
  image->GetDimensions(dims);
  const vtkMTimeType dataTime = std::max(image->GetMTime(), scalars->GetMTime());
  if (in.CopiedImage != image || in.CopiedArray != scalars || in.CopiedTime != dataTime ||
    in.N[0] != dims[0] || in.N[1] != dims[1] || in.N[2] != dims[2])
  {
    in.CopyVolume(image, scalars);
    in.CopiedImage = image;
    in.CopiedArray = scalars;
    in.CopiedTime = dataTime;
  }
}

//------------------------------------------------------------------------------
// Classification: the master classifier (each thread copies it), and the scalars where the
// functions have nodes (steps and kinks lie there).
void vtkRayMarchReferenceRenderer::PrepareClassification()
{
  vtkInternals& in = *this->Internals;
  vtkVolumeProperty* property = in.Property;
  Classifier& cls = in.Master;
  cls.Grayscale = this->Classification == GRAYSCALE;
  cls.Minimum = in.Range[0];
  cls.InverseWidth = in.Range[1] > in.Range[0] ? 1.0 / (in.Range[1] - in.Range[0]) : 0.0;
  cls.Opacity = nullptr;
  cls.Color = nullptr;
  cls.Gray = nullptr;
  in.SplitAtNodes = this->SplitAtTransferFunctionNodes != 0;
  in.Nodes.clear();
  if (cls.Grayscale)
  {
    return;
  }
  cls.Opacity = property->GetScalarOpacity(0);
  if (property->GetColorChannels(0) == 1)
  {
    cls.Gray = property->GetGrayTransferFunction(0);
  }
  else
  {
    cls.Color = property->GetRGBTransferFunction(0);
  }
  double node[6];
  for (int i = 0; i < cls.Opacity->GetSize(); ++i)
  {
    cls.Opacity->GetNodeValue(i, node);
    in.Nodes.push_back(node[0]);
  }
  if (cls.Color)
  {
    for (int i = 0; i < cls.Color->GetSize(); ++i)
    {
      cls.Color->GetNodeValue(i, node);
      in.Nodes.push_back(node[0]);
    }
  }
  else
  {
    for (int i = 0; i < cls.Gray->GetSize(); ++i)
    {
      cls.Gray->GetNodeValue(i, node);
      in.Nodes.push_back(node[0]);
    }
  }
  std::sort(in.Nodes.begin(), in.Nodes.end());
  in.Nodes.erase(std::unique(in.Nodes.begin(), in.Nodes.end()), in.Nodes.end());
}

//------------------------------------------------------------------------------
// How the rays march: interpolation, extinction, blend, lighting, the sample distances in
// model units (the voxel counts times the smallest spacing), bisections, termination.
void vtkRayMarchReferenceRenderer::PrepareMarching()
{
  vtkInternals& in = *this->Internals;
  vtkVolumeProperty* property = in.Property;
  const bool iso = this->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  in.Linear = !property || property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION;
  const double unit = property ? property->GetScalarOpacityUnitDistance(0) : 1.0;
  in.UnitDistance = unit > 0.0 ? unit : 1.0;
  in.Blend = this->BlendMode;
  in.IsoModel = this->IsoSurfaceModel;
  in.LinearExtinction = this->Extinction == LINEAR_EXTINCTION;
  in.Shade =
    property && property->GetShade(0) != 0 && !(iso && this->IsoSurfaceModel == LAB_ISOSURFACE);
  if (property)
  {
    in.Ambient = property->GetAmbient(0);
    in.Diffuse = property->GetDiffuse(0);
    in.Specular = property->GetSpecular(0);
    in.SpecularPower = property->GetSpecularPower(0);
  }
  for (int c = 0; c < 3; ++c)
  {
    in.LightDiffuse[c] = this->LightDiffuseColor[c];
    in.LightSpecular[c] = this->LightSpecularColor[c];
  }
  in.TwoSided = this->TwoSidedLighting != 0;
  in.GradientStep = this->GradientStep;
  in.Bisections = this->BisectionSteps;
  in.Cutoff = this->TerminationTransmittance;
  in.Skipping = this->EmptySpaceSkipping != 0;
  double minSpacing = VTK_DOUBLE_MAX;
  for (int a = 0; a < 3; ++a)
  {
    minSpacing = std::min(minSpacing, std::abs(in.Input->GetSpacing()[a]));
  }
  in.SampleDistance = this->SampleDistanceInVoxels * minSpacing;
  in.LinearScalarSampleDistance = this->LinearScalarStepInVoxels * minSpacing;
}

//------------------------------------------------------------------------------
// Iso values as normalized densities (as the mapper: a constant volume divides by 1), and
// the colour and opacity the functions give at each.
void vtkRayMarchReferenceRenderer::PrepareIsoValues(const std::vector<double>& isoValues)
{
  vtkInternals& in = *this->Internals;
  Classifier& cls = in.Master;
  in.IsoDensity.clear();
  in.IsoRGBA.clear();
  const double isoWidth = in.Range[1] > in.Range[0] ? in.Range[1] - in.Range[0] : 1.0;
  for (double v : isoValues)
  {
    in.IsoDensity.push_back((v - in.Range[0]) / isoWidth);
    std::array<double, 4> rgba{};
    if (cls.Grayscale)
    {
      const double d = Clamp01((v - in.Range[0]) * cls.InverseWidth);
      rgba = { d, d, d, d };
    }
    else
    {
      cls.GetColor(v, rgba.data());
      rgba[3] = Clamp01(cls.Opacity->GetValue(v));
    }
    in.IsoRGBA.push_back(rgba);
  }
}

//------------------------------------------------------------------------------
// Clipping planes, world -> index: keep n.(A q + b - o) >= 0, i.e. (A^T n).q + n.(b - o).
void vtkRayMarchReferenceRenderer::PrepareClippingPlanes()
{
  vtkInternals& in = *this->Internals;
  in.PlanesIndex.clear();
  if (!in.Planes)
  {
    return;
  }
  const Mat4& A = in.IndexToWorld;
  for (int i = 0; i < in.Planes->GetNumberOfItems(); ++i)
  {
    vtkPlane* plane = in.Planes->GetItem(i);
    if (!plane)
    {
      continue;
    }
    double n[3], o[3];
    plane->GetNormal(n);
    plane->GetOrigin(o);
    std::array<double, 4> p{};
    for (int c = 0; c < 3; ++c)
    {
      p[c] = n[0] * A[c] + n[1] * A[4 + c] + n[2] * A[8 + c];
    }
    p[3] = n[0] * (A[3] - o[0]) + n[1] * (A[7] - o[1]) + n[2] * (A[11] - o[2]);
    in.PlanesIndex.push_back(p);
  }
}

//------------------------------------------------------------------------------
bool vtkRayMarchReferenceRenderer::Render()
{
  if (!this->Prepare(true))
  {
    return false;
  }
  vtkInternals& in = *this->Internals;
  const int width = this->ImageSize[0], height = this->ImageSize[1];
  const double aspect = this->Aspect > 0.0 ? this->Aspect : static_cast<double>(width) / height;
  Mat4 worldToNDC = FromVTK(in.Camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  Mat4 ndcToWorld{};
  vtkMatrix4x4::Invert(worldToNDC.data(), ndcToWorld.data());
  if (!AllFinite(ndcToWorld))
  {
    vtkErrorMacro("the camera's projection cannot be inverted");
    return false;
  }
  double eye[3];
  in.Camera->GetPosition(eye);

  in.Width = width;
  in.Height = height;
  in.RGBA.assign(4 * static_cast<size_t>(width) * height, 0.0f);
  in.RGBAImage = nullptr;
  in.RGBImage = nullptr;
  in.Lengths.assign(static_cast<size_t>(width) * height, 0.0);

  vtkSMPThreadLocal<std::shared_ptr<Classifier>> classifiers;
  vtkSMPThreadLocal<double> samples(0.0);
  vtkSMPTools::For(0,
    height,
    1,
    [&](vtkIdType rowBegin, vtkIdType rowEnd)
    {
      std::shared_ptr<Classifier>& cls = classifiers.Local();
      if (!cls)
      {
        cls = std::make_shared<Classifier>();
        cls->CopyFrom(in.Master);
      }
      double& count = samples.Local();
      RayResult ray;
      for (vtkIdType j = rowBegin; j < rowEnd; ++j)
      {
        const double y = 2.0 * (j + 0.5) / height - 1.0;
        for (int i = 0; i < width; ++i)
        {
          const double x = 2.0 * (i + 0.5) / width - 1.0;
          const double nearNDC[3] = { x, y, -1.0 }, farNDC[3] = { x, y, 1.0 };
          const Vec3 p0 = TransformPoint(ndcToWorld, nearNDC);
          const Vec3 p1 = TransformPoint(ndcToWorld, farNDC);
          in.Trace(p0.data(), p1.data(), eye, *cls, ray);
          const size_t pixel = static_cast<size_t>(j) * width + i;
          for (int c = 0; c < 4; ++c)
          {
            in.RGBA[4 * pixel + c] = static_cast<float>(ray.RGBA[c]);
          }
          in.Lengths[pixel] = ray.Length;
          count += ray.Samples;
        }
      }
    });
  in.SampleCount = 0.0;
  for (double c : samples)
  {
    in.SampleCount += c;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchReferenceRenderer::TraceRay(const double p0[3],
  const double p1[3],
  double rgba[4],
  double hit[3],
  double* lengthMC)
{
  if (!this->Prepare(false))
  {
    return false;
  }
  vtkInternals& in = *this->Internals;
  double eye[3] = { p0[0], p0[1], p0[2] };
  if (in.Camera)
  {
    in.Camera->GetPosition(eye);
  }
  Classifier cls;
  cls.CopyFrom(in.Master);
  RayResult ray;
  in.Trace(p0, p1, eye, cls, ray);
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = ray.RGBA[c];
  }
  if (hit)
  {
    if (ray.Hit)
    {
      const double q[3] = { ray.HitIndex[0], ray.HitIndex[1], ray.HitIndex[2] };
      const Vec3 w = TransformPoint(in.IndexToWorld, q);
      hit[0] = w[0];
      hit[1] = w[1];
      hit[2] = w[2];
    }
    else
    {
      hit[0] = hit[1] = hit[2] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  if (lengthMC)
  {
    *lengthMC = ray.Length;
  }
  return true;
}

//------------------------------------------------------------------------------
vtkImageData* vtkRayMarchReferenceRenderer::GetRGBAImage()
{
  vtkInternals& in = *this->Internals;
  if (in.RGBAImage)
  {
    return in.RGBAImage;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  in.RGBAImage = image;
  if (in.RGBA.empty())
  {
    return image;
  }
  image->SetDimensions(in.Width, in.Height, 1);
  vtkNew<vtkFloatArray> array;
  array->SetName("RGBA");
  array->SetNumberOfComponents(4);
  array->SetNumberOfTuples(static_cast<vtkIdType>(in.Width) * in.Height);
  std::copy(in.RGBA.begin(), in.RGBA.end(), array->GetPointer(0));
  image->GetPointData()->SetScalars(array);
  return image;
}

//------------------------------------------------------------------------------
vtkImageData* vtkRayMarchReferenceRenderer::GetRGBImage()
{
  vtkInternals& in = *this->Internals;
  if (in.RGBImage)
  {
    return in.RGBImage;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  in.RGBImage = image;
  if (in.RGBA.empty())
  {
    return image;
  }
  image->SetDimensions(in.Width, in.Height, 1);
  vtkNew<vtkUnsignedCharArray> array;
  array->SetName("RGB");
  array->SetNumberOfComponents(3);
  const vtkIdType pixels = static_cast<vtkIdType>(in.Width) * in.Height;
  array->SetNumberOfTuples(pixels);
  unsigned char* out = array->GetPointer(0);
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    const double alpha = in.RGBA[4 * p + 3];
    for (int c = 0; c < 3; ++c)
    {
      // Premultiplied colour over the background, rounded to the nearest 8-bit level.
      const double v = Clamp01(in.RGBA[4 * p + c] + (1.0 - alpha) * this->Background[c]);
      out[3 * p + c] = static_cast<unsigned char>(std::floor(v * 255.0 + 0.5));
    }
  }
  image->GetPointData()->SetScalars(array);
  return image;
}

//------------------------------------------------------------------------------
void vtkRayMarchReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Internals->Input.Get() << "\n";
  os << indent << "Property: " << this->Internals->Property.Get() << "\n";
  os << indent << "Camera: " << this->Internals->Camera.Get() << "\n";
  os << indent << "VolumeMatrix: " << this->Internals->VolumeMatrix.Get() << "\n";
  os << indent << "ClippingPlanes: " << this->Internals->Planes.Get() << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Aspect: " << this->Aspect << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "Classification: " << this->Classification << "\n";
  os << indent << "IsoSurfaceModel: " << this->IsoSurfaceModel << "\n";
  os << indent << "Extinction: " << this->Extinction << "\n";
  os << indent << "SampleDistanceInVoxels: " << this->SampleDistanceInVoxels << "\n";
  os << indent << "LinearScalarStepInVoxels: " << this->LinearScalarStepInVoxels << "\n";
  os << indent << "GradientStep: " << this->GradientStep << " voxels\n";
  os << indent << "BisectionSteps: " << this->BisectionSteps << "\n";
  os << indent << "TerminationTransmittance: " << this->TerminationTransmittance << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "SplitAtTransferFunctionNodes: " << this->SplitAtTransferFunctionNodes << "\n";
  os << indent << "LightDiffuseColor: " << this->LightDiffuseColor[0] << " "
     << this->LightDiffuseColor[1] << " " << this->LightDiffuseColor[2] << "\n";
  os << indent << "LightSpecularColor: " << this->LightSpecularColor[0] << " "
     << this->LightSpecularColor[1] << " " << this->LightSpecularColor[2] << "\n";
  os << indent << "TwoSidedLighting: " << this->TwoSidedLighting << "\n";
  os << indent << "Background: " << this->Background[0] << " " << this->Background[1] << " "
     << this->Background[2] << "\n";
}
