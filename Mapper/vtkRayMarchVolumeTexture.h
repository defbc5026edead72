/**
 * @class   vtkRayMarchVolumeTexture
 * @brief   The input's scalars as a 3D texture, and the map from texel to density.
 *
 * Storage keeps the data's precision without growing it: 8-bit types stay 8-bit normalized
 * (GL_R8) and 16-bit types 16-bit normalized (GL_R16); signed types are shifted into the
 * unsigned range on upload (exact). Every other type (int, long, float, double) is stored as
 * GL_R32F holding the normalized density itself, computed in double on upload (so a narrow
 * range far from zero, or values near the limits of double, keep their precision);
 * non-finite values are replaced (NaN and -Inf by density 0, +Inf by 1), so that no NaN
 * ever reaches the shader.
 *
 * The shader turns a texel t into the normalized density d = t * scale + bias, with
 * d = (value - min) / (max - min) over the finite scalar range. A constant volume (min = max)
 * maps to d = 0 everywhere. Scalars of 2 to 4 components go up as 2 to 4 channels of the
 * same storage, each component normalized by its own range (as VTK 9.1's vtkVolumeTexture).
 *
 * The texture is uploaded again only when the image, its scalars or the context change.
 *
 * A conversion of a large volume takes seconds (float to density into a new buffer: about
 * 13 ns a voxel on the project's 2-core machine, 0.2 s at 256^3, 1.8 s at 512^3): it reports
 * its progress through a ProgressCallback, which the mapper turns into its vtkAlgorithm
 * progress (vtkCommand::ProgressEvent).
 */
#ifndef vtkRayMarchVolumeTexture_h
#define vtkRayMarchVolumeTexture_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer
#include "vtkTimeStamp.h"            // for vtkTimeStamp
#include "vtkType.h"                 // for VTK_FLOAT

#include <functional> // for std::function
#include <string>     // for std::string
#include <vector>     // for std::vector

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchVolumeTexture
{
public:
  /// How one VTK scalar type is stored: value = texel * ValueScale + ValueOffset.
  struct Storage
  {
    int VTKType;                 ///< element type of the uploaded buffer
    unsigned int InternalFormat; ///< GL internal format
    double ValueScale;
    double ValueOffset;
    /// The texel holds the density in 8 bits, round(255 d) (VTK 9.1's storage of 2 to 4
    /// components of the types it converts: int, long, double, ...; SetVTKComponentStorage).
    bool QuantizedDensity = false;
  };

  /// Called during a conversion with the fraction done, in [0, 1], and what is being done.
  using ProgressCallback = std::function<void(double fraction, const std::string& what)>;

  /**
   * Update() reports the progress of converting volumes of at least this many voxels
   * (256^3): below it a conversion is over in under 0.2 s, too soon for a progress bar to be
   * seen; from 512^3 on it takes seconds.
   */
  static constexpr long long ProgressMinimumVoxels = 256LL * 256LL * 256LL;

  /// A reported conversion calls back with 0, then after each 1/ProgressSteps of the voxels.
  static constexpr int ProgressSteps = 20;

  /// The storage of a VTK scalar type.
  static Storage ChooseStorage(int vtkScalarType);

  /// (value - min) / (max - min) in [0, 1], in double without overflow; NaN and a constant
  /// volume give 0.
  static double NormalizedDensity(double value, const double range[2]);

  /// scale and bias such that density = texel * scale + bias = (value - min) / (max - min)
  /// (1 and 0 for float storage, which holds the density).
  static void DensityScaleBias(const Storage& storage,
    const double range[2],
    double& scale,
    double& bias);

  /**
   * Component 0 of `scalars` converted for `storage` into `buffer` (bytes), non-finite values
   * replaced as described above. `range` is the finite range. With a `progress` callback the
   * voxels are converted in ProgressSteps chunks, reported as they are done.
   */
  static void Convert(vtkDataArray* scalars,
    const Storage& storage,
    const double range[2],
    std::vector<unsigned char>& buffer,
    const ProgressCallback& progress = ProgressCallback());

  /// The same for the first `components` components (interleaved, tuple after tuple), each
  /// normalized by its own finite range `ranges[c]` where the storage holds densities.
  static void ConvertComponents(vtkDataArray* scalars,
    int components,
    const Storage& storage,
    const double ranges[][2],
    std::vector<unsigned char>& buffer,
    const ProgressCallback& progress = ProgressCallback());

  /// Most components a texel holds (RGBA); VTK 9.1 renders 1 to 4.
  static constexpr int MaximumComponents = 4;

  vtkRayMarchVolumeTexture();
  ~vtkRayMarchVolumeTexture();

  /**
   * Upload `scalars` of `image` when they changed since the last upload (or the window did).
   * Returns false and sets `error` when the volume cannot be uploaded (too large, ...).
   * `progress` hears the conversion of a volume of at least ProgressMinimumVoxels; data
   * uploaded as it is (8/16-bit unsigned) and smaller volumes report nothing.
   */
  bool Update(vtkOpenGLRenderWindow* window,
    vtkImageData* image,
    vtkDataArray* scalars,
    std::string& error,
    const ProgressCallback& progress = ProgressCallback());

  /**
   * The factor k by which VTK 9.1 reads a scalar of this type: vtkVolumeTexture stores 8- and
   * 16-bit integers normalized (v / 255 for unsigned char) but maps them to its table with
   * 1 / 2^n (GetScaleAndBias: 1 / 256), so its density is (k v - min) / (max - min) with
   * k = 256 / 255 (unsigned char), 128 / 127 (signed char), 32768 / 32767 (short) or
   * 65536 / 65535 (unsigned short); 1 for every other type (stored as float).
   */
  static double VTKValueFactor(int vtkScalarType);

  /**
   * The scalar value VTK 9.1 makes of a raw texel value t of this type: t 2^n for the 8- and
   * 16-bit integers it stores normalized (1 / glScale of GetScaleAndBias: 256 for unsigned
   * char, 128 signed char, 32768 short, 65536 unsigned short), t for every other type.
   * (vtkVolumeProperty's ClippedVoxelIntensity is put in as such a texel value.)
   */
  static double VTKTexelToValue(int vtkScalarType);

  /// The VTK type of the scalars last uploaded.
  int GetUploadedType() const { return this->UploadedType; }

  /**
   * Read the scalars as VTK 9.1 does (k v, see VTKValueFactor) rather than exactly (v).
   * Off by default; changes only what Bind() sets, never the texture.
   */
  void SetVTKValueScale(bool on) { this->VTKValueScale = on; }

  /**
   * The range a component's density is normalized by: its finite range, divided by k when
   * VTKValueScale is on ((k v - min) / (max - min) = (v - min / k) / ((max - min) / k)).
   */
  void GetNormalizationRange(double range[2], int component = 0) const;

  /// A component's (offset, scale): density = (texel - offset) * scale.
  void OffsetScale(int component, float offsetScale[2]) const;

  /**
   * Store 2 to 4 components of the types VTK 9.1 converts to float (every type but the 8- and
   * 16-bit integers and float) as it does: the densities in 8 bits (it uploads them into an
   * unsized GL_RG, GL_RGB or GL_RGBA texture); otherwise as 32-bit float densities. Off by
   * default; a change uploads the texture again.
   */
  void SetVTKComponentStorage(bool on) { this->VTKComponentStorage = on; }

  /// Nearest or trilinear filtering (vtkVolumeProperty's interpolation type).
  void SetLinearInterpolation(bool linear);

  /**
   * The most bytes the texture may take (0, the default: as much as the context allows). A
   * volume that needs more is refused by Update() before anything is converted.
   */
  void SetMemoryLimit(long long bytes) { this->MemoryLimit = bytes; }

  /**
   * The scalars whose finite ranges normalize the densities: a brick's texture
   * (vtkRayMarchBrickImages) takes the whole volume's, so that every brick maps a value to the
   * same density. Null (default): the uploaded scalars' own. Takes effect at the next upload.
   */
  void SetRangeSource(vtkDataArray* whole) { this->RangeSource = whole; }

  /**
   * Whether the volume of `dims` points of `scalars` would pass Update's checks: the memory
   * limit and the context's 3D texture size (a proxy texture).
   */
  bool Fits(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, const int dims[3]) const;

  /// The bytes a texture of `dims` points of one-component `scalars` takes (its storage's).
  static double TextureBytes(vtkDataArray* scalars, const int dims[3]);

  /// The bytes the uploaded texture takes (0 when none is).
  double GetTextureBytes() const { return this->UploadedBytes; }

  vtkTextureObject* GetTexture() const;

  /**
   * Activate the texture and set what the shader reads of it: in_volume and
   * in_densityOffsetScale, density = (texel - offset) * scale; for 2 to 4 components also
   * in_componentOffsets and in_componentScales, each component's density, or with
   * `texelReading` each component as VTK 9.1 reads RGBA data (TexelReading). The subtraction of two
   * nearby floats is exact (Sterbenz), so the density keeps float precision near 1 too, where texel
   * * scale + bias would cancel (1e-6 off for 16-bit data).
   */
  void Bind(vtkShaderProgram* program, bool texelReading = false) const;

  /// Activate the texture as a mask: in_mask and in_maskOffsetScale, the first component
  /// read as VTK reads a binary mask (TexelReading) or, `rangeNormalized`, a label map
  /// (OffsetScale: normalized by the range, as VTK's in_mask_scale and in_mask_bias when
  /// VTKValueScale is on).
  void BindAsMask(vtkShaderProgram* program, bool rangeNormalized) const;

  /**
   * A component's (offset, scale) such that (texel - offset) * scale is the value VTK 9.1
   * colours RGBA data with (its four dependent components, which it reads without their
   * ranges: in_volume_scale 1, bias 0): the value as GL normalizes the type (v / 255 for
   * unsigned char, v / 127 signed char, v / 32767 short, v / 65535 unsigned short), float
   * values as they are, and the range-normalized density for the types it converts.
   */
  void TexelReading(int component, float offsetScale[2]) const;
  void Unbind() const;
  /// The finite scalar range the density is normalized by (component 0's).
  const double* GetScalarRange() const { return this->ScalarRange; }
  /// The finite range of each component uploaded (c below GetUploadedComponents()).
  const double* GetComponentRange(int c) const { return this->ComponentRanges[c]; }
  int GetUploadedComponents() const { return this->UploadedComponents; }
  int GetUploadCount() const { return this->UploadCount; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkTimeStamp UploadTime;
  vtkDataArray* UploadedArray = nullptr; // identity only, never dereferenced
  double ScalarRange[2] = { 0.0, 1.0 };
  double ComponentRanges[MaximumComponents][2] = { { 0.0, 1.0 } };
  int UploadedComponents = 1;
  Storage UploadedStorage = { 0, 0, 1.0, 0.0 };
  int UploadedType = 0; // the VTK type of the uploaded scalars
  bool VTKValueScale = false;
  bool VTKComponentStorage = false;
  bool UploadedVTKComponentStorage = false;
  int UploadCount = 0;
  long long MemoryLimit = 0;
  double UploadedBytes = 0.0;
  vtkDataArray* RangeSource = nullptr; // not owned: the whole's scalars, set each frame

  // Update's checks before anything is converted: the components, the context's 3D texture
  // size, the memory limit and a proxy texture; `storage` the one chosen.
  bool Admits(vtkOpenGLRenderWindow* window,
    vtkDataArray* scalars,
    const int dims[3],
    Storage& storage,
    std::string& error) const;
  // Whether the context can hold a texture of `dims` in `storage` (a proxy texture).
  static bool CanAllocate(const Storage& storage, int components, const int dims[3]);
};

#endif
