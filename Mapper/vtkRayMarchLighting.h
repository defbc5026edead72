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
  /// The most lights VTK 9.1's shader takes (its uniform arrays hold 6).
  static constexpr int MaximumLights = 6;

  /**
   * VTK 9.1's LightComplexity of `ren`'s lights (vtkOpenGLGPUVolumeRayCastMapper,
   * PreLoadData): 0 none on, 1 one headlight of intensity 1, 2 anything else directional, 3 a
   * positional light. As VTK's loop, the 2 and 3 tests look at lights that are off too: a
   * headlight beside a switched-off positional light gives 3 (the scene-light shader, with
   * the headlight its only light). (VTK keeps the largest it has seen on a mapper; this is
   * the frame's.) `count` receives the number of lights that are on.
   */
  static int Complexity(vtkRenderer* ren, int& count);

  /**
   * The lights of LightComplexity 2 and 3 (shade_vtk_lights.glsl): their colours times
   * intensity, directions, positions, attenuation and cones in eye coordinates, and VTK's
   * texture -> eye matrices; a piece of a larger whole (`wholeExtent`, else null) turns its
   * gradients into normals as the whole does.
   */
  static void SetSceneLightUniforms(vtkShaderProgram* program,
    vtkRenderer* ren,
    vtkImageData* image,
    const vtkRayMarchRaySetup& rays,
    int complexity,
    const int* wholeExtent = nullptr);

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
   * `wholeExtent`, for a piece of a larger whole: the step is the whole's voxel. With
   * `vtkNormal` the headlight's normal is VTK 9.1's (each axis's difference over the spacing,
   * not over the taps' distance: N / (N - 1) times the axis's derivative), else the gradient's.
   */
  static void SetGradientUniforms(vtkShaderProgram* program,
    vtkImageData* image,
    double gradientStep,
    bool magnitudeScale,
    const int* wholeExtent = nullptr,
    bool vtkNormal = false);
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchLighting.h
