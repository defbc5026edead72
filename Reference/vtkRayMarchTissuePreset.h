/**
 * @class   vtkRayMarchTissuePreset
 * @brief   The lab's tissue transfer function, as a raw lookup table and as a vtkVolumeProperty.
 *
 * Only static functions; a vtkObject so that VTK's wrappers reach them (Python).
 *
 * On the normalized density d in [0, 1] (the scalar normalized by its range):
 *
 * | band   | densities      | colour        | alpha |
 * |--------|----------------|---------------|-------|
 * | skin   | [0, 0.25)      | red (1, 0, 0) | 0.5   |
 * | muscle | [0.25, 0.28)   | green (0,1,0) | 0.7   |
 * | bone   | [0.28, 1]      | white         | 1     |
 *
 * CreateLookupTable() gives the lab's 1 x 100 table for vtkRayMarchVolumeMapper's
 * LOOKUP_TABLE classification (entry i covers [i / 100, (i + 1) / 100), so both edges fall
 * on entry boundaries). ApplyToProperty() fills a vtkVolumeProperty with colour and opacity
 * functions that step at the same densities, so vtkGPUVolumeRayCastMapper (or this mapper's
 * TRANSFER_FUNCTION classification) renders the same preset.
 */
#ifndef vtkRayMarchTissuePreset_h
#define vtkRayMarchTissuePreset_h

#include "vtkObject.h"
#include "vtkRayMarchReferenceModule.h" // for export macro
#include "vtkSmartPointer.h"            // for vtkSmartPointer

class vtkFloatArray;
class vtkVolumeProperty;

class VTKRAYMARCHREFERENCE_EXPORT vtkRayMarchTissuePreset : public vtkObject
{
public:
  static vtkRayMarchTissuePreset* New();
  vtkTypeMacro(vtkRayMarchTissuePreset, vtkObject);

  /// Lower edges of the muscle and bone bands, in normalized density.
  static constexpr double MuscleEdge = 0.25;
  static constexpr double BoneEdge = 0.28;
  static double GetMuscleEdge() { return MuscleEdge; }
  static double GetBoneEdge() { return BoneEdge; }
  /// The lab's renderer stops every ray after 1000 samples (its settings, not VTK's: the
  /// mapper's MaximumNumberOfSamples defaults to 0, no cap).
  static constexpr int LabMaximumNumberOfSamples = 1000;
  static int GetLabMaximumNumberOfSamples() { return LabMaximumNumberOfSamples; }

  /// The RGBA of the band a normalized density falls in.
  static void Classify(double density, double rgba[4]);

  /// Fill `table` with N x 4 entries (N = 100 by default, the lab's), entry i at density
  /// (i + 0.5) / N.
  static void FillLookupTable(vtkFloatArray* table, int size = 100);

#ifndef __VTK_WRAP__
  /// FillLookupTable into a new array.
  static vtkSmartPointer<vtkFloatArray> CreateLookupTable(int size = 100);
#endif

  /**
   * Colour and scalar-opacity functions over `scalarRange` with steps at the band edges
   * (each step is two nodes 1e-6 of the range apart). Nearest interpolation is not set:
   * the property keeps its interpolation type.
   */
  static void ApplyToProperty(vtkVolumeProperty* property, const double scalarRange[2]);

protected:
  vtkRayMarchTissuePreset() = default;
  ~vtkRayMarchTissuePreset() override = default;

private:
  vtkRayMarchTissuePreset(const vtkRayMarchTissuePreset&) = delete;
  void operator=(const vtkRayMarchTissuePreset&) = delete;
};

#endif
