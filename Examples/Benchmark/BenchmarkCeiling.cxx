// raymarch-benchmark's ceiling: millions of samples per second of our mapper (cheapest and
// shaded) against a minimal GLSL ray marcher (MinimalMarcher) in the same context.

#include "BenchmarkBench.h"

#include "vtkRayMarchRaySetup.h"
#include "vtkRayMarchVolumeMapper.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkPointData.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace raymarchBenchmark
{
namespace
{
//------------------------------------------------------------------------------
// Ceiling: samples per second of our mapper in its cheapest and its shaded configuration
// against a minimal ray marcher with the same ray set-up, the same sample positions and the
// same 32-bit float 3D texture, drawn with VTK's shader cache in the same context, both timed
// as bare draw calls into the same framebuffer object.
const char* const MinimalVertexShader = R"(//VTK::System::Dec
in vec2 vertexNDC;
void main()
{
  gl_Position = vec4(vertexNDC, 0.0, 1.0);
}
)";

// Samples at tEnter + (1 + i) step while inside the box, as our mapper; first-order
// grayscale compositing; no jitter, clipping, depth or early termination. With
// MINIMAL_SHADED, 6-tap central differences and a diffuse headlight per sample.
const char* const MinimalFragmentShader = R"(//VTK::System::Dec
//VTK::Output::Dec
uniform mat4 in_ndcToTC;
uniform mat3 in_tcToMC;
uniform vec4 in_viewport;
uniform vec3 in_boxMinTC;
uniform vec3 in_boxMaxTC;
uniform float in_sampleDistance;
uniform float in_weight;
uniform int in_maxSamples;
uniform vec3 in_gradientStepTC;
uniform vec3 in_lightTC;
uniform sampler3D in_volume;
void main()
{
  vec2 ndc = 2.0 * (gl_FragCoord.xy - in_viewport.xy) / in_viewport.zw - 1.0;
  vec4 nearTC = in_ndcToTC * vec4(ndc, -1.0, 1.0);
  vec4 farTC = in_ndcToTC * vec4(ndc, 1.0, 1.0);
  vec3 origin = nearTC.xyz / nearTC.w;
  vec3 segment = farTC.xyz / farTC.w - origin;
  float lengthMC = length(in_tcToMC * segment);
  vec3 dir = segment / lengthMC;
  vec3 safeDir = mix(dir, vec3(1e-30), lessThan(abs(dir), vec3(1e-30)));
  vec3 t0 = (in_boxMinTC - origin) / safeDir;
  vec3 t1 = (in_boxMaxTC - origin) / safeDir;
  vec3 tn = min(t0, t1);
  vec3 tf = max(t0, t1);
  float tEnter = max(max(tn.x, tn.y), tn.z);
  float tExit = min(min(tf.x, tf.y), tf.z);
  if (tEnter > tExit)
  {
    discard;
  }
  vec4 acc = vec4(0.0);
  float t = tEnter + in_sampleDistance;
  for (int i = 0; i < in_maxSamples && t <= tExit; ++i)
  {
    vec3 p = origin + t * dir;
    float d = texture(in_volume, p).r;
#ifdef MINIMAL_SHADED
    vec3 g = vec3(
      texture(in_volume, p + vec3(in_gradientStepTC.x, 0, 0)).r -
        texture(in_volume, p - vec3(in_gradientStepTC.x, 0, 0)).r,
      texture(in_volume, p + vec3(0, in_gradientStepTC.y, 0)).r -
        texture(in_volume, p - vec3(0, in_gradientStepTC.y, 0)).r,
      texture(in_volume, p + vec3(0, 0, in_gradientStepTC.z)).r -
        texture(in_volume, p - vec3(0, 0, in_gradientStepTC.z)).r);
    float len = length(g);
    float lit = len > 0.0 ? abs(dot(g / len, in_lightTC)) : 0.0;
    float w = min(in_weight * d, 1.0);
    acc += (1.0 - acc.a) * w * vec4(vec3(d * lit), 1.0);
#else
    float w = min(in_weight * d, 1.0);
    acc += (1.0 - acc.a) * w * vec4(vec3(d), 1.0);
#endif
    t += in_sampleDistance;
  }
  gl_FragData[0] = acc;
}
)";

struct MinimalMarcher
{
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> Quad;
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  vtkShaderProgram* BoundTo = nullptr;

  void Upload(vtkOpenGLRenderWindow* gl, vtkImageData* image)
  {
    int dims[3];
    image->GetDimensions(dims);
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    double range[2];
    scalars->GetRange(range, 0);
    const double width = range[1] > range[0] ? range[1] - range[0] : 1.0;
    std::vector<float> density(static_cast<size_t>(scalars->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    {
      density[i] = static_cast<float>((scalars->GetComponent(i, 0) - range[0]) / width);
    }
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Texture->SetContext(gl);
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
    this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
    this->Texture->SetInternalFormat(GL_R32F);
    this->Texture->SetFormat(GL_RED);
    this->Texture->SetDataType(GL_FLOAT);
    this->Texture->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_FLOAT, density.data());
  }

  void Draw(vtkOpenGLRenderWindow* gl,
    vtkRenderer* ren,
    vtkVolume* volume,
    vtkImageData* image,
    double sampleDistance,
    double weight,
    bool shaded)
  {
    std::string fs = MinimalFragmentShader;
    if (shaded)
    {
      fs.insert(fs.find("uniform mat4"), "#define MINIMAL_SHADED\n");
    }
    vtkShaderProgram* program =
      gl->GetShaderCache()->ReadyShaderProgram(MinimalVertexShader, fs.c_str(), "");
    if (!program)
    {
      throw std::runtime_error("the minimal ray marcher did not compile");
    }
    vtkRayMarchRaySetup rays;
    rays.Compute(
      image, volume->GetMatrix(), ren->GetActiveCamera(), ren->GetTiledAspectRatio(), nullptr);
    int width, height, x0, y0;
    ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
    float ndcToTC[16], tcToMC[9];
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        ndcToTC[c * 4 + r] = static_cast<float>(rays.NDCToTC[4 * r + c]);
      }
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        tcToMC[c * 3 + r] = static_cast<float>(rays.TCToMC[3 * r + c]);
      }
    }
    program->SetUniformMatrix4x4("in_ndcToTC", ndcToTC);
    program->SetUniformMatrix3x3("in_tcToMC", tcToMC);
    const float viewport[4] = { static_cast<float>(x0),
      static_cast<float>(y0),
      static_cast<float>(width),
      static_cast<float>(height) };
    program->SetUniform4f("in_viewport", viewport);
    program->SetUniform3f("in_boxMinTC", rays.BoxMinTC.data());
    program->SetUniform3f("in_boxMaxTC", rays.BoxMaxTC.data());
    program->SetUniformf("in_sampleDistance", static_cast<float>(sampleDistance));
    program->SetUniformf("in_weight", static_cast<float>(weight));
    program->SetUniformi("in_maxSamples", vtkRayMarchVolumeMapper::HardSampleLimit);
    int dims[3];
    image->GetDimensions(dims);
    const float gradientStepTC[3] = { 1.0f / dims[0], 1.0f / dims[1], 1.0f / dims[2] };
    program->SetUniform3f("in_gradientStepTC", gradientStepTC);
    const double* eye = rays.CameraPositionTC.data();
    double toEye[3] = { eye[0] - 0.5, eye[1] - 0.5, eye[2] - 0.5 };
    vtkMath::Normalize(toEye);
    const float light[3] = {
      static_cast<float>(toEye[0]), static_cast<float>(toEye[1]), static_cast<float>(toEye[2])
    };
    program->SetUniform3f("in_lightTC", light);
    this->Texture->Activate();
    program->SetUniformi("in_volume", this->Texture->GetTextureUnit());

    if (!this->Quad)
    {
      this->Quad = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
      this->Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
      this->Buffer->SetType(vtkOpenGLBufferObject::ArrayBuffer);
    }
    const float xa = static_cast<float>(rays.ScreenRectNDC[0]);
    const float ya = static_cast<float>(rays.ScreenRectNDC[1]);
    const float xb = static_cast<float>(rays.ScreenRectNDC[2]);
    const float yb = static_cast<float>(rays.ScreenRectNDC[3]);
    const float quad[12] = { xa, ya, xb, ya, xb, yb, xa, ya, xb, yb, xa, yb };
    this->Quad->Bind();
    this->Buffer->Upload(quad, 12, vtkOpenGLBufferObject::ArrayBuffer);
    if (this->BoundTo != program)
    {
      this->Quad->ReleaseGraphicsResources();
      this->Quad->Bind();
      this->Quad->AddAttributeArray(
        program, this->Buffer, "vertexNDC", 0, 2 * sizeof(float), VTK_FLOAT, 2, false);
      this->BoundTo = program;
    }
    vtkOpenGLState* state = gl->GetState();
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    this->Quad->Release();
    this->Texture->Deactivate();
  }

  void Release(vtkWindow* window)
  {
    if (this->Texture)
    {
      this->Texture->ReleaseGraphicsResources(window);
    }
    if (this->Quad)
    {
      this->Quad->ReleaseGraphicsResources();
    }
    if (this->Buffer)
    {
      this->Buffer->ReleaseGraphicsResources();
    }
  }
};
} // namespace

void RunCeiling(Bench& bench, const Options& o, std::vector<Record>& records)
{
  const auto start = Clock::now();
  const int n = o.SweepPhantomSize;
  Scene scene = PhantomScene(n);
  scene.Name = "ceiling";
  // Float data: both marchers then read the same R32F texture.
  scene.Image = Phantom(n, VTK_FLOAT);
  // A weak medium (unit distance 1000 voxels): no ray reaches the early termination.
  scene.Property->SetScalarOpacityUnitDistance(1000.0);
  const double sampleDistance = 0.5; // physical units: 1/2 voxel (the phantom's spacing is 1)
  bench.Window->SetSize(o.Image, o.Image);
  bench.SetScene(scene);
  bench.Ours->SetClassification(vtkRayMarchVolumeMapper::GRAYSCALE);
  bench.Ours->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER);
  // Every sample, as the minimal marcher takes them: skipping (on by default) would leap the
  // phantom's air and count samples not taken.
  bench.Ours->SetEmptySpaceSkipping(false);
  bench.Ours->SetSampleDistance(sampleDistance);
  bench.Ours->SetUseJittering(0);
  bench.Show(true);
  bench.Window->Render();

  // Samples per frame: floor(L / step) per pixel, L the ray's length in the box.
  const Reference lengths =
    RenderReference(bench, scene, 8.0, 1.0, vtkRayMarchReferenceRenderer::GRAYSCALE);
  double samples = 0.0;
  for (double length : lengths.Lengths)
  {
    samples += length > 0.0 ? std::floor(length / sampleDistance) : 0.0;
  }
  std::cout << "\n== ceiling: phantom " << n << "^3 (float), " << o.Image << "x" << o.Image
            << ", step 1/2 voxel, " << Fixed(samples / 1e6, 2) << " M samples a frame\n";

  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(bench.Window);
  gl->MakeCurrent();
  MinimalMarcher minimal;
  minimal.Upload(gl, scene.Image);
  const int* size = bench.Window->GetSize();
  vtkNew<vtkOpenGLFramebufferObject> target;
  target->SetContext(gl);
  vtkOpenGLState* state = gl->GetState();
  state->PushFramebufferBindings();
  target->PopulateFramebuffer(size[0], size[1], true, 1, VTK_UNSIGNED_CHAR, true, 32, 0);
  target->Bind();
  target->ActivateDrawBuffer(0);
  state->vtkglViewport(0, 0, size[0], size[1]);

  const double weight = sampleDistance / 1000.0;
  auto drawOnce = [&](int which, bool shaded) -> double
  {
    state->vtkglClearColor(0, 0, 0, 0);
    state->vtkglClearDepth(1.0);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
    const auto t0 = Clock::now();
    if (which == 0)
    {
      scene.Property->SetShade(0, shaded ? 1 : 0);
      bench.Ours->Render(bench.Renderer, bench.VolumeOurs);
    }
    else
    {
      minimal.Draw(
        gl, bench.Renderer, bench.VolumeOurs, scene.Image, sampleDistance, weight, shaded);
    }
    glFinish();
    return 1000.0 * Seconds(t0);
  };
  for (bool shaded : { false, true })
  {
    drawOnce(0, shaded); // warm-up: compile both shaders
    drawOnce(1, shaded);
    std::vector<double> a, b;
    for (int i = 0; i < std::max(3 * o.Frames, 9); ++i) // cheap: many frames, alternating
    {
      a.push_back(drawOnce(0, shaded));
      b.push_back(drawOnce(1, shaded));
    }
    for (int m = 0; m < 2; ++m)
    {
      Record r;
      r.Kind = "ceiling";
      r.Scene = shaded ? "ceiling-shaded" : "ceiling";
      r.Mapper = m == 0 ? "raymarch" : "minimal";
      r.Series = m == 0
        ? (shaded ? "ours grayscale first-order, shaded (VTK Phong)" : "ours grayscale first-order")
        : (shaded ? "minimal + 6-tap gradient, diffuse" : "minimal");
      r.Compositing = "first-order";
      r.SampleDistanceInVoxels = sampleDistance; // spacing 1
      r.SampleDistance = sampleDistance;
      r.VolumeSize = n;
      r.ImageSize = o.Image;
      r.Frames = static_cast<int>(a.size());
      const std::vector<double>& t = m == 0 ? a : b;
      r.MedianMs = Median(t);
      r.MinMs = *std::min_element(t.begin(), t.end());
      r.MaxMs = *std::max_element(t.begin(), t.end());
      r.Samples = samples;
      r.MSamplesPerSecond = samples / (r.MedianMs * 1e-3) / 1e6;
      r.RatioToVTK = NaN;
      records.push_back(r);
      std::cout << "   " << std::left << std::setw(48) << r.Series << std::right << std::setw(8)
                << Fixed(r.MedianMs, 1) << " ms  " << std::setw(7) << Fixed(r.MSamplesPerSecond, 1)
                << " M samples/s\n";
    }
  }
  scene.Property->SetShade(0, 0);
  state->PopFramebufferBindings();
  minimal.Release(bench.Window);
  bench.Ours->SetClassification(vtkRayMarchVolumeMapper::TRANSFER_FUNCTION);
  bench.Ours->SetCompositing(vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
  bench.Ours->SetEmptySpaceSkipping(true); // the mapper's default again
  std::cout << "   (ceiling: " << Fixed(Seconds(start), 0) << " s)\n";
}
} // namespace raymarchBenchmark
