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
   * intensity), in_twoSidedLighting, in_cameraPositionTC, and the gradient's step of
   * `gradientStep` voxels (in_gradientStepTC, in_gradientStepMC, in_textureAxesToMC).
   */
  static void SetUniforms(vtkShaderProgram* program,
    vtkRenderer* ren,
    vtkVolumeProperty* property,
    vtkImageData* image,
    const vtkRayMarchRaySetup& rays,
    double gradientStep);
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchLighting.h
