/**
 * @class   vtkRayMarchTransferFunctionTable
 * @brief   The 1D RGBA lookup table the shader classifies with, baked from a vtkVolumeProperty.
 *
 * Entry i of a table of width W holds the colour and opacity functions at the scalar
 * x_i = min + i (max - min) / (W - 1), the positions vtkColorTransferFunction::GetTable uses,
 * over the scalar range the density is normalized by; the shader looks the table up at the
 * density d in [0, 1].
 *
 * When the compositing is opacity-corrected, the stored opacity is that of one step:
 *   a' = 1 - (1 - a)^r,  r = SampleDistance / ScalarOpacityUnitDistance,
 * evaluated in double as -expm1(r log1p(-a)) (1 - pow(1 - a, r) in float
 * loses tiny opacities).
 *
 * The table is rebuilt only when the property, its functions, the range or r change.
 *
 * A refined lookup (Update's and UpdateRaw's `refined`) replaces the linear lookup of the
 * W-wide table by a nearest lookup of a table k W wide (RefinedWidth) whose texels hold that
 * linear lookup at their centres: the same function within max_i |t(i+1) - t(i)| / (2 k) (a
 * nearest texel is at most half a fine texel, 1 / (2 k) of a coarse one, from the point it
 * stands for), at one texel read instead of two and their blend. Software rasterizers pay
 * for every filtered read (llvmpipe: a quarter of a sample's cost, docs/performance.md);
 * a GPU's texture unit filters at no extra cost.
 */
#ifndef vtkRayMarchTransferFunctionTable_h
#define vtkRayMarchTransferFunctionTable_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer
#include "vtkTimeStamp.h"            // for vtkTimeStamp

class vtkObject;

#include <vector> // for std::vector

class vtkColorTransferFunction;
class vtkDataArray;
class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchTransferFunctionTable
{
public:
  /// Narrowest table (VTK 9.1's tables are at least 1024 wide).
  static constexpr int DefaultWidth = 1024;

  /**
   * VTK 9.1's width rule: max(1024, the power of two nearest to the functions' own
   * EstimateMinNumberOfSamples over `range`), at most `maximumWidth` (the context's largest
   * texture). Functions with steep steps get wide tables, so their edges stay sharp.
   */
  static int TableWidth(vtkVolumeProperty* property, const double range[2], int maximumWidth);

  /// The widest refined table and the refinement a refined lookup takes at most.
  static constexpr int RefinedWidthLimit = 16384;
  static constexpr int MaximumRefinement = 16;
  static constexpr int MinimumRefinement = 4;

  /**
   * The refined lookup's width for a table `width` wide: k width with k the largest power of
   * two <= MaximumRefinement for which it fits in RefinedWidthLimit and `maximumWidth` (the
   * context's largest texture; <= 0: no limit of its own); `width` itself (no refinement)
   * when that k is under MinimumRefinement.
   */
  static int RefinedWidth(int width, int maximumWidth);

  /**
   * `channels` values a texel of a table `from` entries wide, resampled to `to` entries as a
   * linear, clamp-to-edge lookup of it returns at each new texel centre (GL's rule: texel
   * position u from - 0.5, u = (i + 0.5) / to). The identity when to == from.
   */
  static std::vector<double> ResampleAsLinearLookup(const std::vector<double>& table,
    int channels,
    int from,
    int to);

  /**
   * VTK 9.1 sizes its colour and its opacity tables apart (vtkOpenGLVolumeRGBTable and
   * vtkOpenGLVolumeOpacityTable, each from its own function's EstimateMinNumberOfSamples): the
   * colour table's width (`colorWidth`) and the opacity table's (`opacityWidth`), each
   * max(1024, nearest power of two), at most `maximumWidth`. TableWidth() is their maximum.
   */
  static void FunctionWidths(vtkVolumeProperty* property,
    const double range[2],
    int maximumWidth,
    int& colorWidth,
    int& opacityWidth);

  /**
   * Bake the colour as VTK's `colorWidth`-wide table and the opacity as its
   * `opacityWidth`-wide table give them, into one table of max(colorWidth, opacityWidth)
   * entries: the narrower function is stored as what a linear lookup of its own table returns
   * at each entry's texel centre u = (i + 0.5) / W (texel position u W' - 0.5, clamped).
   */
  static void Bake(vtkVolumeProperty* property,
    const double range[2],
    int colorWidth,
    int opacityWidth,
    double opacityExponent,
    std::vector<float>& rgba,
    double uncorrectedUpTo = 0.0);

  /// Opacity of one step: 1 - (1 - a)^r, exact in double, a clamped to [0, 1].
  static double CorrectOpacity(double a, double r);

  /**
   * The opacities VTK 9.1 leaves uncorrected: vtkOpenGLVolumeOpacityTable corrects only the
   * entries above 1e-4 (its faint ones keep their per-unit-distance value at any step).
   */
  static constexpr double VTKUncorrectedOpacity = 1e-4;

  /**
   * Bake `width` RGBA entries (row-major floats) of the property's component 0 over `range`.
   * `opacityExponent` r <= 0 stores the opacities as they are (no correction); entries with
   * an opacity at or below `uncorrectedUpTo` are stored as they are too (0: every entry is
   * corrected; VTKUncorrectedOpacity: as VTK 9.1).
   */
  static void Bake(vtkVolumeProperty* property,
    const double range[2],
    int width,
    double opacityExponent,
    std::vector<float>& rgba,
    double uncorrectedUpTo = 0.0);

  /**
   * Bake a raw lookup table: `rgba` holds N tuples of 4 components in [0, 1]; entry i covers
   * the densities [i / N, (i + 1) / N) (texel-centre addressing). Opacities are corrected
   * by `opacityExponent` as in Bake(). Returns false for an unusable array.
   */
  static bool BakeRaw(vtkDataArray* rgba, double opacityExponent, std::vector<float>& out);

  vtkRayMarchTransferFunctionTable();
  ~vtkRayMarchTransferFunctionTable();

  /**
   * Rebuild and upload the table when anything it depends on changed. `vtkRules`: as VTK 9.1
   * builds its tables, the colour and the opacity each at its own width (FunctionWidths) and
   * opacities <= VTKUncorrectedOpacity uncorrected; otherwise both at the wider width and
   * every opacity corrected. `refined`: a linearly interpolated property's table is looked
   * up refined (the class's comment), GetData() then holds the refined table and GetLinear()
   * is false.
   */
  void Update(vtkOpenGLRenderWindow* window,
    vtkVolumeProperty* property,
    const double range[2],
    double opacityExponent,
    bool vtkRules = false,
    bool refined = false);

  /**
   * Upload a raw lookup table (see BakeRaw) when it or the exponent changed; `linear`
   * chooses linear or nearest filtering, `refined` a linear lookup refined (the class's
   * comment). Returns false for an unusable array.
   */
  bool UpdateRaw(vtkOpenGLRenderWindow* window,
    vtkDataArray* rgba,
    double opacityExponent,
    bool linear,
    bool refined = false);

  vtkTextureObject* GetTexture() const;

  /// Activate the table and set in_transferFunction (or `uniform`) to its unit.
  void Bind(vtkShaderProgram* program, const char* uniform = "in_transferFunction") const;
  void Unbind() const;
  int GetBuildCount() const { return this->BuildCount; }
  /// How many times the last upload refined the table it was given (1: not refined).
  int GetRefinement() const { return this->BuiltRefinement; }
  /// The table as last uploaded (W x RGBA), and whether it is filtered linearly.
  const std::vector<float>& GetData() const { return this->Data; }
  bool GetLinear() const { return this->BuiltInterpolationLinear && this->BuiltRefinement == 1; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkTimeStamp BuildTime;
  vtkObject* BuiltSource = nullptr;                    // the property or raw table, identity only
  vtkObject* BuiltFunctions[2] = { nullptr, nullptr }; // colour and opacity, identity only
  double BuiltRange[2] = { 0.0, 0.0 };
  double BuiltExponent = -1.0;
  bool BuiltVTKRules = false;
  bool BuiltInterpolationLinear = true; // the lookup asked for, before refinement
  bool BuiltRefined = false;            // a refined lookup asked for a linear one
  int BuiltRefinement = 1;              // and how many times the table was refined
  int BuiltWidth = 0;
  std::vector<float> Data;

  void Upload(vtkOpenGLRenderWindow* window, const std::vector<float>& rgba, int width);
  /// Upload `rgba` (W x RGBA) for a linear or nearest lookup, refined where asked and able.
  void UploadForLookup(vtkOpenGLRenderWindow* window,
    std::vector<float>& rgba,
    int width,
    bool linear,
    bool refined);
  /// Whether a lookup (`linear`, `refined`) needs another table than the last upload's.
  bool LookupChanged(bool linear, bool refined) const;
  int BuildCount = 0;
};

#endif
