/**
 * @file raymarchPresets.h
 * @brief Named transfer-function and camera presets of the example programs.
 *
 * Part of the static library raymarch_examples_common.
 */
#ifndef raymarchPresets_h
#define raymarchPresets_h

#include <string>
#include <vector>

class vtkImageData;
class vtkRenderer;
class vtkVolumeProperty;

///@{
/**
 * Transfer-function presets, filled from the data's scalar range:
 *
 * - "ct-bone-shaded": bone only, shaded: below 150 HU transparent, bone opaque from 350 HU,
 *   ivory to white, lit by VTK's headlight (Shade on; ambient 0.2, diffuse 0.8, specular 0.3,
 *   specular power 20): the skull's form, as the bone presets of medical viewers show it.
 *   HU or normalized range as "ct-bone-skin". raymarch-render's default.
 * - "ct-bone-skin": air transparent, skin and soft tissue faint (skin-coloured, reddish),
 *   bone opaque white. Defined in Hounsfield units when the range looks like HU (see
 *   ScalarRangeLooksLikeHounsfield), else on the normalized range [0, 1] of the data.
 * - "grayscale-ramp": colour and opacity both rise linearly from 0 at the range's minimum to
 *   1 at its maximum: the transfer-function twin of the mapper's GRAYSCALE classification.
 *
 * ApplyTransferFunctionPreset replaces the property's colour and scalar-opacity functions
 * (component 0), sets linear interpolation, and turns shading on with the lighting above
 * (ct-bone-shaded) or off (the others). On an unknown name, an
 * empty range or a null property it returns false and sets @p error (one line).
 */
std::vector<std::string> TransferFunctionPresetNames();
bool IsTransferFunctionPreset(const std::string& name);
bool ApplyTransferFunctionPreset(const std::string& name,
  const double range[2],
  vtkVolumeProperty* property,
  std::string& error);
/** The same, with the range of @p image's point scalars. */
bool ApplyTransferFunctionPreset(const std::string& name,
  vtkImageData* image,
  vtkVolumeProperty* property,
  std::string& error);
/** True when [range[0], range[1]] looks like CT Hounsfield units (air near -1000, bone). */
bool ScalarRangeLooksLikeHounsfield(const double range[2]);
///@}

///@{
/**
 * Camera presets, for a volume with the given world bounds (xmin, xmax, ymin, ymax, zmin,
 * zmax). The camera always aims at the centre of the bounds; all but "inside" are then
 * moved back by vtkRenderer::ResetCamera so that the whole box is in view.
 *
 * - "front":   looks along -y, +z up (the camera on the +y side: the face of the default
 *              head CT and the belly of the trunk CT, whose anterior is +y).
 * - "side":    looks along -x, +z up.
 * - "top":     looks along -z, +y up (VTK's default view).
 * - "oblique": "front" turned by Azimuth(35) and Elevation(25).
 * - "inside":  the camera stands inside the box, a quarter of the way along y, and looks
 *              along +y (view angle 60 degrees).
 *
 * The clipping range is reset for the bounds. On an unknown name, invalid bounds or a null
 * renderer it returns false and sets @p error.
 */
std::vector<std::string> CameraPresetNames();
bool IsCameraPreset(const std::string& name);
bool ApplyCameraPreset(const std::string& name,
  vtkRenderer* renderer,
  const double bounds[6],
  std::string& error);
///@}

/** "a|b|c" from a list of names, for usage texts. */
std::string JoinPresetNames(const std::vector<std::string>& names, const char* separator = "|");

#endif
