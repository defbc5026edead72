#include "vtkRayMarchNoiseTexture.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPerlinNoise.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
// Void-and-cluster on a torus (Ulichney 1993). The "energy" of a pixel is the sum, over the
// pixels that are on, of exp(-r^2 / (2 sigma^2)) with r the toroidal distance; the tightest
// cluster is the "on" pixel of highest energy, the largest void the "off" pixel of lowest.
class VoidAndCluster
{
public:
  explicit VoidAndCluster(int size)
    : N(size)
    , Kernel(static_cast<size_t>(size) * size)
    , Energy(static_cast<size_t>(size) * size, 0.0)
    , On(static_cast<size_t>(size) * size, false)
  {
    const double sigma = 1.5;
    for (int dy = 0; dy < size; ++dy)
    {
      for (int dx = 0; dx < size; ++dx)
      {
        const int wx = std::min(dx, size - dx), wy = std::min(dy, size - dy);
        this->Kernel[dy * size + dx] = std::exp(-(wx * wx + wy * wy) / (2 * sigma * sigma));
      }
    }
  }

  void Set(int p, bool on)
  {
    if (this->On[p] == on)
    {
      return;
    }
    this->On[p] = on;
    const double sign = on ? 1.0 : -1.0;
    const int px = p % this->N, py = p / this->N;
    for (int y = 0; y < this->N; ++y)
    {
      const int dy = (y - py + this->N) % this->N;
      for (int x = 0; x < this->N; ++x)
      {
        const int dx = (x - px + this->N) % this->N;
        this->Energy[y * this->N + x] += sign * this->Kernel[dy * this->N + dx];
      }
    }
  }

  // The "on" pixel of highest energy (tightest cluster), or "off" of lowest (largest void).
  int Extreme(bool on) const
  {
    int best = -1;
    for (int p = 0; p < this->N * this->N; ++p)
    {
      if (this->On[p] != on)
      {
        continue;
      }
      if (best < 0 ||
        (on ? this->Energy[p] > this->Energy[best] : this->Energy[p] < this->Energy[best]))
      {
        best = p;
      }
    }
    return best;
  }

  bool IsOn(int p) const { return this->On[p]; }

private:
  int N;
  std::vector<double> Kernel;
  std::vector<double> Energy;
  std::vector<bool> On;
};
}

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
std::vector<float> vtkRayMarchNoiseTexture::BlueNoise(int size)
{
  const int n = size * size;
  std::vector<int> rank(static_cast<size_t>(n), -1);

  // 1. Initial binary pattern: 10% of the pixels, at fixed random places, then relaxed by
  //    moving the tightest cluster into the largest void until that changes nothing.
  VoidAndCluster pattern(size);
  std::mt19937 generator(12345u);
  const int initial = std::max(1, n / 10);
  for (int placed = 0; placed < initial;)
  {
    const int p = static_cast<int>(generator() % static_cast<unsigned>(n));
    if (!pattern.IsOn(p))
    {
      pattern.Set(p, true);
      ++placed;
    }
  }
  for (int iteration = 0; iteration < 4 * n; ++iteration)
  {
    const int cluster = pattern.Extreme(true);
    pattern.Set(cluster, false);
    const int voidPixel = pattern.Extreme(false);
    pattern.Set(voidPixel, true);
    if (voidPixel == cluster)
    {
      break;
    }
  }

  // 2. Ranks below `initial`: remove the tightest cluster one by one from a copy.
  VoidAndCluster removing = pattern;
  for (int r = initial - 1; r >= 0; --r)
  {
    const int cluster = removing.Extreme(true);
    removing.Set(cluster, false);
    rank[cluster] = r;
  }
  // 3. Ranks from `initial` on: fill the largest void one by one.
  VoidAndCluster filling = pattern;
  for (int r = initial; r < n; ++r)
  {
    const int voidPixel = filling.Extreme(false);
    filling.Set(voidPixel, true);
    rank[voidPixel] = r;
  }

  std::vector<float> values(static_cast<size_t>(n));
  for (int p = 0; p < n; ++p)
  {
    values[p] = (static_cast<float>(rank[p]) + 0.5f) / static_cast<float>(n);
  }
  return values;
}

//------------------------------------------------------------------------------
bool vtkRayMarchNoiseTexture::FromImage(vtkImageData* image,
  std::vector<float>& values,
  int& width,
  int& height,
  std::string& error)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!scalars || dims[0] < 1 || dims[1] < 1 || dims[2] != 1)
  {
    error = "the jitter noise image must be a 2D vtkImageData (z dimension 1) with scalars";
    return false;
  }
  // Integers cover their type's range ([0, 255] -> [0, 255/256]); floats are used as they
  // are. Either way every value is kept in [0, 1): an offset of a whole step would skip a
  // sample.
  const bool integral = scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE;
  const double typeMin = integral ? scalars->GetDataTypeMin() : 0.0;
  const double typeWidth = integral ? scalars->GetDataTypeMax() - typeMin + 1.0 : 1.0;
  width = dims[0];
  height = dims[1];
  values.resize(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < values.size(); ++i)
  {
    const double v = scalars->GetComponent(static_cast<vtkIdType>(i), 0);
    const double u = std::isfinite(v) ? (v - typeMin) / typeWidth : 0.0;
    values[i] = static_cast<float>(std::min(std::max(u, 0.0), 1.0 - 1.0 / 16777216.0));
  }
  return true;
}

//------------------------------------------------------------------------------
vtkRayMarchNoiseTexture::vtkRayMarchNoiseTexture() = default;
vtkRayMarchNoiseTexture::~vtkRayMarchNoiseTexture() = default;

//------------------------------------------------------------------------------
std::vector<float> vtkRayMarchNoiseTexture::VTKPerlinNoise()
{
  vtkNew<vtkPerlinNoise> generator;
  generator->SetFrequency(64, 64, 1.0);
  generator->SetAmplitude(0.5);
  std::vector<float> values(static_cast<size_t>(Size) * Size);
  for (int i = 0; i < Size * Size; ++i)
  {
    values[i] = static_cast<float>(generator->EvaluateFunction(i % Size, i / Size, 0.0) + 0.5);
  }
  return values;
}

//------------------------------------------------------------------------------
bool vtkRayMarchNoiseTexture::Update(vtkOpenGLRenderWindow* window,
  int kind,
  vtkImageData* userImage,
  std::string& error)
{
  const bool current = this->Texture && this->Texture->GetContext() == window &&
    this->Texture->GetHandle() != 0 && kind == this->BuiltKind &&
    (kind != USER || (userImage == this->BuiltImage && userImage->GetMTime() <= this->BuildTime));
  if (current)
  {
    return true;
  }
  std::vector<float> values;
  int width = Size, height = Size;
  if (kind == USER)
  {
    if (!FromImage(userImage, values, width, height, error))
    {
      return false;
    }
  }
  else if (kind == WHITE)
  {
    values = WhiteNoise(Size);
  }
  else if (kind == VTK_PERLIN)
  {
    values = VTKPerlinNoise();
  }
  else
  {
    static const std::vector<float> blue = BlueNoise(Size); // computed once per process
    values = blue;
  }
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  this->Texture->SetInternalFormat(GL_R32F);
  this->Texture->SetWrapS(vtkTextureObject::Repeat);
  this->Texture->SetWrapT(vtkTextureObject::Repeat);
  this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->Texture->Create2DFromRaw(width, height, 1, VTK_FLOAT, values.data());
  this->Width = width;
  this->Height = height;
  this->BuiltKind = kind;
  this->BuiltImage = userImage;
  this->BuildTime.Modified();
  return true;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkRayMarchNoiseTexture::GetTexture() const
{
  return this->Texture;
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
void vtkRayMarchNoiseTexture::Bind(vtkShaderProgram* program, double rotation) const
{
  this->Texture->Activate();
  program->SetUniformi("in_noiseTexture", this->Texture->GetTextureUnit());
  const float size[2] = { static_cast<float>(this->Width), static_cast<float>(this->Height) };
  program->SetUniform2f("in_noiseSize", size);
  program->SetUniformf("in_jitterRotation", static_cast<float>(rotation));
}

//------------------------------------------------------------------------------
void vtkRayMarchNoiseTexture::Unbind() const
{
  this->Texture->Deactivate();
}
