// Stability family "soak": 1000 frames of 48 x 48 with the parameters changing every frame
// (step, classification, compositing, jitter, clipping planes, isosurface or composite,
// shading, gradient step, transfer function, camera, the data itself, the window's size).
// Between frame 100 (every shader variant compiled, every object made) and frame 1000 neither
// the process's resident anonymous memory nor the number of OpenGL objects may grow, no frame may
// raise an OpenGL error, and the mapper uploads only what changed.
#include "TestStabilityCommon.h"

#include "vtkTextureUnitManager.h"

#include <chrono>
#include <fstream>
#include <malloc.h>
#include <set>
#include <string>

using namespace stability;

namespace
{
// The process's resident memory, bytes (/proc/self/status), taken after the allocator has
// given back the free memory it keeps (malloc_trim): Anonymous, what the process allocated
// and holds (a leak grows it), and File, the pages of its libraries' files that are
// resident (they come and go as code runs and the page cache is reclaimed; no leak grows
// them). The soak bounds the first and reports both: the whole resident size once grew by
// 9.8 MiB between frames 100 and 1000 in two loaded suite runs of ~seven (0.3 MiB in 20
// runs of its own, 4 at a time), without more GL objects; which part grew was not seen.
struct Resident
{
  double Anonymous = 0.0;
  double File = 0.0;

  static Resident Now()
  {
    malloc_trim(0);
    Resident r;
    std::ifstream status("/proc/self/status");
    std::string key;
    double kiB = 0.0;
    while (status >> key)
    {
      if (key == "RssAnon:" && status >> kiB)
      {
        r.Anonymous = 1024.0 * kiB;
      }
      else if (key == "RssFile:" && status >> kiB)
      {
        r.File = 1024.0 * kiB;
      }
    }
    return r;
  }
};

// OpenGL objects alive in the current context, counted by handle over [1, 4096].
struct GLObjects
{
  int Textures = 0, Buffers = 0, VertexArrays = 0, Framebuffers = 0, Renderbuffers = 0,
      Programs = 0, Shaders = 0, TextureUnits = 0;

  static GLObjects Count(vtkRenderWindow* window)
  {
    window->MakeCurrent();
    GLObjects n;
    for (GLuint h = 1; h <= 4096; ++h)
    {
      n.Textures += glIsTexture(h) == GL_TRUE;
      n.Buffers += glIsBuffer(h) == GL_TRUE;
      n.VertexArrays += glIsVertexArray(h) == GL_TRUE;
      n.Framebuffers += glIsFramebuffer(h) == GL_TRUE;
      n.Renderbuffers += glIsRenderbuffer(h) == GL_TRUE;
      n.Programs += glIsProgram(h) == GL_TRUE;
      n.Shaders += glIsShader(h) == GL_TRUE;
    }
    auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
    vtkTextureUnitManager* units = gl->GetTextureUnitManager();
    for (int u = 0; u < units->GetNumberOfTextureUnits(); ++u)
    {
      n.TextureUnits += units->IsAllocated(u);
    }
    DrainGLErrors();
    return n;
  }

  std::string Text() const
  {
    return "textures " + std::to_string(this->Textures) + ", buffers " +
      std::to_string(this->Buffers) + ", vertex arrays " + std::to_string(this->VertexArrays) +
      ", framebuffers " + std::to_string(this->Framebuffers) + ", renderbuffers " +
      std::to_string(this->Renderbuffers) + ", programs " + std::to_string(this->Programs) +
      ", shaders " + std::to_string(this->Shaders) + ", texture units in use " +
      std::to_string(this->TextureUnits);
  }
};

// A small deterministic generator (no dependence on the library's).
struct Random
{
  unsigned long long State = 0x9E3779B97F4A7C15ull;
  double Next()
  {
    this->State = this->State * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(this->State >> 11) / 9007199254740992.0;
  }
};
}

TEST(Soak, ThousandChangingFramesDoNotGrow)
{
  auto first = Phantom(32);
  auto second = Phantom(20, 24, 28, VTK_UNSIGNED_CHAR);
  Scene scene(first, 48);
  const double* range = first->GetScalarRange();
  scene.Ramp(range, 0.2);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, range[0] + 0.4 * (range[1] - range[0]));
  vtkNew<vtkFloatArray> table;
  table->SetNumberOfComponents(4);
  for (int i = 0; i < 16; ++i)
  {
    const float v = i / 15.0f;
    const float rgba[4] = { 1.0f, v, 0.5f, 0.3f * v };
    table->InsertNextTypedTuple(rgba);
  }
  scene.Mapper->SetLookupTable(table);
  vtkNew<vtkPlane> a, b;
  // Twelve feature combinations (so twelve shader variants at most), cycled; continuous
  // parameters change every frame.
  struct Variant
  {
    int Classification, Compositing, Jitter, Planes, Wedge, Blend, Shade;
  };
  const Variant variants[] = { { 0, 0, 0, 0, 0, 0, 0 },
    { 1, 1, 1, 1, 0, 0, 0 },
    { 2, 0, 0, 2, 0, 0, 1 },
    { 0, 1, 1, 2, 1, 0, 0 },
    { 0, 0, 0, 0, 0, 1, 1 },
    { 1, 0, 1, 1, 0, 2, 0 },
    { 2, 1, 0, 0, 0, 0, 0 },
    { 0, 0, 1, 1, 0, 1, 0 },
    { 1, 1, 0, 2, 1, 0, 1 },
    { 2, 0, 1, 0, 0, 2, 1 },
    { 0, 1, 0, 1, 0, 0, 1 },
    { 1, 0, 0, 0, 0, 1, 1 } };
  // What the window holds without the volume: the baseline the mapper must return to.
  scene.Volume->VisibilityOff();
  scene.Window->Render();
  const GLObjects baseline = GLObjects::Count(scene.Window);
  scene.Volume->VisibilityOn();
  Random random;
  GLObjects at100;
  Resident rss100;
  int dataChanges = 0, glErrors = 0, unbounded = 0;
  // Each shader variant the loop draws, and how many first appeared after frame 100: the
  // random steps and functions move AutomaticEmptySpaceSkipping's choice (E B / step), so a
  // variant can first be drawn late; each such variant accounts for one program, no more.
  std::set<std::string> variantsSeen;
  int variantsAfter100 = 0;
  unsigned int firstError = GL_NO_ERROR;
  const auto start = std::chrono::steady_clock::now();
  for (int frame = 0; frame < 1000; ++frame)
  {
    const Variant& v = variants[frame % 12];
    vtkRayMarchVolumeMapper* m = scene.Mapper;
    m->SetClassification(v.Classification);
    m->SetCompositing(v.Compositing);
    m->SetUseJittering(v.Jitter);
    m->SetJitterNoise(
      frame % 5 == 0 ? vtkRayMarchVolumeMapper::WHITE_NOISE : vtkRayMarchVolumeMapper::BLUE_NOISE);
    m->SetJitterRotation(random.Next());
    m->SetSampleDistance(0.3 + 2.7 * random.Next());
    m->SetGradientStep(0.01 + 2.0 * random.Next());
    m->SetBlendMode(
      v.Blend == 0 ? vtkVolumeMapper::COMPOSITE_BLEND : vtkVolumeMapper::ISOSURFACE_BLEND);
    m->SetIsoSurfaceModel(v.Blend == 2 ? vtkRayMarchVolumeMapper::LAB_ISOSURFACE
                                       : vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
    scene.Property->SetShade(v.Shade);
    m->RemoveAllClippingPlanes();
    m->SetClipMode(
      v.Wedge ? vtkRayMarchVolumeMapper::CLIP_WEDGE : vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
    a->SetOrigin(8 + 16 * random.Next(), 16, 16);
    a->SetNormal(1, random.Next() - 0.5, 0.2);
    b->SetOrigin(16, 8 + 16 * random.Next(), 16);
    b->SetNormal(random.Next() - 0.5, -1, 0.3);
    if (v.Planes > 0)
    {
      m->AddClippingPlane(a);
    }
    if (v.Planes > 1)
    {
      m->AddClippingPlane(b);
    }
    // The transfer function and the iso value move every frame (the table is rebuilt).
    scene.Opacity->RemoveAllPoints();
    scene.Opacity->AddPoint(range[0], 0.0);
    scene.Opacity->AddPoint(range[0] + (0.1 + 0.3 * random.Next()) * (range[1] - range[0]), 0.05);
    scene.Opacity->AddPoint(range[1], 0.1 + 0.3 * random.Next());
    scene.Property->GetIsoSurfaceValues()->SetValue(
      0, range[0] + (0.3 + 0.4 * random.Next()) * (range[1] - range[0]));
    // The data: another image every 50 frames, the same one modified every 10.
    if (frame % 50 == 0)
    {
      m->SetInputData((frame / 50) % 2 ? second.Get() : first.Get());
      ++dataChanges;
    }
    else if (frame % 10 == 0)
    {
      m->GetInput()->GetPointData()->GetScalars()->Modified();
      ++dataChanges;
    }
    // The window's size every 100 frames (the depth copy is reallocated).
    if (frame % 100 == 50)
    {
      scene.Window->SetSize(frame % 200 == 50 ? 40 : 48, frame % 200 == 50 ? 40 : 48);
    }
    scene.Renderer->GetActiveCamera()->Azimuth(7.0);
    scene.Renderer->GetActiveCamera()->Elevation(3.0 * (random.Next() - 0.5));
    scene.Renderer->GetActiveCamera()->OrthogonalizeViewUp();
    scene.Renderer->ResetCameraClippingRange();

    if (frame % 50 == 25)
    {
      // Now and then the float readback: bounded.
      const Frame f = scene.Float();
      unbounded += !Bounded(f);
      if (f.GLError != GL_NO_ERROR)
      {
        ++glErrors;
        firstError = firstError == GL_NO_ERROR ? f.GLError : firstError;
      }
    }
    else
    {
      scene.Window->Render();
      scene.Window->MakeCurrent();
      const unsigned int e = DrainGLErrors();
      if (e != GL_NO_ERROR)
      {
        ++glErrors;
        firstError = firstError == GL_NO_ERROR ? e : firstError;
      }
    }
    if (const char* source = scene.Mapper->GetLastFragmentShaderSource())
    {
      variantsAfter100 += variantsSeen.insert(source).second && frame > 100 ? 1 : 0;
    }
    if (frame == 100)
    {
      at100 = GLObjects::Count(scene.Window);
      rss100 = Resident::Now();
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const GLObjects at1000 = GLObjects::Count(scene.Window);
  const Resident rss1000 = Resident::Now();
  const double mib = 1024.0 * 1024.0;
  const double growth = (rss1000.Anonymous - rss100.Anonymous) / mib;
  Report("soak: 1000 frames in " + Fmt(seconds, 3) + " s; resident anonymous memory frame 100 " +
    Fmt(rss100.Anonymous / mib, 5) + " MiB, frame 1000 " + Fmt(rss1000.Anonymous / mib, 5) +
    " MiB (growth " + Fmt(growth, 3) + " MiB), resident file pages " + Fmt(rss100.File / mib, 5) +
    " -> " + Fmt(rss1000.File / mib, 5) + " MiB; GL objects at frame 100: " + at100.Text() +
    "; at frame 1000: " + at1000.Text() + "; uploads " +
    std::to_string(scene.Mapper->GetVolumeUploadCount()) + " for " + std::to_string(dataChanges) +
    " data changes, table builds " + std::to_string(scene.Mapper->GetTableBuildCount()) +
    "; shader variants " + std::to_string(variantsSeen.size()) + ", " +
    std::to_string(variantsAfter100) + " first drawn after frame 100");
  EXPECT_EQ(glErrors, 0) << "first OpenGL error " << firstError;
  EXPECT_EQ(unbounded, 0);
  EXPECT_EQ(scene.Log->Errors, "");
  EXPECT_LE(growth, 4.0) << "resident anonymous memory grew between frames 100 and 1000";
  EXPECT_EQ(at1000.Textures, at100.Textures);
  EXPECT_EQ(at1000.Buffers, at100.Buffers);
  EXPECT_EQ(at1000.VertexArrays, at100.VertexArrays);
  EXPECT_EQ(at1000.Framebuffers, at100.Framebuffers);
  EXPECT_EQ(at1000.Renderbuffers, at100.Renderbuffers);
  EXPECT_LE(variantsAfter100, 3) << "shader variants first drawn after frame 100";
  EXPECT_EQ(at1000.Programs, at100.Programs + variantsAfter100);
  EXPECT_EQ(at1000.Shaders, at100.Shaders + 2 * variantsAfter100);
  EXPECT_EQ(at1000.TextureUnits, at100.TextureUnits);
  EXPECT_EQ(scene.Mapper->GetVolumeUploadCount(), dataChanges);
  // Releasing the mapper frees its textures, buffers and vertex arrays: the window is back to
  // what it held without the volume (shader programs stay in the window's cache).
  scene.Mapper->ReleaseGraphicsResources(scene.Window);
  const GLObjects released = GLObjects::Count(scene.Window);
  EXPECT_LE(released.Textures, baseline.Textures);
  EXPECT_LE(released.Buffers, baseline.Buffers);
  EXPECT_LE(released.VertexArrays, baseline.VertexArrays);
  Report("without the volume: " + baseline.Text() +
    "; after ReleaseGraphicsResources: " + released.Text());
}
