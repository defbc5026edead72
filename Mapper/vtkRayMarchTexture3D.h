/**
 * @file    vtkRayMarchTexture3D.h
 * @brief   One 3D texture of the mapper's own (occupancy, precomputed gradients): created if
 *          need be, clamped to its edges, filtered as asked, uploaded byte-aligned.
 */
#ifndef vtkRayMarchTexture3D_h
#define vtkRayMarchTexture3D_h

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

/// Upload `data` (size[0] x size[1] x size[2] texels of `components` of VTK `type`) into
/// `texture` (created when null) as `internalFormat` / `format`, with `filter`
/// (vtkTextureObject::Linear or Nearest) and clamp-to-edge wrapping.
inline void vtkRayMarchUploadTexture3D(vtkOpenGLRenderWindow* window,
  vtkSmartPointer<vtkTextureObject>& texture,
  unsigned int internalFormat,
  unsigned int format,
  int filter,
  const int size[3],
  int components,
  int type,
  void* data)
{
  if (!texture)
  {
    texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  texture->SetContext(window);
  texture->SetInternalFormat(internalFormat);
  texture->SetFormat(format);
  texture->SetMinificationFilter(filter);
  texture->SetMagnificationFilter(filter);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  vtkOpenGLState* state = window->GetState();
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  texture->Create3DFromRaw(size[0], size[1], size[2], components, type, data);
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchTexture3D.h
