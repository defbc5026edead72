/**
 * @class   vtkRayMarchPreIntegrationTable
 * @brief   Pre-integrated classification: a 2D table over (front, back) density for one step.
 *
 * Engel, Kraus and Ertl (2001): between two samples the density is taken as linear, from
 * d_f to d_b over the step length L, and the emission-absorption integral across it is
 * stored for every pair (d_f, d_b) on a W x W grid:
 *
 *   A = 1 - exp(-T(L)),   C = integral_0^L c(d(s)) tau(d(s)) exp(-T(s)) ds,
 *   T(s) = integral_0^s tau(d(u)) du,   tau(d) = -ln(1 - alpha(d)) / u0,
 *
 * with c and alpha the classification (colour, and opacity per unit distance u0 =
 * ScalarOpacityUnitDistance). C is premultiplied. The table is built from prefix integrals
 * over density of tau and of c tau (Engel et al., section 4). A is exact for the linear
 * profile. For C the segment is cut, on table entries, into equal parts, 8 per unit of its
 * optical depth (plus one), each taking its extinction-weighted mean colour, and the parts
 * are composited front to back until less than 1e-4 of the light is left: the absorption
 * inside the segment counts (what lies in front hides what lies behind); a part of optical
 * depth 1/8 errs by about 6 % of the colour change across it. A segment of small optical
 * depth is one part. A density of opacity 1 on the way ends the segment: what lies before
 * it, then its colour. A narrow band of the transfer function (the lab's muscle band, 0.25
 * to 0.28) thus contributes even when a step jumps over it.
 * Beside it, each entry's transmittance exp(-T(L)) (32-bit float, a second texture): the
 * segments at a ray's two ends are shorter than a step, and their opacity for a fraction f
 * of the step, 1 - exp(-T(L))^f, needs more than the half-float A, which rounds to 1 from
 * about T = 8.3 on (any fraction of such a step would turn opaque). 32-bit floats keep
 * exp(-T) above 0 up to T = 87 (103 with denormals); opaque densities give 0. It is
 * interpolated like A between entries, so an end segment near an opaque density is as
 * opaque as the whole step's table says, not more.
 * W^2 entries (W = 1024, stored as half floats), at most about 75 parts each (fewer where
 * the segment is thin); rebuilt when the classification or the step change, never per
 * frame. Build time on 2 cores: tens of milliseconds for thin classifications, about half a
 * second for one dense everywhere (alpha 0.99 per unit distance, three unit distances a
 * step).
 */
#ifndef vtkRayMarchPreIntegrationTable_h
#define vtkRayMarchPreIntegrationTable_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer
#include "vtkType.h"                 // for vtkIdType

#include <vector> // for std::vector

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchPreIntegrationTable
{
public:
  /// Side of the table: as fine as the 1D classification it comes from.
  static constexpr int DefaultSize = 1024;

  /**
   * The W x W RGBA table (row-major, front density along x) for a classification given as
   * `rgba`, N x RGBA samples of (colour, alpha per unit distance) at densities i / (N - 1),
   * linearly interpolated, and `stepOverUnit` = L / u0. When `transmittance` is given it
   * receives the W x W transmittances exp(-T(L)) of the same segments (0 where one meets
   * an opaque density).
   */
  static std::vector<float> Integrate(const std::vector<float>& rgba,
    double stepOverUnit,
    int size = DefaultSize,
    std::vector<float>* transmittance = nullptr);

  vtkRayMarchPreIntegrationTable();
  ~vtkRayMarchPreIntegrationTable();

  /// Rebuild and upload when the classification or the step changed.
  void Update(vtkOpenGLRenderWindow* window, const std::vector<float>& rgba, double stepOverUnit);

  vtkTextureObject* GetTexture() const;

  /**
   * Activate the table and its transmittances and set in_preIntegrated,
   * in_preIntegratedTransmittance and in_preIntegratedSize (blend_composite_preintegrated).
   */
  void Bind(vtkShaderProgram* program) const;
  void Unbind() const;
  /// The transmittances, one 32-bit float channel, the same layout.
  vtkTextureObject* GetTransmittanceTexture() const;
  int GetSize() const { return this->Size; }
  int GetBuildCount() const { return this->BuildCount; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  // The phases of Integrate.
  /// The classification at the table's densities d_i = i / (W - 1), and prefix integrals.
  struct Samples;
  /// tau u0 = -ln(1 - alpha), the colour and whether alpha is 1, linear in `rgba`.
  static void Resample(const std::vector<float>& rgba, Samples& samples);
  /// T, E and the opaque count: trapezoidal prefix integrals over density.
  static void AccumulatePrefixIntegrals(Samples& samples);
  /// The table's rows [firstRow, lastRow) (back density) and their transmittances.
  static void IntegrateRows(const Samples& samples,
    double stepOverUnit,
    vtkIdType firstRow,
    vtkIdType lastRow,
    float* table,
    float* transmittance);
  /**
   * The segment from entry `front` to entry `back`: premultiplied RGBA (not clamped) in
   * `result`; returns its optical depth T(L), HUGE_VAL when it meets an opaque density.
   */
  static double IntegrateSegment(const Samples& samples,
    int front,
    int back,
    double stepOverUnit,
    double result[4]);
  /// The colour of a segment across entries, composited front to back part by part.
  static void CompositeParts(const Samples& samples,
    int front,
    int back,
    double scale,
    double depth,
    double result[4]);
  /// Composite the part between entries `from` and `to` behind `transmittance`.
  static void AddPart(const Samples& samples,
    int from,
    int to,
    double scale,
    double& transmittance,
    double result[4]);

  vtkSmartPointer<vtkTextureObject> Texture;
  vtkSmartPointer<vtkTextureObject> TransmittanceTexture;
  int Size = DefaultSize;
  std::vector<float> BuiltSource;
  double BuiltStep = -1.0;
  int BuildCount = 0;
};

#endif
