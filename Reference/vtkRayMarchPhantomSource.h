/**
 * @class   vtkRayMarchPhantomSource
 * @brief   A deterministic, analytic, CT-like test volume.
 *
 * vtkRayMarchPhantomSource produces a vtkImageData with one point-scalar array, "density",
 * sampled point-wise (no smoothing) from an analytic model. The model is defined on the
 * normalized coordinates of a grid point (i, j, k):
 *
 *   u = (x - Origin[0]) / ((Dimensions[0] - 1) * Spacing[0]) = i / (Dimensions[0] - 1)
 *
 * (likewise v, w), with u = 0.5 on an axis of dimension 1; see NormalizedCoordinate().
 * DensityAt(u, v, w) gives the normalized density d in [0, 1]; the scalar written is
 *
 *   s = min + d * (max - min),   [min, max] = GetScalarRange(OutputScalarType),
 *
 * rounded to the nearest integer for integer types. The model, with c = (0.5, 0.5, 0.5) and
 * r = |(u, v, w) - c|, later items overriding earlier ones, all of them clipped to the body:
 *
 * - air, d = 0, outside the body ellipsoid with semi-axes (0.45, 0.40, 0.45) around c;
 * - soft tissue, d = 0.15, inside the body;
 * - a muscle shell, d = 0.265, for 0.25 <= r <= 0.32;
 * - a bone sphere, d = 0.6, for r <= 0.15, with a core, d = 1, for r < 0.08;
 * - a thin bone plate, d = 0.5, for 0.70 <= v <= 0.72 (a slab normal to y);
 * - a thin rod along z, d = 0.5, for (u - 0.3)^2 + (v - 0.3)^2 <= 0.015^2.
 *
 * The corners are air and the centre is bone core, so whenever the grid holds a point outside
 * the body and one with r < 0.08 (e.g. every dimension odd, or >= 12, and not all 1), the
 * data's scalar range is exactly GetScalarRange(OutputScalarType), and normalizing a scalar
 * by the data's range gives back d (to within 0.5 / (max - min) for integer types).
 * The densities fall in the lab's bands: skin [0, 0.25) (air, tissue), muscle [0.25, 0.28)
 * (the shell), bone >= 0.28 (sphere, core, plate, rod).
 *
 * @sa vtkRayMarchVolumeMapper
 */
#ifndef vtkRayMarchPhantomSource_h
#define vtkRayMarchPhantomSource_h

#include "vtkImageAlgorithm.h"
#include "vtkRayMarchReferenceModule.h" // for export macro

class vtkVolumeProperty;

class VTKRAYMARCHREFERENCE_EXPORT vtkRayMarchPhantomSource : public vtkImageAlgorithm
{
public:
  static vtkRayMarchPhantomSource* New();
  vtkTypeMacro(vtkRayMarchPhantomSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of grid points along each axis. Default (64, 64, 64). Each must be >= 1; any other
   * value makes RequestData fail with an error.
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Distance between grid points, in physical units. Default (1, 1, 1). Each must be > 0; any
   * other value makes RequestData fail with an error. The content does not depend on it.
   */
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  ///@}

  ///@{
  /**
   * Position of the grid point (0, 0, 0). Default (0, 0, 0).
   */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /**
   * Scalar type of the output: VTK_UNSIGNED_CHAR, VTK_CHAR, VTK_SHORT (default),
   * VTK_UNSIGNED_SHORT, VTK_INT, VTK_FLOAT or VTK_DOUBLE. Any other type makes RequestData
   * fail with an error and an empty output.
   */
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  void SetOutputScalarTypeToUnsignedChar() { this->SetOutputScalarType(VTK_UNSIGNED_CHAR); }
  void SetOutputScalarTypeToChar() { this->SetOutputScalarType(VTK_CHAR); }
  void SetOutputScalarTypeToShort() { this->SetOutputScalarType(VTK_SHORT); }
  void SetOutputScalarTypeToUnsignedShort() { this->SetOutputScalarType(VTK_UNSIGNED_SHORT); }
  void SetOutputScalarTypeToInt() { this->SetOutputScalarType(VTK_INT); }
  void SetOutputScalarTypeToFloat() { this->SetOutputScalarType(VTK_FLOAT); }
  void SetOutputScalarTypeToDouble() { this->SetOutputScalarType(VTK_DOUBLE); }
  ///@}

  /// Whether OutputScalarType may be set to scalarType.
  static bool IsSupportedScalarType(int scalarType);

  /**
   * The fixed scalar range [min, max] that d = 0 and d = 1 map to: VTK_UNSIGNED_CHAR [0, 255],
   * VTK_CHAR [-128, 127], VTK_UNSIGNED_SHORT [0, 4095], VTK_SHORT, VTK_INT, VTK_FLOAT and
   * VTK_DOUBLE [-1024, 3071] (Hounsfield-like). For an unsupported type, range = (0, -1).
   */
  static void GetScalarRange(int scalarType, double range[2]);

  /// Normalized coordinate of grid index i on an axis of dim points: i / (dim - 1), 0.5 if
  /// dim == 1.
  static double NormalizedCoordinate(int i, int dim);

  /**
   * The normalized density d in [0, 1] at normalized coordinates (u, v, w), point-sampled,
   * following the model described above.
   */
  static double DensityAt(double u, double v, double w);

  /**
   * The phantom's smooth CT-like transfer function, its densities d placed on `range` (the
   * data's scalar range), as the parity tests, raymarch-compare and the benchmark use it:
   * colour black at air, faint red at tissue (0.15), green at muscle (0.265), white from
   * bone (0.6) on; opacity 0 up to d = 0.05, then 0.02, 0.08, 0.3 at bone and 0.6 at the
   * core. With `isoSurface`, the isosurface scenes' opacity instead: 0 at air, 0.35 at
   * d = 0.2, 1 at the core. Replaces the property's colour and scalar opacity (component 0).
   */
  static void ApplyTransferFunction(vtkVolumeProperty* property,
    const double range[2],
    bool isoSurface = false);

  /**
   * A 2D transfer function (vtkVolumeProperty TF_2D) for the parity tests and
   * raymarch-compare: 128 x 64 RGBA float, x the normalized density d, y the gradient
   * magnitude fraction g; colour (d, (d + g) / 2, 1 - d), opacity 0 below d = 0.15 and
   * 0.05 d (0.2 + 0.8 g) above. Sets it on `property` and its mode to TF_2D.
   */
  static void ApplyTransferFunction2D(vtkVolumeProperty* property);

  ///@{
  /**
   * The model's constants (normalized coordinates and densities). The centre c of the body,
   * the muscle shell and the bone sphere is (Center(), Center(), Center()).
   */
  static constexpr double Center() { return 0.5; }
  static constexpr double BodySemiAxisX() { return 0.45; }
  static constexpr double BodySemiAxisY() { return 0.40; }
  static constexpr double BodySemiAxisZ() { return 0.45; }
  static constexpr double AirDensity() { return 0.0; }
  static constexpr double TissueDensity() { return 0.15; }
  static constexpr double MuscleShellInnerRadius() { return 0.25; }
  static constexpr double MuscleShellOuterRadius() { return 0.32; }
  static constexpr double MuscleDensity() { return 0.265; }
  static constexpr double BoneSphereRadius() { return 0.15; }
  static constexpr double BoneDensity() { return 0.6; }
  static constexpr double BoneCoreRadius() { return 0.08; }
  static constexpr double BoneCoreDensity() { return 1.0; }
  static constexpr double PlateYMinimum() { return 0.70; }
  static constexpr double PlateYMaximum() { return 0.72; }
  static constexpr double PlateDensity() { return 0.5; }
  static constexpr double RodX() { return 0.3; }
  static constexpr double RodY() { return 0.3; }
  static constexpr double RodRadius() { return 0.015; }
  static constexpr double RodDensity() { return 0.5; }
  ///@}

  ///@{
  /**
   * The lab's bands on the normalized density: skin [0, MuscleBandMinimum()), muscle
   * [MuscleBandMinimum(), BoneBandMinimum()), bone [BoneBandMinimum(), 1].
   */
  static constexpr double MuscleBandMinimum() { return 0.25; }
  static constexpr double BoneBandMinimum() { return 0.28; }
  ///@}

protected:
  vtkRayMarchPhantomSource();
  ~vtkRayMarchPhantomSource() override = default;

  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Dimensions[3];
  double Spacing[3];
  double Origin[3];
  int OutputScalarType;

private:
  vtkRayMarchPhantomSource(const vtkRayMarchPhantomSource&) = delete;
  void operator=(const vtkRayMarchPhantomSource&) = delete;
};

#endif
