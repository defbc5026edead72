/**
 * @class   vtkRayMarchComponentTables
 * @brief   The lookup tables of 2 to 4 components, each baked from the property's functions
 *          that VTK 9.1 gives it, over the component range it gives it.
 *
 * VTK 9.1 (vtkVolumeInputHelper::UpdateTransferFunctions and its Update*TransferFunction):
 * - independent components: table i holds component i's colour and opacity functions over
 *   component i's scalar range, the opacity per step by component i's
 *   ScalarOpacityUnitDistance;
 * - two dependent components (colour, opacity): table 0 is the first colour function over
 *   component 0's range, table 1 the first opacity function over component 1's range (its
 *   unit distance);
 * - four dependent components (RGBA): table 0 is the first opacity function over component
 *   3's range (its unit distance); the colour is the components themselves.
 * Each table is a vtkRayMarchTransferFunctionTable baked from a property of its own whose
 * component 0 holds the functions it needs, so the tables keep its rules (widths, VTK's
 * uncorrected faint opacities) and rebuild only when their functions, range or step change.
 * classify_components.glsl reads them as in_componentTable0 .. 3.
 */
#ifndef vtkRayMarchComponentTables_h
#define vtkRayMarchComponentTables_h

#include "vtkRayMarchFeatureSet.h"
#include "vtkRayMarchTransferFunctionTable.h"

#include "vtkNew.h"            // for vtkNew
#include "vtkVolumeProperty.h" // for vtkNew<vtkVolumeProperty>

#include <array>  // for std::array
#include <string> // for std::string

class vtkOpenGLRenderWindow;
class vtkRayMarchVolumeTexture;
class vtkShaderProgram;
class vtkWindow;

class vtkRayMarchComponentTables
{
public:
  /**
   * Rebuild what changed of the tables `kind` needs for `count` components, the ranges
   * taken from `volume`; `step` is the frame's sample distance and `vtkRules` VTK 9.1's
   * table rules (vtkRayMarchTransferFunctionTable::Update), `refined` their refined lookup.
   * Returns false, with `error` set, when an opacity function has no points.
   */
  bool Update(vtkOpenGLRenderWindow* window,
    vtkVolumeProperty* property,
    vtkRayMarchFeatureSet::ComponentKind kind,
    int count,
    const vtkRayMarchVolumeTexture& volume,
    double step,
    bool vtkRules,
    bool refined,
    std::string& error);

  /// Activate the tables of the last Update and set in_componentTable0 .. and, for
  /// independent components, in_componentWeights.
  void Bind(vtkShaderProgram* program) const;
  void Unbind() const;
  /// The builds of every table so far.
  int GetBuildCount() const;

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  struct Entry
  {
    vtkNew<vtkVolumeProperty> Functions; // component 0: the functions this table bakes
    vtkRayMarchTransferFunctionTable Table;
  };
  std::array<Entry, 4> Entries;
  int Used = 0;
  float Weights[4] = { 0, 0, 0, 0 };
  bool Independent = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchComponentTables.h
