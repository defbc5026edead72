#include "vtkRayMarchLighting.h"

#include "vtkRayMarchColumnMajor.h"
#include "vtkRayMarchRaySetup.h"

#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkVolumeProperty.h"

#include <cmath>

//------------------------------------------------------------------------------
void vtkRayMarchLighting::SetUniforms(vtkShaderProgram* program,
  vtkRenderer* ren,
  vtkVolumeProperty* property,
  const vtkRayMarchRaySetup& rays)
{
  // The lighting model's coefficients (component 0), as VTK reads them.
  const float shading[4] = { static_cast<float>(property->GetAmbient(0)),
    static_cast<float>(property->GetDiffuse(0)),
    static_cast<float>(property->GetSpecular(0)),
    static_cast<float>(property->GetSpecularPower(0)) };
  program->SetUniform4f("in_shading", shading);
  // The headlight: the first light that is on (VTK's renderer makes one by default).
  float diffuse[3] = { 1, 1, 1 }, specular[3] = { 1, 1, 1 };
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      for (int c = 0; c < 3; ++c)
      {
        diffuse[c] = static_cast<float>(light->GetDiffuseColor()[c] * light->GetIntensity());
        specular[c] = static_cast<float>(light->GetSpecularColor()[c] * light->GetIntensity());
      }
      break;
    }
  }
  program->SetUniform3f("in_lightDiffuse", diffuse);
  program->SetUniform3f("in_lightSpecular", specular);
  program->SetUniformi("in_twoSidedLighting", ren->GetTwoSidedLighting());
  program->SetUniform3f("in_cameraPositionTC", rays.CameraPositionTC.data());
}

//------------------------------------------------------------------------------
void vtkRayMarchLighting::SetGradientUniforms(vtkShaderProgram* program,
  vtkImageData* image,
  double gradientStep,
  bool magnitudeScale)
{
  // Central differences: h voxels along each texture axis.
  int dims[3];
  image->GetDimensions(dims);
  const double* spacing = image->GetSpacing();
  float stepTC[3], stepMC[3];
  for (int a = 0; a < 3; ++a)
  {
    // VTK's "one voxel" is one cell of the point lattice, 1 / (N - 1) of the texture.
    const double cells = dims[a] > 1 ? dims[a] - 1 : 1;
    stepTC[a] = static_cast<float>(gradientStep / cells);
    stepMC[a] = static_cast<float>(gradientStep * std::abs(spacing[a]) * dims[a] / cells);
  }
  program->SetUniform3f("in_gradientStepTC", stepTC);
  program->SetUniform3f("in_gradientStepMC", stepMC);
  const double* direction = image->GetDirectionMatrix()->GetData();
  const auto axesToMC = vtkRayMarchColumnMajor<3>(direction);
  program->SetUniformMatrix3x3("in_textureAxesToMC", const_cast<float*>(axesToMC.data()));
  if (magnitudeScale)
  {
    // 4 s_mean N / (N - 1) per axis (gradient_opacity.glsl).
    const double mean = (std::abs(spacing[0]) + std::abs(spacing[1]) + std::abs(spacing[2])) / 3.0;
    float scale[3];
    for (int a = 0; a < 3; ++a)
    {
      const double cells = dims[a] > 1 ? dims[a] - 1 : 1;
      scale[a] = static_cast<float>(4.0 * mean * dims[a] / cells);
    }
    program->SetUniform3f("in_gradientMagnitudeScale", scale);
  }
}
