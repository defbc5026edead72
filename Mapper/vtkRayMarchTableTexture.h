/**
 * @file    vtkRayMarchTableTexture.h
 * @brief   What the mapper's lookup tables share about their one texture: filtered as the
 *          property interpolates, bound to a sampler uniform, released.
 */
#ifndef vtkRayMarchTableTexture_h
#define vtkRayMarchTableTexture_h

#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

/// Linear filtering when `property` interpolates linearly (VTK's tables follow it), else
/// nearest, for minification and magnification.
inline void vtkRayMarchFilterAsProperty(vtkTextureObject* texture, vtkVolumeProperty* property)
{
  const int filter = property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION
    ? vtkTextureObject::Linear
    : vtkTextureObject::Nearest;
  texture->SetMinificationFilter(filter);
  texture->SetMagnificationFilter(filter);
}

/// Activate `texture` and set the sampler uniform `name` to its unit.
inline void vtkRayMarchBindTable(vtkTextureObject* texture,
  vtkShaderProgram* program,
  const char* name)
{
  texture->Activate();
  program->SetUniformi(name, texture->GetTextureUnit());
}

/// Release `texture`'s OpenGL resources (a null texture has none).
inline void vtkRayMarchReleaseTable(const vtkSmartPointer<vtkTextureObject>& texture,
  vtkWindow* window)
{
  if (texture)
  {
    texture->ReleaseGraphicsResources(window);
  }
}

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchTableTexture.h
