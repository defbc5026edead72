#include "RayMarchTestUtilities.h"

#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchReferenceRenderer.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkWindowToImageFilter.h"
#include "vtk_glew.h"
#include "vtksys/SystemTools.hxx"

#include <cstdlib>

namespace raymarch_test
{
vtkSmartPointer<vtkImageData> Phantom(int nx, int ny, int nz, int type)
{
  vtkNew<vtkRayMarchPhantomSource> source;
  source->SetDimensions(nx, ny, nz);
  source->SetOutputScalarType(type);
  source->Update();
  vtkSmartPointer<vtkImageData> image = source->GetOutput();
  return image;
}

vtkSmartPointer<vtkImageData> Phantom(int n, int type)
{
  return Phantom(n, n, n, type);
}

Messages::Messages(vtkObject* object)
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void* data)
    {
      auto* self = static_cast<Messages*>(client);
      const std::string text = data ? static_cast<const char*>(data) : "";
      (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings) += text + "\n";
    });
  object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  object->AddObserver(vtkCommand::WarningEvent, this->Callback);
}

size_t Messages::Count(const std::string& text, const std::string& what)
{
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
  {
    ++n;
  }
  return n;
}

void Messages::Clear()
{
  this->Errors.clear();
  this->Warnings.clear();
}

vtkSmartPointer<vtkImageData> ShelledBlock(int n, double inside)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const bool shell = i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1;
        image->SetScalarComponentFromDouble(i, j, k, 0, shell ? 0.0 : inside);
      }
    }
  }
  return image;
}

vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

unsigned int DrainGLErrors()
{
  unsigned int first = GL_NO_ERROR;
  for (int i = 0; i < 32; ++i)
  {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR)
    {
      break;
    }
    if (first == GL_NO_ERROR)
    {
      first = e;
    }
  }
  return first;
}

std::vector<float> RenderVolumeToFloat(vtkRenderWindow* window,
  vtkRenderer* renderer,
  vtkVolume* volume,
  std::vector<float>* depth,
  unsigned int* glError)
{
  window->Render(); // a context, a camera clipping range
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  const int* size = window->GetSize();
  std::vector<float> pixels(4 * static_cast<size_t>(size[0]) * size[1], -1.0f);
  if (!gl)
  {
    if (glError)
    {
      *glError = GL_INVALID_OPERATION;
    }
    return pixels;
  }
  gl->MakeCurrent();
  unsigned int error = DrainGLErrors(); // raised by the window's render
  vtkOpenGLState* state = gl->GetState();
  state->PushFramebufferBindings();
  vtkNew<vtkOpenGLFramebufferObject> target;
  target->SetContext(gl);
  target->PopulateFramebuffer(size[0], size[1], true, 1, VTK_FLOAT, true, 32, 0);
  target->Bind();
  target->ActivateDrawBuffer(0);
  target->ActivateReadBuffer(0);
  state->vtkglViewport(0, 0, size[0], size[1]);
  state->vtkglClearColor(0, 0, 0, 0);
  state->vtkglClearDepth(1.0);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  DrainGLErrors(); // the framebuffer's set-up is not the mapper's
  volume->GetMapper()->Render(renderer, volume);
  const unsigned int mapperError = DrainGLErrors();
  error = error != GL_NO_ERROR ? error : mapperError;
  glReadPixels(0, 0, size[0], size[1], GL_RGBA, GL_FLOAT, pixels.data());
  if (depth)
  {
    depth->assign(static_cast<size_t>(size[0]) * size[1], -1.0f);
    glReadPixels(0, 0, size[0], size[1], GL_DEPTH_COMPONENT, GL_FLOAT, depth->data());
  }
  state->PopFramebufferBindings();
  DrainGLErrors();
  if (glError)
  {
    *glError = error;
  }
  return pixels;
}

bool WritePNG(vtkImageData* image, const std::string& path)
{
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  return writer->GetErrorCode() == 0;
}

std::string OutputDirectory()
{
  const char* env = std::getenv("RAYMARCH_TEST_OUTPUT");
  std::string dir = env && *env ? env : ".";
  vtksys::SystemTools::MakeDirectory(dir);
  return dir;
}

std::string SharedTrunkCT()
{
  const char* env = std::getenv("RAYMARCH_SHARED_DATA");
  std::string dir = env && *env ? env : RAYMARCH_SHARED_DATA_DIR;
  std::string path = dir + "/ct-trunk-totalsegmentator.nii.gz";
  return vtksys::SystemTools::FileExists(path, true) ? path : std::string();
}

//------------------------------------------------------------------------------
std::vector<float> ReferenceRGBA(vtkRayMarchReferenceRenderer* reference,
  vtkImageData* image,
  vtkVolumeProperty* property,
  vtkRenderer* renderer,
  vtkVolume* volume,
  int size)
{
  reference->SetInputData(image);
  reference->SetProperty(property);
  reference->SetCamera(renderer->GetActiveCamera());
  reference->SetVolumeMatrix(volume->GetMatrix());
  reference->SetImageSize(size, size);
  reference->SetAspect(1.0);
  return reference->Render() ? reference->GetRGBA() : std::vector<float>();
}
} // namespace raymarch_test
