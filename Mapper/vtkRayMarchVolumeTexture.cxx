#include "vtkRayMarchVolumeTexture.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace
{
// Calls body(begin, end) over [0, n): at once without `progress`; otherwise in
// ProgressSteps chunks, reporting 0 first and k / ProgressSteps after chunk k.
template<typename Body>
void InChunks(vtkIdType n,
  const vtkRayMarchVolumeTexture::ProgressCallback& progress,
  const std::string& what,
  Body body)
{
  if (!progress)
  {
    body(0, n);
    return;
  }
  const int steps = vtkRayMarchVolumeTexture::ProgressSteps;
  progress(0.0, what);
  for (int k = 1; k <= steps; ++k)
  {
    body(n * (k - 1) / steps, n * k / steps);
    progress(static_cast<double>(k) / steps, what);
  }
}

// The first `components` components of every tuple, transformed (transform(value, c)),
// into `out` (tuple after tuple): straight from the array's memory when it has the standard
// layout and a built-in type (no virtual call per value), through GetComponent otherwise;
// the same double goes into `transform` either way.
template<typename T, typename F>
void ConvertInto(vtkDataArray* scalars,
  int components,
  T* out,
  F transform,
  const vtkRayMarchVolumeTexture::ProgressCallback& progress,
  const std::string& what)
{
  const vtkIdType n = scalars->GetNumberOfTuples();
  const int stride = scalars->GetNumberOfComponents();
  if (scalars->HasStandardMemoryLayout())
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro({
        const VTK_TT* in = static_cast<const VTK_TT*>(scalars->GetVoidPointer(0));
        InChunks(n,
          progress,
          what,
          [&](vtkIdType begin, vtkIdType end)
          {
            for (vtkIdType i = begin; i < end; ++i)
            {
              for (int c = 0; c < components; ++c)
              {
                out[i * components + c] = transform(static_cast<double>(in[i * stride + c]), c);
              }
            }
          });
        return;
      });
    }
  }
  InChunks(n,
    progress,
    what,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        for (int c = 0; c < components; ++c)
        {
          out[i * components + c] = transform(scalars->GetComponent(i, c), c);
        }
      }
    });
}

template<typename T, typename F>
void ConvertInto(vtkDataArray* scalars,
  int components,
  std::vector<unsigned char>& buffer,
  F transform,
  const vtkRayMarchVolumeTexture::ProgressCallback& progress)
{
  const vtkIdType n = scalars->GetNumberOfTuples();
  buffer.resize(static_cast<size_t>(n) * components * sizeof(T));
  // "converting 16777216 voxels of double to 32-bit texels for the 3D texture"
  const std::string what = "converting " + std::to_string(n) + " voxels of " +
    scalars->GetDataTypeAsString() + " to " + std::to_string(8 * sizeof(T)) +
    "-bit texels for the 3D texture";
  ConvertInto(scalars, components, reinterpret_cast<T*>(buffer.data()), transform, progress, what);
}

// The GL internal format of `components` channels of the one-channel format `red`.
unsigned int ChannelsFormat(unsigned int red, int components)
{
  static const unsigned int formats[][4] = { { GL_R8, GL_RG8, GL_RGB8, GL_RGBA8 },
    { GL_R16, GL_RG16, GL_RGB16, GL_RGBA16 },
    { GL_R16_SNORM, GL_RG16_SNORM, GL_RGB16_SNORM, GL_RGBA16_SNORM },
    { GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F } };
  for (const auto& row : formats)
  {
    if (row[0] == red)
    {
      return row[components - 1];
    }
  }
  return red;
}

// The pixel format of `components` channels.
unsigned int PixelFormat(int components)
{
  static const unsigned int formats[4] = { GL_RED, GL_RG, GL_RGB, GL_RGBA };
  return formats[components - 1];
}

// Bytes of one voxel as stored.
size_t StoredBytes(int vtkType)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      return 1;
    case VTK_UNSIGNED_SHORT:
    case VTK_SHORT:
      return 2;
    default:
      return 4;
  }
}

std::string MiB(double bytes)
{
  // KiB below one MiB, otherwise MiB with one decimal: "64 KiB", "2048.0 MiB".
  char text[64];
  if (bytes < 1024.0 * 1024.0)
  {
    std::snprintf(text, sizeof(text), "%.0f KiB", std::ceil(bytes / 1024.0));
  }
  else
  {
    std::snprintf(text, sizeof(text), "%.1f MiB", bytes / (1024.0 * 1024.0));
  }
  return text;
}
}

//------------------------------------------------------------------------------
vtkRayMarchVolumeTexture::vtkRayMarchVolumeTexture() = default;
vtkRayMarchVolumeTexture::~vtkRayMarchVolumeTexture() = default;

//------------------------------------------------------------------------------
vtkRayMarchVolumeTexture::Storage vtkRayMarchVolumeTexture::ChooseStorage(int vtkScalarType)
{
  switch (vtkScalarType)
  {
    case VTK_UNSIGNED_CHAR:
      return { VTK_UNSIGNED_CHAR, GL_R8, 255.0, 0.0 };
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      // Shifted into unsigned bytes: signed normalized storage would read -128 as -127,
      // 1/255 of the range, which a steep transfer function shows.
      return { VTK_UNSIGNED_CHAR, GL_R8, 255.0, -128.0 };
    case VTK_UNSIGNED_SHORT:
      return { VTK_UNSIGNED_SHORT, GL_R16, 65535.0, 0.0 };
    case VTK_SHORT:
      // Signed normalized, as it is (as VTK stores it), so the usual CT type needs no
      // conversion: texel = max(v / 32767, -1), so -32768 reads as -32767 (GL's rule for
      // SNORM; 1/65535 of the range), every other value exactly.
      return { VTK_SHORT, GL_R16_SNORM, 32767.0, 0.0 };
    default:
      return { VTK_FLOAT, GL_R32F, 1.0, 0.0 };
  }
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeTexture::VTKValueFactor(int vtkScalarType)
{
  // VTK stores v as the normalized texel v / (2^n - 1) and reads the texel as 2^n per unit.
  const double perUnit = VTKTexelToValue(vtkScalarType);
  return perUnit > 1.0 ? perUnit / (perUnit - 1.0) : 1.0;
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeTexture::VTKTexelToValue(int vtkScalarType)
{
  switch (vtkScalarType)
  {
    case VTK_UNSIGNED_CHAR:
      return 256.0;
    case VTK_SIGNED_CHAR:
      return 128.0;
    case VTK_SHORT:
      return 32768.0;
    case VTK_UNSIGNED_SHORT:
      return 65536.0;
    default:
      return 1.0;
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::GetNormalizationRange(double range[2], int component) const
{
  const double k = this->VTKValueScale ? VTKValueFactor(this->UploadedType) : 1.0;
  range[0] = this->ComponentRanges[component][0] / k;
  range[1] = this->ComponentRanges[component][1] / k;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::OffsetScale(int component, float offsetScale[2]) const
{
  double range[2];
  this->GetNormalizationRange(range, component);
  double scale, bias;
  DensityScaleBias(this->UploadedStorage, range, scale, bias);
  offsetScale[0] = static_cast<float>(scale != 0.0 ? -bias / scale : 0.0);
  offsetScale[1] = static_cast<float>(scale);
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeTexture::NormalizedDensity(double value, const double range[2])
{
  if (std::isnan(value))
  {
    return 0.0;
  }
  // Halves, so that neither the difference nor the width overflows near +-DBL_MAX.
  const double width = 0.5 * range[1] - 0.5 * range[0];
  if (!(width > 0.0))
  {
    return 0.0; // a constant volume
  }
  const double clamped = std::min(std::max(value, range[0]), range[1]);
  return std::min(std::max((0.5 * clamped - 0.5 * range[0]) / width, 0.0), 1.0);
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::DensityScaleBias(const Storage& storage,
  const double range[2],
  double& scale,
  double& bias)
{
  if (storage.VTKType == VTK_FLOAT || storage.QuantizedDensity)
  {
    // 32-bit float (and the quantized) storage holds the normalized density itself.
    scale = 1.0;
    bias = 0.0;
    return;
  }
  const double width = range[1] - range[0];
  if (!(width > 0.0) || !std::isfinite(width))
  {
    // A constant volume: every sample has density 0 (no division by zero).
    scale = 0.0;
    bias = 0.0;
    return;
  }
  scale = storage.ValueScale / width;
  bias = (storage.ValueOffset - range[0]) / width;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::Convert(vtkDataArray* scalars,
  const Storage& storage,
  const double range[2],
  std::vector<unsigned char>& buffer,
  const ProgressCallback& progress)
{
  const double ranges[1][2] = { { range[0], range[1] } };
  ConvertComponents(scalars, 1, storage, ranges, buffer, progress);
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::ConvertComponents(vtkDataArray* scalars,
  int components,
  const Storage& storage,
  const double ranges[][2],
  std::vector<unsigned char>& buffer,
  const ProgressCallback& progress)
{
  if (storage.QuantizedDensity)
  {
    // As GL stores a float in [0, 1] in 8 bits: round(255 d).
    ConvertInto<std::uint8_t>(
      scalars,
      components,
      buffer,
      [&](double v, int c)
      { return static_cast<std::uint8_t>(std::lround(255.0 * NormalizedDensity(v, ranges[c]))); },
      progress);
    return;
  }
  switch (storage.VTKType)
  {
    case VTK_UNSIGNED_CHAR:
      ConvertInto<std::uint8_t>(
        scalars,
        components,
        buffer,
        [&](double v, int) { return static_cast<std::uint8_t>(v - storage.ValueOffset); },
        progress);
      break;
    case VTK_UNSIGNED_SHORT:
      ConvertInto<std::uint16_t>(
        scalars,
        components,
        buffer,
        [&](double v, int) { return static_cast<std::uint16_t>(v - storage.ValueOffset); },
        progress);
      break;
    case VTK_SHORT: // only arrays without the standard memory layout get here
      ConvertInto<std::int16_t>(
        scalars,
        components,
        buffer,
        [&](double v, int) { return static_cast<std::int16_t>(v); },
        progress);
      break;
    default:
      // Stored already normalized (each component by its own range), computed in double: a
      // narrow range far from zero (2e9 + 0..4095) or one near the limits of double keeps its
      // precision.
      ConvertInto<float>(
        scalars,
        components,
        buffer,
        [&](double v, int c) { return static_cast<float>(NormalizedDensity(v, ranges[c])); },
        progress);
      break;
  }
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeTexture::Update(vtkOpenGLRenderWindow* window,
  vtkImageData* image,
  vtkDataArray* scalars,
  std::string& error,
  const ProgressCallback& progress)
{
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  const bool contextChanged = this->Texture->GetContext() != window;
  const bool dataChanged = scalars != this->UploadedArray ||
    scalars->GetMTime() > this->UploadTime || image->GetMTime() > this->UploadTime ||
    this->VTKComponentStorage != this->UploadedVTKComponentStorage;
  if (!contextChanged && !dataChanged && this->Texture->GetHandle() != 0)
  {
    return true;
  }

  int dims[3];
  image->GetDimensions(dims);
  Storage storage{};
  if (!this->Admits(window, scalars, dims, storage, error))
  {
    return false;
  }
  const int components = scalars->GetNumberOfComponents();
  const double bytes = static_cast<double>(dims[0]) * dims[1] * dims[2] * components *
    static_cast<double>(StoredBytes(storage.VTKType));

  for (int c = 0; c < components; ++c)
  {
    double* range = this->ComponentRanges[c];
    (this->RangeSource ? this->RangeSource : scalars)->GetFiniteRange(range, c);
    if (!(range[0] <= range[1]))
    {
      // No finite value at all.
      range[0] = range[1] = 0.0;
    }
  }
  this->ScalarRange[0] = this->ComponentRanges[0][0];
  this->ScalarRange[1] = this->ComponentRanges[0][1];

  // Unsigned 8/16-bit and short data go up as they are; everything else is converted.
  std::vector<unsigned char> buffer;
  const void* texels = nullptr;
  // (Float storage holds the normalized density, never the raw values.)
  if (storage.VTKType != VTK_FLOAT && scalars->GetDataType() == storage.VTKType &&
    scalars->HasStandardMemoryLayout())
  {
    texels = scalars->GetVoidPointer(0);
  }
  else
  {
    const bool large =
      static_cast<long long>(scalars->GetNumberOfTuples()) >= ProgressMinimumVoxels;
    ConvertComponents(scalars,
      components,
      storage,
      this->ComponentRanges,
      buffer,
      large ? progress : ProgressCallback());
    texels = buffer.data();
  }

  this->Texture->SetContext(window);
  // vtkTextureObject keeps the GL type of its first upload: forget it, the type may change.
  this->Texture->ResetFormatAndType();
  this->Texture->SetInternalFormat(ChannelsFormat(storage.InternalFormat, components));
  this->Texture->SetFormat(PixelFormat(components));
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
  // Rows of 8- and 16-bit data are not 4-byte aligned.
  vtkOpenGLState* state = window->GetState();
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  while (glGetError() != GL_NO_ERROR)
  {
    // Errors of others' calls are not this upload's.
  }
  const bool ok = this->Texture->Create3DFromRaw(static_cast<unsigned int>(dims[0]),
    static_cast<unsigned int>(dims[1]),
    static_cast<unsigned int>(dims[2]),
    components,
    storage.VTKType,
    const_cast<void*>(texels));
  const GLenum glError = glGetError();
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  if (!ok || glError != GL_NO_ERROR)
  {
    error = "could not create the 3D texture of " + MiB(bytes) +
      (glError == GL_OUT_OF_MEMORY ? " (GL_OUT_OF_MEMORY: the GPU has not that much free)"
                                   : " (OpenGL error " + std::to_string(glError) + ")");
    this->Texture->ReleaseGraphicsResources(window);
    return false;
  }
  this->UploadedArray = scalars;
  this->UploadedStorage = storage;
  this->UploadedType = scalars->GetDataType();
  this->UploadedComponents = components;
  this->UploadedVTKComponentStorage = this->VTKComponentStorage;
  this->UploadTime.Modified();
  this->UploadedBytes = bytes;
  ++this->UploadCount;
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeTexture::Fits(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars,
  const int dims[3]) const
{
  Storage storage{};
  std::string error;
  return this->Admits(window, scalars, dims, storage, error);
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeTexture::Admits(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars,
  const int dims[3],
  Storage& storage,
  std::string& error) const
{
  const int maxSize = vtkTextureObject::GetMaximumTextureSize3D(window);
  if (maxSize > 0 && (dims[0] > maxSize || dims[1] > maxSize || dims[2] > maxSize))
  {
    error = "the volume (" + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
      std::to_string(dims[2]) + ") exceeds the largest 3D texture of this context (" +
      std::to_string(maxSize) + " per side)";
    return false;
  }

  const int components = scalars->GetNumberOfComponents();
  if (components < 1 || components > MaximumComponents)
  {
    error = "the scalars have " + std::to_string(components) + " components; at most " +
      std::to_string(MaximumComponents) + " can be rendered (as VTK 9.1)";
    return false;
  }
  storage = ChooseStorage(scalars->GetDataType());
  if (components > 1 && this->VTKComponentStorage && storage.VTKType == VTK_FLOAT &&
    scalars->GetDataType() != VTK_FLOAT)
  {
    storage = { VTK_UNSIGNED_CHAR, GL_R8, 1.0, 0.0, true };
  }
  const double bytes = static_cast<double>(dims[0]) * dims[1] * dims[2] * components *
    static_cast<double>(StoredBytes(storage.VTKType));
  if (this->MemoryLimit > 0 && bytes > static_cast<double>(this->MemoryLimit))
  {
    error = "the volume needs " + MiB(bytes) + " of texture memory, more than the limit of " +
      MiB(static_cast<double>(this->MemoryLimit));
    return false;
  }
  if (!CanAllocate(storage, components, dims))
  {
    error = "this OpenGL context cannot hold a 3D texture of " + std::to_string(dims[0]) + " x " +
      std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " voxels (" + MiB(bytes) + ")";
    return false;
  }

  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeTexture::CanAllocate(const Storage& storage,
  int components,
  const int dims[3])
{
  // A proxy texture asks the driver whether it could hold the texture, without memory.
  GLenum type = GL_FLOAT;
  switch (storage.VTKType)
  {
    case VTK_UNSIGNED_CHAR:
      type = GL_UNSIGNED_BYTE;
      break;
    case VTK_UNSIGNED_SHORT:
      type = GL_UNSIGNED_SHORT;
      break;
    case VTK_SHORT:
      type = GL_SHORT;
      break;
  }
  glTexImage3D(GL_PROXY_TEXTURE_3D,
    0,
    static_cast<GLint>(ChannelsFormat(storage.InternalFormat, components)),
    dims[0],
    dims[1],
    dims[2],
    0,
    PixelFormat(components),
    type,
    nullptr);
  GLint width = 0;
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &width);
  while (glGetError() != GL_NO_ERROR)
  {
    // A proxy that fails may also set an error: the answer is the width.
  }
  return width == dims[0];
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::SetLinearInterpolation(bool linear)
{
  if (this->Texture)
  {
    const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
    this->Texture->SetMinificationFilter(filter);
    this->Texture->SetMagnificationFilter(filter);
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->UploadedArray = nullptr;
  this->UploadedBytes = 0.0;
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeTexture::TextureBytes(vtkDataArray* scalars, const int dims[3])
{
  return static_cast<double>(dims[0]) * dims[1] * dims[2] *
    static_cast<double>(StoredBytes(ChooseStorage(scalars->GetDataType()).VTKType));
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkRayMarchVolumeTexture::GetTexture() const
{
  return this->Texture;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::TexelReading(int component, float offsetScale[2]) const
{
  const Storage& storage = this->UploadedStorage;
  offsetScale[0] = 0.0f;
  offsetScale[1] = 1.0f;
  if (storage.QuantizedDensity || storage.VTKType != VTK_FLOAT)
  {
    if (storage.ValueOffset != 0.0) // signed char, shifted: texel = (v + 128) / 255 -> v / 127
    {
      offsetScale[0] = static_cast<float>(-storage.ValueOffset / storage.ValueScale);
      offsetScale[1] = static_cast<float>(storage.ValueScale / 127.0);
    }
    return;
  }
  if (this->UploadedType == VTK_FLOAT)
  {
    // The float texel is d = (v - min) / (max - min): v = (d + min / (max - min)) (max - min).
    const double* range = this->ComponentRanges[component];
    const double width = range[1] - range[0];
    if (width > 0.0)
    {
      offsetScale[0] = static_cast<float>(-range[0] / width);
      offsetScale[1] = static_cast<float>(width);
    }
    else
    {
      offsetScale[0] = static_cast<float>(-range[0]);
    }
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::BindAsMask(vtkShaderProgram* program, bool rangeNormalized) const
{
  this->Texture->Activate();
  program->SetUniformi("in_mask", this->Texture->GetTextureUnit());
  float offsetScale[2];
  if (rangeNormalized)
  {
    this->OffsetScale(0, offsetScale);
  }
  else
  {
    this->TexelReading(0, offsetScale);
  }
  program->SetUniform2f("in_maskOffsetScale", offsetScale);
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::Bind(vtkShaderProgram* program, bool texelReading) const
{
  this->Texture->Activate();
  program->SetUniformi("in_volume", this->Texture->GetTextureUnit());
  float offsetScale[2];
  this->OffsetScale(0, offsetScale);
  program->SetUniform2f("in_densityOffsetScale", offsetScale);
  if (this->UploadedComponents > 1)
  {
    // Each component's density = (texel - offset) * scale (classify_components.glsl).
    float offsets[4] = { 0, 0, 0, 0 }, scales[4] = { 1, 1, 1, 1 };
    for (int c = 0; c < this->UploadedComponents; ++c)
    {
      if (texelReading)
      {
        this->TexelReading(c, offsetScale);
      }
      else
      {
        this->OffsetScale(c, offsetScale);
      }
      offsets[c] = offsetScale[0];
      scales[c] = offsetScale[1];
    }
    program->SetUniform4f("in_componentOffsets", offsets);
    program->SetUniform4f("in_componentScales", scales);
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeTexture::Unbind() const
{
  this->Texture->Deactivate();
}
