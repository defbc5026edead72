/**
 * @class   vtkRayMarchLighting
 * @brief   The shading uniforms: the property's lighting coefficients, the renderer's
 *          headlight, and the central differences' step (gradient.glsl, shade_vtk.glsl,
 *          shade_lab.glsl).
 */
#ifndef vtkRayMarchLighting_h
#define vtkRayMarchLighting_h

class vtkImageData;
class vtkRayMarchRaySetup;
class vtkRenderer;
class vtkShaderProgram;
class vtkVolumeProperty;

class vtkRayMarchLighting
{
public:
  /**
   * Set in_shading (ambient, diffuse, specular, specular power of component 0), the first
   * light that is on as the headlight (in_lightDiffuse, in_lightSpecular: colour times
   * intensity), in_twoSidedLighting and in_cameraPositionTC.
   */
  static void SetUniforms(vtkShaderProgram* program,
    vtkRenderer* ren,
    vtkVolumeProperty* property,
    const vtkRayMarchRaySetup& rays);

  /**
   * The gradient's step of `gradientStep` voxels (in_gradientStepTC, in_gradientStepMC,
   * in_textureAxesToMC), for shading and gradient opacity; with `magnitudeScale`, also
   * VTK's gradient-magnitude scale of gradient_opacity.glsl (in_gradientMagnitudeScale).
   */
  static void SetGradientUniforms(vtkShaderProgram* program,
    vtkImageData* image,
    double gradientStep,
    bool magnitudeScale);
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchLighting.h
