#include "vtkRayMarchNoiseTexture.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <random>

//------------------------------------------------------------------------------
std::vector<float> vtkRayMarchNoiseTexture::WhiteNoise(int size, unsigned int seed)
{
  std::mt19937 generator(seed);
  std::vector<float> values(static_cast<size_t>(size) * size);
  for (float& v : values)
  {
    // 24 random bits: uniform on [0, 1) and exactly representable as float.
    v = static_cast<float>(generator() >> 8) / 16777216.0f;
  }
  return values;
}

//------------------------------------------------------------------------------
vtkRayMarchNoiseTexture::vtkRayMarchNoiseTexture() = default;
vtkRayMarchNoiseTexture::~vtkRayMarchNoiseTexture() = default;

//------------------------------------------------------------------------------
void vtkRayMarchNoiseTexture::Update(vtkOpenGLRenderWindow* window)
{
  if (this->Texture && this->Texture->GetContext() == window && this->Texture->GetHandle() != 0)
  {
    return;
  }
  if (this->Texture && this->Texture->GetContext())
  {
    this->Texture->ReleaseGraphicsResources(this->Texture->GetContext());
  }
  this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  this->Texture->SetContext(window);
  std::vector<float> values = WhiteNoise(Size);
  this->Texture->SetInternalFormat(GL_R32F);
  this->Texture->SetWrapS(vtkTextureObject::Repeat);
  this->Texture->SetWrapT(vtkTextureObject::Repeat);
  this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->Texture->Create2DFromRaw(Size, Size, 1, VTK_FLOAT, values.data());
}

//------------------------------------------------------------------------------
void vtkRayMarchNoiseTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkRayMarchNoiseTexture::GetTexture() const
{
  return this->Texture;
}
