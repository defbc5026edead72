#include "vtkRayMarchLighting.h"

#include "vtkRayMarchColumnMajor.h"
#include "vtkRayMarchRaySetup.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTransform.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
/// The points along axis `a` of the lattice the gradients are taken on: the whole's for a
/// piece of a larger whole (`wholeExtent`), else the image's own (`dims`).
double LatticePoints(const int dims[3], const int* wholeExtent, int a)
{
  return wholeExtent ? wholeExtent[2 * a + 1] - wholeExtent[2 * a] + 1.0
                     : static_cast<double>(dims[a]);
}

/// VTK 9.1's factor on axis `a` of its gradient: N / (N - 1) for the lattice's N points (1
/// for a single point). Its computeGradient divides the taps' difference by the spacing
/// (in_cellSpacing), though the taps lie 1 / (N - 1) of the texture, spacing N / (N - 1),
/// apart (in_cellStep).
double VTKGradientFactor(const int dims[3], const int* wholeExtent, int a)
{
  const double points = LatticePoints(dims, wholeExtent, a);
  return points > 1.0 ? points / (points - 1.0) : 1.0;
}
} // namespace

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
  bool magnitudeScale,
  const int* wholeExtent,
  bool vtkNormal)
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
    if (wholeExtent)
    {
      // A piece steps as the whole does: h N_w / (N_w - 1) texels, N_w the whole's points.
      const double wholePoints = LatticePoints(dims, wholeExtent, a);
      const double texels = gradientStep * wholePoints / std::max(wholePoints - 1.0, 1.0);
      stepTC[a] = static_cast<float>(texels / dims[a]);
      stepMC[a] = static_cast<float>(texels * std::abs(spacing[a]));
    }
  }
  program->SetUniform3f("in_gradientStepTC", stepTC);
  program->SetUniform3f("in_gradientStepMC", stepMC);
  // The headlight's normal from the texture-axes gradient: the direction matrix D, and for
  // VTK's normal D diag(VTKGradientFactor) (N_a the whole's points for a piece): each axis of
  // VTK's gradient is N / (N - 1) times the derivative, so its normal tilts toward the axes
  // with fewer points (a cube of N^3 points: not at all), as the scene lights'
  // in_gradientToEC takes it too.
  double factor[3];
  for (int a = 0; a < 3; ++a)
  {
    factor[a] = vtkNormal ? VTKGradientFactor(dims, wholeExtent, a) : 1.0;
  }
  const double* d = image->GetDirectionMatrix()->GetData();
  double direction[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction[3 * r + c] = d[3 * r + c] * factor[c];
    }
  }
  const auto axesToMC = vtkRayMarchColumnMajor<3>(direction);
  program->SetUniformMatrix3x3("in_textureAxesToMC", const_cast<float*>(axesToMC.data()));
  if (magnitudeScale)
  {
    // 4 s_mean N / (N - 1) per axis (gradient_opacity.glsl).
    const double mean = (std::abs(spacing[0]) + std::abs(spacing[1]) + std::abs(spacing[2])) / 3.0;
    float scale[3];
    for (int a = 0; a < 3; ++a)
    {
      scale[a] = static_cast<float>(4.0 * mean * VTKGradientFactor(dims, wholeExtent, a));
    }
    program->SetUniform3f("in_gradientMagnitudeScale", scale);
  }
}

//------------------------------------------------------------------------------
int vtkRayMarchLighting::Complexity(vtkRenderer* ren, int& count)
{
  int complexity = 0;
  count = 0;
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch() > 0)
    {
      ++count;
      complexity = std::max(complexity, 1);
    }
    if (complexity == 1 &&
      (count > 1 || light->GetIntensity() != 1.0 ||
        light->GetLightType() != VTK_LIGHT_TYPE_HEADLIGHT))
    {
      complexity = 2;
    }
    if (complexity < 3 && light->GetPositional())
    {
      complexity = 3;
    }
  }
  return complexity;
}

//------------------------------------------------------------------------------
void vtkRayMarchLighting::SetSceneLightUniforms(vtkShaderProgram* program,
  vtkRenderer* ren,
  vtkImageData* image,
  const vtkRayMarchRaySetup& rays,
  int complexity,
  const int* wholeExtent)
{
  // As vtkOpenGLGPUVolumeRayCastMapper::SetLightingShaderParameters: colours times intensity,
  // the direction of travel (focal point - position) and the position in eye coordinates.
  vtkTransform* view = ren->GetActiveCamera()->GetModelViewTransformObject();
  std::vector<float> ambient, diffuse, specular, direction, position, attenuation, cone, exponent;
  std::vector<int> positional;
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch() <= 0 ||
      static_cast<int>(positional.size()) == vtkRayMarchLighting::MaximumLights)
    {
      continue;
    }
    const double intensity = light->GetIntensity();
    for (int c = 0; c < 3; ++c)
    {
      ambient.push_back(static_cast<float>(light->GetAmbientColor()[c] * intensity));
      diffuse.push_back(static_cast<float>(light->GetDiffuseColor()[c] * intensity));
      specular.push_back(static_cast<float>(light->GetSpecularColor()[c] * intensity));
    }
    double travel[3];
    vtkMath::Subtract(light->GetTransformedFocalPoint(), light->GetTransformedPosition(), travel);
    vtkMath::Normalize(travel);
    const double* travelEC = view->TransformNormal(travel);
    direction.insert(direction.end(), travelEC, travelEC + 3);
    const double* positionEC = view->TransformPoint(light->GetTransformedPosition());
    position.insert(position.end(), positionEC, positionEC + 3);
    const double* a = light->GetAttenuationValues();
    attenuation.insert(attenuation.end(), a, a + 3);
    cone.push_back(static_cast<float>(light->GetConeAngle()));
    exponent.push_back(static_cast<float>(light->GetExponent()));
    positional.push_back(light->GetPositional());
  }
  const int count = static_cast<int>(positional.size());
  program->SetUniformi("in_lightCount", count);
  if (count == 0)
  {
    return;
  }
  auto vec3s = [](const std::vector<float>& v)
  { return reinterpret_cast<const float(*)[3]>(v.data()); };
  program->SetUniform3fv("in_lightAmbientColor", count, vec3s(ambient));
  program->SetUniform3fv("in_lightDiffuseColor", count, vec3s(diffuse));
  program->SetUniform3fv("in_lightSpecularColor", count, vec3s(specular));
  program->SetUniform3fv("in_lightDirectionEC", count, vec3s(direction));
  if (complexity >= 3)
  {
    program->SetUniform1iv("in_lightPositional", count, positional.data());
    program->SetUniform3fv("in_lightPositionEC", count, vec3s(position));
    program->SetUniform3fv("in_lightAttenuation", count, vec3s(attenuation));
    program->SetUniform1fv("in_lightConeAngle", count, cone.data());
    program->SetUniform1fv("in_lightExponent", count, exponent.data());
  }

  int dims[3];
  image->GetDimensions(dims);
  // VTK's texture -> eye matrix (its unadjusted texture matrix) for the sample's position.
  vtkMatrix4x4* worldToEye = ren->GetActiveCamera()->GetModelViewTransformMatrix();
  vtkRayMarchRaySetup::Matrix4 worldToEyeRows{};
  std::copy(&worldToEye->Element[0][0], &worldToEye->Element[0][0] + 16, worldToEyeRows.begin());
  const auto tcToEye = vtkRayMarchRaySetup::Multiply(worldToEyeRows, rays.VTKClipTCToWorld);
  if (complexity >= 3)
  {
    const auto tcToEyeColumns = vtkRayMarchColumnMajor<4>(tcToEye.data());
    program->SetUniformMatrix4x4("in_vtkTCToEC", const_cast<float*>(tcToEyeColumns.data()));
  }
  else
  {
    // VTK's view vector of a directional light is that of -p in its texture coordinates: a
    // piece takes the whole's, 2 p0 - p in its own TC, p0 the whole's TC origin there (the
    // whole's box [0.5 / N, 1 - 0.5 / N] in this piece's TC, extended by half a cell).
    vtkRayMarchRaySetup::Matrix4 mirror{};
    for (int i = 0; i < 4; ++i)
    {
      mirror[5 * i] = 1.0;
    }
    for (int a = 0; a < 3 && wholeExtent; ++a)
    {
      const double cells = std::max(LatticePoints(dims, wholeExtent, a) - 1.0, 1.0);
      const double low = rays.WholeBoxMinTC[a];
      const double origin = low - 0.5 * (rays.WholeBoxMaxTC[a] - low) / cells;
      mirror[4 * a + 3] = 2.0 * origin;
    }
    const auto mirrorToEye = vtkRayMarchRaySetup::Multiply(tcToEye, mirror);
    const auto columns = vtkRayMarchColumnMajor<4>(mirrorToEye.data());
    program->SetUniformMatrix4x4("in_vtkMirrorTCToEC", const_cast<float*>(columns.data()));
  }
  // What VTK 9.1 makes of a gradient g (vtkOpenGLGPUVolumeRayCastMapper BindTransformations):
  // its in_textureToEye is the camera's transposed key matrix (WCVC) times the texture ->
  // world matrix A, uploaded untransposed, so the shader holds (WCVC^T A)^T and its normal is
  //   N = normalize(A_linear^T E_linear g),   E the world -> eye matrix,
  // g = Delta_a / spacing_a (taps 1 / (N_a - 1) apart); the same direction as a rotated
  // normal only where A_linear is a multiple of a rotation (a cube of isotropic voxels).
  // Our texture-axes gradient is Delta_a (N_a - 1) / (2 spacing_a N_a) per axis (gradient.glsl,
  // h = 1): the columns of A_linear^T E_linear scaled by N_a / (N_a - 1). A piece of a larger
  // whole (or a brick) lights as the whole: A's columns over the whole's N_a - 1 cells, not
  // its own, and the whole's N_a.
  double wholeLinear[3][3]; // A_linear with the whole's columns
  double scale[3];
  for (int a = 0; a < 3; ++a)
  {
    const double wholeCells = std::max(LatticePoints(dims, wholeExtent, a) - 1.0, 1.0);
    const double ownCells = std::max(dims[a] - 1.0, 1.0);
    scale[a] = VTKGradientFactor(dims, wholeExtent, a);
    for (int k = 0; k < 3; ++k)
    {
      wholeLinear[k][a] = rays.VTKClipTCToWorld[4 * k + a] * wholeCells / ownCells;
    }
  }
  double gradientToEye[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      double sum = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        sum += wholeLinear[k][r] * worldToEyeRows[4 * k + c];
      }
      gradientToEye[3 * r + c] = sum * scale[c];
    }
  }
  const auto gradientColumns = vtkRayMarchColumnMajor<3>(gradientToEye);
  program->SetUniformMatrix3x3("in_gradientToEC", const_cast<float*>(gradientColumns.data()));
}
