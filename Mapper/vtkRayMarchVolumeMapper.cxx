#include "vtkRayMarchVolumeMapper.h"

#include "vtkRayMarchFeatureSet.h"
#include "vtkRayMarchNoiseTexture.h"
#include "vtkRayMarchOccupancyGrid.h"
#include "vtkRayMarchPreIntegrationTable.h"
#include "vtkRayMarchRaySetup.h"
#include "vtkRayMarchShaderComposer.h"
#include "vtkRayMarchTransferFunctionTable.h"
#include "vtkRayMarchVolumeTexture.h"

#include "vtkAutoInit.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPlaneCollection.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

// The mapper draws with OpenGL: make sure the OpenGL render window factory is registered
// for programs that link this module but forget vtk_module_autoinit.
VTK_MODULE_INIT(vtkRenderingOpenGL2);

vtkStandardNewMacro(vtkRayMarchVolumeMapper);

//------------------------------------------------------------------------------
class vtkRayMarchVolumeMapper::vtkInternals
{
public:
  vtkRayMarchVolumeTexture Volume;
  vtkRayMarchTransferFunctionTable Table;
  vtkRayMarchNoiseTexture Noise;
  vtkRayMarchOccupancyGrid Occupancy;
  vtkRayMarchPreIntegrationTable PreIntegration;
  int OccupancyVolumeUpload = -1; // the volume upload the block ranges belong to
  vtkSmartPointer<vtkDataArray> LookupTable;
  vtkSmartPointer<vtkImageData> JitterNoiseImage;
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> Quad;
  vtkSmartPointer<vtkOpenGLBufferObject> QuadBuffer;
  vtkShaderProgram* QuadProgram = nullptr; // the program the quad's attributes are bound to
  vtkShaderProgram* LastProgram = nullptr;
  vtkOpenGLRenderWindow* Window = nullptr; // the window all of the above live in
  std::string FragmentShader;
  std::string VertexShader;
  vtkRayMarchFeatureSet Features;
  bool HaveShader = false;
  // The (cap, step) pair the truncation warning was last given for.
  std::array<double, 2> WarnedTruncation{ { -1.0, -1.0 } };
  // The step the "longer than every ray" warning was last given for.
  double WarnedLongStep = -1.0;
  double WarnedIsoValue = std::numeric_limits<double>::quiet_NaN();

  void Release(vtkWindow* window)
  {
    this->Volume.ReleaseGraphicsResources(window);
    this->Table.ReleaseGraphicsResources(window);
    this->Noise.ReleaseGraphicsResources(window);
    this->Occupancy.ReleaseGraphicsResources(window);
    this->PreIntegration.ReleaseGraphicsResources(window);
    if (this->Depth)
    {
      this->Depth->ReleaseGraphicsResources(window);
    }
    if (this->Quad)
    {
      this->Quad->ReleaseGraphicsResources();
    }
    if (this->QuadBuffer)
    {
      this->QuadBuffer->ReleaseGraphicsResources();
    }
    this->Depth = nullptr;
    this->Quad = nullptr;
    this->QuadBuffer = nullptr;
    this->QuadProgram = nullptr;
    this->LastProgram = nullptr;
    this->Window = nullptr;
  }
};

namespace
{
// Row-major double -> column-major float, as glUniformMatrix*fv(..., GL_FALSE, ...) expects.
template<int N>
std::array<float, N * N> ColumnMajor(const double* rowMajor)
{
  std::array<float, N * N> out{};
  for (int r = 0; r < N; ++r)
  {
    for (int c = 0; c < N; ++c)
    {
      out[c * N + r] = static_cast<float>(rowMajor[r * N + c]);
    }
  }
  return out;
}
}

// Whether anything else in the renderer may have drawn opaque geometry before the volume:
// only then is the depth buffer copied and read.
bool SceneHasOtherProps(vtkRenderer* ren, vtkVolume* vol)
{
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop != vol && prop->GetVisibility() && !vtkVolume::SafeDownCast(prop))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
vtkRayMarchVolumeMapper::vtkRayMarchVolumeMapper()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkRayMarchVolumeMapper::~vtkRayMarchVolumeMapper() = default;

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetLookupTable(vtkDataArray* rgba)
{
  if (this->Internals->LookupTable != rgba)
  {
    this->Internals->LookupTable = rgba;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkDataArray* vtkRayMarchVolumeMapper::GetLookupTable() const
{
  return this->Internals->LookupTable;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetJitterNoiseImage(vtkImageData* image)
{
  if (this->Internals->JitterNoiseImage != image)
  {
    this->Internals->JitterNoiseImage = image;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkRayMarchVolumeMapper::GetJitterNoiseImage() const
{
  return this->Internals->JitterNoiseImage;
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeMapper::GetEmptyBlockShare() const
{
  return this->EmptySpaceSkipping ? this->Internals->Occupancy.GetEmptyShare() : 0.0;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::GetVolumeUploadCount() const
{
  return this->Internals->Volume.GetUploadCount();
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::GetTableBuildCount() const
{
  return this->Internals->Table.GetBuildCount();
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkRayMarchVolumeMapper::GetLastShaderProgram() const
{
  return this->Internals->LastProgram;
}

//------------------------------------------------------------------------------
const char* vtkRayMarchVolumeMapper::GetLastFragmentShaderSource() const
{
  return this->Internals->FragmentShader.c_str();
}

//------------------------------------------------------------------------------
double* vtkRayMarchVolumeMapper::GetBounds()
{
  this->Superclass::GetBounds();
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image || image->GetNumberOfPoints() == 0)
  {
    return this->Bounds;
  }
  // The box the rays march: the points' box, and one voxel wide across an axis of one
  // point (vtkRayMarchRaySetup), so that VTK's automatic clipping range holds it.
  int extent[6];
  image->GetExtent(extent);
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    const bool single = extent[2 * a] == extent[2 * a + 1];
    lo[a] = extent[2 * a] - (single ? 0.5 : 0.0);
    hi[a] = extent[2 * a + 1] + (single ? 0.5 : 0.0);
  }
  vtkMath::UninitializeBounds(this->Bounds);
  for (int corner = 0; corner < 8; ++corner)
  {
    const double index[3] = {
      (corner & 1) ? hi[0] : lo[0], (corner & 2) ? hi[1] : lo[1], (corner & 4) ? hi[2] : lo[2]
    };
    double x[3];
    image->TransformContinuousIndexToPhysicalPoint(index, x);
    for (int a = 0; a < 3; ++a)
    {
      if (corner == 0 || x[a] < this->Bounds[2 * a])
      {
        this->Bounds[2 * a] = x[a];
      }
      if (corner == 0 || x[a] > this->Bounds[2 * a + 1])
      {
        this->Bounds[2 * a + 1] = x[a];
      }
    }
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Release(window);
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;

  // What to draw: a vtkImageData with one component of point scalars.
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image)
  {
    vtkErrorMacro("no input: set a vtkImageData with SetInputData or SetInputConnection");
    return;
  }
  if (image->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("the input image is empty");
    return;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    image, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkErrorMacro("the input has no scalars to render");
    return;
  }
  if (cellFlag)
  {
    vtkErrorMacro("cell scalars are not supported; use point scalars");
    return;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("the scalars have " << scalars->GetNumberOfComponents()
                                      << " components; this mapper renders 1-component data");
    return;
  }
  if (this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND &&
    this->BlendMode != vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    vtkErrorMacro(
      "blend mode " << this->BlendMode << " is not supported (composite and isosurface are)");
    return;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("no OpenGL render window: this mapper needs an OpenGL 3.2 context");
    return;
  }
  if (in.Window && in.Window != window)
  {
    in.Release(in.Window);
  }
  in.Window = window;
  vtkOpenGLClearErrorMacro();

  // The 3D texture, uploaded only when the input changed.
  std::string error;
  if (!in.Volume.Update(window, image, scalars, error))
  {
    vtkErrorMacro("cannot render this volume: " << error);
    return;
  }
  const bool linear = property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION;
  in.Volume.SetLinearInterpolation(linear);

  // Rays: matrices, the data's box and the clipping planes, in texture coordinates.
  vtkRayMarchRaySetup rays;
  if (!rays.Compute(image,
        vol->GetMatrix(),
        ren->GetActiveCamera(),
        ren->GetTiledAspectRatio(),
        this->ClippingPlanes))
  {
    vtkErrorMacro("the input image has no points");
    return;
  }
  const int planeCount = static_cast<int>(rays.ClippingPlanesTC.size());
  if (planeCount > 8)
  {
    vtkErrorMacro("at most 8 clipping planes are supported, " << planeCount << " are set");
    return;
  }

  // The shader variant for this scene.
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  vtkRayMarchFeatureSet features;
  features.TransferFunction = this->Classification != GRAYSCALE;
  features.OpacityCorrected = this->Compositing == OPACITY_CORRECTED;
  features.Jitter = this->UseJittering != 0;
  features.OpaqueDepth = SceneHasOtherProps(ren, vol);
  if (this->ClipMode == CLIP_WEDGE && planeCount > 0)
  {
    if (planeCount < 2)
    {
      vtkErrorMacro("the wedge clip needs two clipping planes, " << planeCount << " is set");
      return;
    }
    features.Wedge = true;
  }
  else
  {
    features.ClippingPlanes = planeCount;
    features.VTKClipping = planeCount > 0 && this->VTKCompatibleClipping;
  }
  std::vector<double> isoValues;
  if (this->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    vtkContourValues* values = property->GetIsoSurfaceValues();
    const int count = values ? values->GetNumberOfContours() : 0;
    if (count == 0)
    {
      vtkErrorMacro("isosurface blend needs iso values: vtkVolumeProperty::GetIsoSurfaceValues()"
                    "->SetValue(0, value)");
      return;
    }
    for (int i = 0; i < count; ++i)
    {
      isoValues.push_back(values->GetValue(i));
    }
    std::sort(isoValues.begin(), isoValues.end());
    const double* range = in.Volume.GetScalarRange();
    for (double v : isoValues)
    {
      // VTK's model needs the density to pass the value (strictly); the lab's to reach it.
      const bool lab = this->IsoSurfaceModel == LAB_ISOSURFACE;
      const bool unreachable = lab ? v > range[1] : (v <= range[0] || v >= range[1]);
      if (unreachable && in.WarnedIsoValue != v)
      {
        vtkWarningMacro("iso value "
          << v << " is at or beyond the end of the data's range [" << range[0] << ", " << range[1]
          << "]: no density " << (lab ? "reaches" : "passes") << " it, so it may draw nothing");
        in.WarnedIsoValue = v;
      }
    }
    if (this->IsoSurfaceModel == LAB_ISOSURFACE)
    {
      features.Blend = Blend::IsoSurfaceLab;
      features.Shading = true;
      isoValues.resize(1); // the lab's one threshold: the first iso value
      isoValues[0] = values->GetValue(0);
    }
    else
    {
      features.Blend = Blend::IsoSurfaceVTK;
      features.Shading = property->GetShade(0) != 0;
      features.OpacityCorrected = true; // crossings composite with "over", no step opacity
    }
    features.IsoValues = static_cast<int>(isoValues.size());
    features.RefinementSteps = this->IsoSurfaceRefinementSteps;
    if (this->RenderIsoSurfaceDepth)
    {
      features.IsoSurfaceDepth = true;
      features.OpaqueDepth = true; // rays without a hit write back the depth that was there
    }
  }
  else
  {
    features.Shading = property->GetShade(0) != 0;
    features.PreIntegrated = this->PreIntegration && !features.Shading && features.OpacityCorrected;
    features.EmptySpaceSkipping = this->EmptySpaceSkipping && !features.PreIntegrated;
  }
  if (!in.HaveShader || features != in.Features)
  {
    in.Features = features;
    in.VertexShader = vtkRayMarchShaderComposer::VertexShader();
    in.FragmentShader = vtkRayMarchShaderComposer::FragmentShader(features);
    in.HaveShader = true;
  }
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    in.VertexShader.c_str(), in.FragmentShader.c_str(), "");
  if (!program)
  {
    vtkErrorMacro("the ray-marching shader did not compile or link (see the messages above)");
    return;
  }
  in.LastProgram = program;

  // Opacity of one step: r = SampleDistance / ScalarOpacityUnitDistance. VTK's isosurface
  // crossings use the table's opacity as it is.
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  const double opacityExponent = this->SampleDistance / (unitDistance > 0.0 ? unitDistance : 1.0);
  const double tableExponent =
    (features.OpacityCorrected && features.Blend != Blend::IsoSurfaceVTK) ? opacityExponent : 0.0;
  if (this->Classification == LOOKUP_TABLE)
  {
    if (!in.LookupTable ||
      !in.Table.UpdateRaw(window,
        in.LookupTable,
        tableExponent,
        this->LookupTableInterpolation == VTK_LINEAR_INTERPOLATION))
    {
      vtkErrorMacro("LOOKUP_TABLE classification needs SetLookupTable() with an array of N >= 1 "
                    "tuples of 4 components (r, g, b, alpha)");
      return;
    }
  }
  else if (features.TransferFunction)
  {
    in.Table.Update(window, property, in.Volume.GetScalarRange(), tableExponent);
  }
  if (features.PreIntegrated)
  {
    // The 1D classification (colour, opacity per unit distance) at densities i / 1023.
    in.PreIntegration.Update(
      window, this->RawClassification(property, in.Volume.GetScalarRange()), opacityExponent);
  }
  if (features.EmptySpaceSkipping)
  {
    // Block ranges once per volume; occupancy whenever the classification changes.
    if (in.OccupancyVolumeUpload != in.Volume.GetUploadCount())
    {
      int dims[3];
      image->GetDimensions(dims);
      in.Occupancy.SetVolume(scalars, dims, in.Volume.GetScalarRange());
      in.OccupancyVolumeUpload = in.Volume.GetUploadCount();
    }
    const bool grayscale = !features.TransferFunction;
    const long version = grayscale ? -2 : 2L * in.Table.GetBuildCount() + in.Table.GetLinear();
    in.Occupancy.Update(
      window, grayscale ? nullptr : &in.Table.GetData(), in.Table.GetLinear(), version);
  }
  if (features.Jitter && !in.Noise.Update(window, this->JitterNoise, in.JitterNoiseImage, error))
  {
    vtkErrorMacro("cannot jitter: " << error);
    return;
  }

  // A step longer than every ray through the box: no ray takes a sample (the first lies one
  // whole step in); pre-integration takes each ray as one segment between its two ends. Say
  // so rather than draw nothing (or next to nothing) without a word.
  if (this->SampleDistance >= rays.BoxDiagonalMC && in.WarnedLongStep != this->SampleDistance)
  {
    vtkWarningMacro("SampleDistance "
      << this->SampleDistance << " is not shorter than the longest ray through the volume ("
      << rays.BoxDiagonalMC << "): "
      << (features.PreIntegrated ? "each ray is one pre-integrated segment, from where it enters "
                                   "to where it leaves"
                                 : "no ray takes a sample"));
    in.WarnedLongStep = this->SampleDistance;
  }

  // The sample cap: as many samples as the longest ray needs, or the user's cap.
  const double needed = std::ceil(rays.BoxDiagonalMC / this->SampleDistance) + 1.0;
  double cap = this->MaximumNumberOfSamples > 0 ? this->MaximumNumberOfSamples : needed;
  cap = std::min(cap, static_cast<double>(HardSampleLimit));
  if (cap < needed &&
    (in.WarnedTruncation[0] != cap || in.WarnedTruncation[1] != this->SampleDistance))
  {
    const bool capped = this->MaximumNumberOfSamples == 0 || cap < this->MaximumNumberOfSamples;
    vtkWarningMacro("rays are cut at " << static_cast<long long>(cap)
                                       << " samples but the longest needs "
                                       << static_cast<long long>(needed) << "; "
                                       << (capped ? "that is the most a ray may take "
                                                    "(HardSampleLimit): use a larger SampleDistance"
                                                  : "set MaximumNumberOfSamples to 0 (or more) to "
                                                    "march every ray to its end"));
    in.WarnedTruncation = { { cap, this->SampleDistance } };
  }

  // The viewport and the depth of the opaque geometry drawn so far.
  int width, height, originX, originY;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  if (width < 1 || height < 1)
  {
    return;
  }
  if (features.OpaqueDepth)
  {
    if (!in.Depth)
    {
      in.Depth = vtkSmartPointer<vtkTextureObject>::New();
    }
    in.Depth->SetContext(window);
    if (in.Depth->GetHandle() == 0 || static_cast<int>(in.Depth->GetWidth()) != width ||
      static_cast<int>(in.Depth->GetHeight()) != height)
    {
      in.Depth->SetWrapS(vtkTextureObject::ClampToEdge);
      in.Depth->SetWrapT(vtkTextureObject::ClampToEdge);
      in.Depth->SetMinificationFilter(vtkTextureObject::Nearest);
      in.Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
      in.Depth->AllocateDepth(width, height, vtkTextureObject::Float32);
    }
    in.Depth->CopyFromFrameBuffer(originX, originY, 0, 0, width, height);
  }

  // Uniforms.
  const auto ndcToTC = ColumnMajor<4>(rays.NDCToTC.data());
  const auto tcToMC = ColumnMajor<3>(rays.TCToMC.data());
  program->SetUniformMatrix4x4("in_ndcToTC", const_cast<float*>(ndcToTC.data()));
  program->SetUniformMatrix3x3("in_tcToMC", const_cast<float*>(tcToMC.data()));
  if (features.OpaqueDepth)
  {
    const float viewport[4] = { static_cast<float>(originX),
      static_cast<float>(originY),
      static_cast<float>(width),
      static_cast<float>(height) };
    program->SetUniform4f("in_viewport", viewport);
  }
  program->SetUniform3f("in_boxMinTC", rays.BoxMinTC.data());
  program->SetUniform3f("in_boxMaxTC", rays.BoxMaxTC.data());
  program->SetUniformf("in_sampleDistance", static_cast<float>(this->SampleDistance));
  program->SetUniformi("in_maximumNumberOfSamples", static_cast<int>(cap));
  program->SetUniformf("in_opacityThreshold", 1.0f - 1.0f / 255.0f);
  program->SetUniformf("in_nearCapNDC", static_cast<float>(rays.NearCapNDC));
  // density = (texel - texel of the minimum) * scale: the subtraction of two nearby floats
  // is exact (Sterbenz), so the density keeps float precision near 1 too, where
  // texel * scale + bias would cancel (1e-6 off for 16-bit data).
  const double densityScale = in.Volume.GetDensityScale();
  const float offsetScale[2] = {
    static_cast<float>(densityScale != 0.0 ? -in.Volume.GetDensityBias() / densityScale : 0.0),
    static_cast<float>(densityScale)
  };
  program->SetUniform2f("in_densityOffsetScale", offsetScale);
  if (!features.TransferFunction && features.OpacityCorrected && !features.PreIntegrated)
  {
    program->SetUniformf("in_opacityExponent", static_cast<float>(opacityExponent));
  }
  if (!features.OpacityCorrected)
  {
    program->SetUniformf("in_stepLength", static_cast<float>(opacityExponent));
  }
  if (planeCount > 0)
  {
    std::vector<float> planes;
    for (const auto& p : rays.ClippingPlanesTC)
    {
      planes.insert(planes.end(), p.begin(), p.end());
    }
    if (features.VTKClipping)
    {
      std::vector<float> origins, normals;
      for (size_t p = 0; p < rays.ClippingPlanesWorld.size(); p += 2)
      {
        const auto& o = rays.ClippingPlanesWorld[p];
        const auto& n = rays.ClippingPlanesWorld[p + 1];
        origins.insert(origins.end(), o.begin(), o.end());
        normals.insert(normals.end(), n.begin(), n.end());
      }
      program->SetUniform4fv("in_clipOriginsWC", planeCount, origins.data());
      program->SetUniform4fv("in_clipNormalsWC", planeCount, normals.data());
      const auto toWorld = ColumnMajor<4>(rays.VTKClipTCToWorld.data());
      const auto toTC = ColumnMajor<4>(rays.VTKClipWorldToTC.data());
      const auto linear = ColumnMajor<3>(rays.TCToWorldLinear.data());
      program->SetUniformMatrix4x4("in_vtkClipTCToWC", const_cast<float*>(toWorld.data()));
      program->SetUniformMatrix4x4("in_vtkClipWCToTC", const_cast<float*>(toTC.data()));
      program->SetUniformMatrix3x3("in_tcToWCLinear", const_cast<float*>(linear.data()));
    }
    else
    {
      program->SetUniform4fv(features.Wedge ? "in_wedgePlanesTC" : "in_clippingPlanesTC",
        features.Wedge ? 2 : planeCount,
        planes.data());
    }
  }
  if (!isoValues.empty())
  {
    // Iso values as normalized densities, padded so every density has a bracket.
    std::vector<float> normalized{ -1e20f };
    for (double v : isoValues)
    {
      normalized.push_back(static_cast<float>(
        vtkRayMarchVolumeTexture::NormalizedDensity(v, in.Volume.GetScalarRange())));
    }
    normalized.push_back(1e20f);
    program->SetUniform1fv("in_isoValues", static_cast<int>(normalized.size()), normalized.data());
  }
  if (features.Shading)
  {
    this->SetShadingUniforms(program, ren, property, image, rays);
  }
  if (features.IsoSurfaceDepth)
  {
    double inverse[16];
    vtkMatrix4x4::Invert(rays.NDCToTC.data(), inverse);
    const auto columns = ColumnMajor<4>(inverse);
    program->SetUniformMatrix4x4("in_tcToNDC", const_cast<float*>(columns.data()));
  }

  // Textures.
  in.Volume.GetTexture()->Activate();
  program->SetUniformi("in_volume", in.Volume.GetTexture()->GetTextureUnit());
  if (features.TransferFunction && !features.PreIntegrated)
  {
    in.Table.GetTexture()->Activate();
    program->SetUniformi("in_transferFunction", in.Table.GetTexture()->GetTextureUnit());
  }
  if (features.Jitter)
  {
    in.Noise.GetTexture()->Activate();
    program->SetUniformi("in_noiseTexture", in.Noise.GetTexture()->GetTextureUnit());
    const float noiseSize[2] = { static_cast<float>(in.Noise.GetWidth()),
      static_cast<float>(in.Noise.GetHeight()) };
    program->SetUniform2f("in_noiseSize", noiseSize);
    program->SetUniformf("in_jitterRotation", static_cast<float>(this->JitterRotation));
  }
  if (features.PreIntegrated)
  {
    in.PreIntegration.GetTexture()->Activate();
    program->SetUniformi("in_preIntegrated", in.PreIntegration.GetTexture()->GetTextureUnit());
    in.PreIntegration.GetTransmittanceTexture()->Activate();
    program->SetUniformi("in_preIntegratedTransmittance",
      in.PreIntegration.GetTransmittanceTexture()->GetTextureUnit());
    program->SetUniformf("in_preIntegratedSize", static_cast<float>(in.PreIntegration.GetSize()));
  }
  if (features.EmptySpaceSkipping)
  {
    in.Occupancy.GetTexture()->Activate();
    program->SetUniformi("in_occupancy", in.Occupancy.GetTexture()->GetTextureUnit());
    int dims[3];
    image->GetDimensions(dims);
    const float size[3] = {
      static_cast<float>(dims[0]), static_cast<float>(dims[1]), static_cast<float>(dims[2])
    };
    program->SetUniform3f("in_volumeSize", size);
    program->SetUniformf("in_blockSize", static_cast<float>(vtkRayMarchOccupancyGrid::BlockSize));
  }
  if (features.OpaqueDepth)
  {
    in.Depth->Activate();
    program->SetUniformi("in_opaqueDepth", in.Depth->GetTextureUnit());
  }

  // The quad over the box's projection, slightly enlarged so no edge pixel is missed.
  if (!in.Quad)
  {
    in.Quad = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    in.QuadBuffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    in.QuadBuffer->SetType(vtkOpenGLBufferObject::ArrayBuffer);
  }
  const double marginX = 2.0 / width, marginY = 2.0 / height;
  const float x0 = static_cast<float>(std::max(-1.0, rays.ScreenRectNDC[0] - marginX));
  const float y0 = static_cast<float>(std::max(-1.0, rays.ScreenRectNDC[1] - marginY));
  const float x1 = static_cast<float>(std::min(1.0, rays.ScreenRectNDC[2] + marginX));
  const float y1 = static_cast<float>(std::min(1.0, rays.ScreenRectNDC[3] + marginY));
  const std::array<float, 12> quad{ { x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1 } };
  in.Quad->Bind();
  in.QuadBuffer->Upload(quad.data(), quad.size(), vtkOpenGLBufferObject::ArrayBuffer);
  if (in.QuadProgram != program)
  {
    in.Quad->ReleaseGraphicsResources();
    in.Quad->Bind();
    in.Quad->AddAttributeArray(
      program, in.QuadBuffer, "vertexNDC", 0, 2 * sizeof(float), VTK_FLOAT, 2, false);
    in.QuadProgram = program;
  }

  // Draw: premultiplied colour over what is in the frame, no depth test or depth write.
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (features.IsoSurfaceDepth)
  {
    // Depth writes need the depth test on; ALWAYS lets the shader's gl_FragDepth through.
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_ALWAYS);
    state->vtkglDepthMask(GL_TRUE);
  }
  else
  {
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_FALSE);
  }
  glDrawArrays(GL_TRIANGLES, 0, 6);
  in.Quad->Release();

  in.Volume.GetTexture()->Deactivate();
  if (features.TransferFunction && !features.PreIntegrated)
  {
    in.Table.GetTexture()->Deactivate();
  }
  if (features.Jitter)
  {
    in.Noise.GetTexture()->Deactivate();
  }
  if (features.EmptySpaceSkipping)
  {
    in.Occupancy.GetTexture()->Deactivate();
  }
  if (features.PreIntegrated)
  {
    in.PreIntegration.GetTexture()->Deactivate();
    in.PreIntegration.GetTransmittanceTexture()->Deactivate();
  }
  if (features.OpaqueDepth)
  {
    in.Depth->Deactivate();
  }
  vtkOpenGLCheckErrorMacro("failed after rendering the volume");
}

//------------------------------------------------------------------------------
std::vector<float> vtkRayMarchVolumeMapper::RawClassification(vtkVolumeProperty* property,
  const double range[2]) const
{
  const int width = 1024;
  std::vector<float> rgba(4 * width);
  if (this->Classification == TRANSFER_FUNCTION)
  {
    vtkRayMarchTransferFunctionTable::Bake(property, range, width, 0.0, rgba);
    return rgba;
  }
  std::vector<float> table;
  vtkDataArray* lookup = this->Internals->LookupTable;
  const bool lut = this->Classification == LOOKUP_TABLE &&
    vtkRayMarchTransferFunctionTable::BakeRaw(lookup, 0.0, table);
  const int n = lut ? static_cast<int>(table.size() / 4) : 0;
  const bool linear = this->LookupTableInterpolation == VTK_LINEAR_INTERPOLATION;
  for (int i = 0; i < width; ++i)
  {
    const double d = static_cast<double>(i) / (width - 1);
    for (int c = 0; c < 4; ++c)
    {
      if (!lut) // grayscale: (d, d, d, d)
      {
        rgba[4 * i + c] = static_cast<float>(d);
        continue;
      }
      // The raw table as the shader reads it: texel centres at (j + 0.5) / n.
      const double x = d * n - 0.5;
      if (linear)
      {
        const int j = std::min(std::max(static_cast<int>(std::floor(x)), 0), n - 1);
        const int k = std::min(j + 1, n - 1);
        const double f = std::min(std::max(x - std::floor(x), 0.0), 1.0);
        rgba[4 * i + c] =
          static_cast<float>(x < 0 ? table[c] : (1 - f) * table[4 * j + c] + f * table[4 * k + c]);
      }
      else
      {
        const int j = std::min(std::max(static_cast<int>(std::floor(d * n)), 0), n - 1);
        rgba[4 * i + c] = table[4 * j + c];
      }
    }
  }
  return rgba;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetShadingUniforms(vtkShaderProgram* program,
  vtkRenderer* ren,
  vtkVolumeProperty* property,
  vtkImageData* image,
  const vtkRayMarchRaySetup& rays)
{
  // The lighting model's coefficients (component 0), as VTK reads them.
  const float shading[4] = { static_cast<float>(property->GetAmbient(0)),
    static_cast<float>(property->GetDiffuse(0)),
    static_cast<float>(property->GetSpecular(0)),
    static_cast<float>(property->GetSpecularPower(0)) };
  program->SetUniform4f("in_shading", shading);
  // The headlight: the first light that is on (VTK's renderer makes one by default).
  float diffuse[3] = { 1, 1, 1 }, specular[3] = { 1, 1, 1 };
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      for (int c = 0; c < 3; ++c)
      {
        diffuse[c] = static_cast<float>(light->GetDiffuseColor()[c] * light->GetIntensity());
        specular[c] = static_cast<float>(light->GetSpecularColor()[c] * light->GetIntensity());
      }
      break;
    }
  }
  program->SetUniform3f("in_lightDiffuse", diffuse);
  program->SetUniform3f("in_lightSpecular", specular);
  program->SetUniformi("in_twoSidedLighting", ren->GetTwoSidedLighting());
  program->SetUniform3f("in_cameraPositionTC", rays.CameraPositionTC.data());

  // Central differences: h voxels along each texture axis.
  int dims[3];
  image->GetDimensions(dims);
  const double* spacing = image->GetSpacing();
  float stepTC[3], stepMC[3];
  for (int a = 0; a < 3; ++a)
  {
    // VTK's "one voxel" is one cell of the point lattice, 1 / (N - 1) of the texture.
    const double cells = dims[a] > 1 ? dims[a] - 1 : 1;
    stepTC[a] = static_cast<float>(this->GradientStep / cells);
    stepMC[a] = static_cast<float>(this->GradientStep * std::abs(spacing[a]) * dims[a] / cells);
  }
  program->SetUniform3f("in_gradientStepTC", stepTC);
  program->SetUniform3f("in_gradientStepMC", stepMC);
  const double* direction = image->GetDirectionMatrix()->GetData();
  const auto axesToMC = ColumnMajor<3>(direction);
  program->SetUniformMatrix3x3("in_textureAxesToMC", const_cast<float*>(axesToMC.data()));
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "MaximumNumberOfSamples: " << this->MaximumNumberOfSamples << "\n";
  os << indent << "Classification: " << this->Classification << "\n";
  os << indent << "LookupTable: " << this->Internals->LookupTable.Get() << "\n";
  os << indent << "LookupTableInterpolation: " << this->LookupTableInterpolation << "\n";
  os << indent << "Compositing: " << this->Compositing << "\n";
  os << indent << "UseJittering: " << this->UseJittering << "\n";
  os << indent << "JitterNoise: " << this->JitterNoise << "\n";
  os << indent << "JitterNoiseImage: " << this->Internals->JitterNoiseImage.Get() << "\n";
  os << indent << "JitterRotation: " << this->JitterRotation << "\n";
  os << indent << "IsoSurfaceModel: " << this->IsoSurfaceModel << "\n";
  os << indent << "GradientStep: " << this->GradientStep << "\n";
  os << indent << "IsoSurfaceRefinementSteps: " << this->IsoSurfaceRefinementSteps << "\n";
  os << indent << "RenderIsoSurfaceDepth: " << this->RenderIsoSurfaceDepth << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "PreIntegration: " << this->PreIntegration << "\n";
  os << indent << "ClipMode: " << this->ClipMode << "\n";
  os << indent << "VTKCompatibleClipping: " << this->VTKCompatibleClipping << "\n";
}
