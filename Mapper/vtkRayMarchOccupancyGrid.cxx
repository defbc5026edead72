#include "vtkRayMarchOccupancyGrid.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRayMarchTexture3D.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <limits>

//------------------------------------------------------------------------------
namespace
{
// Per-block range of component 0 read from the array's own type (no virtual call and no
// conversion per voxel): the raw minimum and maximum of the block's non-NaN values, then
// normalized once. The normalization d(v) = (clamp(v, r0, r1) - r0) / (r1 - r0) does not
// decrease with v, so d(min v) and d(max v) are the block's minimum and maximum density
// exactly; a NaN voxel maps to the bottom of the range (0), as the volume texture stores it.
struct BlockRangeWorker
{
  template<typename ArrayT>
  void operator()(ArrayT* array,
    const int dims[3],
    const std::array<int, 3>& blocks,
    const double range[2],
    std::vector<float>& minMax) const
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const double width = range[1] > range[0] ? range[1] - range[0] : 0.0;
    auto density = [&](double v)
    {
      // Constant volumes map to the bottom of the range.
      return width > 0.0 ? (std::min(std::max(v, range[0]), range[1]) - range[0]) / width : 0.0;
    };
    const vtkIdType blockCount = static_cast<vtkIdType>(blocks[0]) * blocks[1] * blocks[2];
    vtkSMPTools::For(0,
      blockCount,
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType b = first; b < last; ++b)
        {
          const int block[3] = { static_cast<int>(b % blocks[0]),
            static_cast<int>((b / blocks[0]) % blocks[1]),
            static_cast<int>(b / (static_cast<vtkIdType>(blocks[0]) * blocks[1])) };
          int lo[3], hi[3];
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = std::max(0, block[a] * vtkRayMarchOccupancyGrid::BlockSize - 1);
            hi[a] = std::min(dims[a] - 1, (block[a] + 1) * vtkRayMarchOccupancyGrid::BlockSize + 1);
          }
          double low = std::numeric_limits<double>::infinity();
          double high = -low;
          bool nan = false;
          for (int k = lo[2]; k <= hi[2]; ++k)
          {
            for (int j = lo[1]; j <= hi[1]; ++j)
            {
              const vtkIdType row = (static_cast<vtkIdType>(k) * dims[1] + j) * dims[0];
              for (int i = lo[0]; i <= hi[0]; ++i)
              {
                const double v = static_cast<double>(tuples[row + i][0]);
                nan = nan || std::isnan(v);
                low = std::isnan(v) ? low : std::min(low, v);
                high = std::isnan(v) ? high : std::max(high, v);
              }
            }
          }
          const bool finite = low <= high; // some value was not NaN
          minMax[2 * b] = static_cast<float>(nan || !finite ? 0.0 : density(low));
          minMax[2 * b + 1] = static_cast<float>(finite ? density(high) : 0.0);
        }
      });
  }
};
}

void vtkRayMarchOccupancyGrid::ComputeBlockRanges(vtkDataArray* scalars,
  const int dims[3],
  const double range[2],
  std::array<int, 3>& blocks,
  std::vector<float>& minMax)
{
  for (int a = 0; a < 3; ++a)
  {
    blocks[a] = std::max(1, (dims[a] + BlockSize - 1) / BlockSize);
  }
  const int blockCount = blocks[0] * blocks[1] * blocks[2];
  minMax.assign(2 * static_cast<size_t>(blockCount), 0.0f);
  const BlockRangeWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker, dims, blocks, range, minMax))
  {
    worker(scalars, dims, blocks, range, minMax); // any other array, through its virtual API
  }
}

//------------------------------------------------------------------------------
std::vector<unsigned char> vtkRayMarchOccupancyGrid::Classify(const std::vector<float>& minMax,
  const std::vector<float>* table,
  bool linearTable)
{
  const size_t count = minMax.size() / 2;
  std::vector<unsigned char> occupied(count, 1);
  if (!table)
  {
    // Grayscale: alpha = density, zero only where the density is.
    for (size_t b = 0; b < count; ++b)
    {
      occupied[b] = minMax[2 * b + 1] > 0.0f;
    }
    return occupied;
  }
  const int width = static_cast<int>(table->size() / 4);
  // Prefix count of the entries with alpha > 0: "any opacity in [i0, i1]" in O(1).
  std::vector<int> opaque(static_cast<size_t>(width) + 1, 0);
  for (int i = 0; i < width; ++i)
  {
    opaque[i + 1] = opaque[i] + ((*table)[4 * i + 3] > 0.0f);
  }
  for (size_t b = 0; b < count; ++b)
  {
    // A lookup at d reads texel floor(d W) (nearest) or floor(d W - 0.5) and the next one
    // (linear); one more entry on each side, and at least 1/1024 of the density range (a
    // refined table's texels are 1/16384 of it), absorbs float rounding of the shader's
    // texel * scale + bias.
    const int margin = std::max(1, (width + 1023) / 1024);
    const double lo = minMax[2 * b] * static_cast<double>(width) - (linearTable ? 0.5 : 0.0);
    const double hi = minMax[2 * b + 1] * static_cast<double>(width) - (linearTable ? 0.5 : 0.0);
    const int i0 = std::max(0, static_cast<int>(std::floor(lo)) - margin);
    const int i1 = std::min(width - 1, static_cast<int>(std::floor(hi)) + 1 + margin);
    occupied[b] = opaque[i1 + 1] - opaque[i0] > 0;
  }
  return occupied;
}

//------------------------------------------------------------------------------
std::vector<unsigned char> vtkRayMarchOccupancyGrid::ChebyshevDistances(
  const std::vector<unsigned char>& occupied,
  const std::array<int, 3>& blocks)
{
  constexpr int unreached = 255;
  std::vector<unsigned char> distance(occupied.size(), unreached);
  std::vector<size_t> front;
  for (size_t b = 0; b < occupied.size(); ++b)
  {
    if (occupied[b])
    {
      distance[b] = 0;
      front.push_back(b);
    }
  }
  const size_t nx = blocks[0], nxy = nx * blocks[1];
  // Breadth first: the blocks first reached from the front at distance d are at d + 1.
  for (int d = 0; d + 1 < unreached && !front.empty(); ++d)
  {
    std::vector<size_t> next;
    for (size_t b : front)
    {
      const int at[3] = {
        static_cast<int>(b % nx), static_cast<int>((b / nx) % blocks[1]), static_cast<int>(b / nxy)
      };
      for (int dz = -1; dz <= 1; ++dz)
      {
        for (int dy = -1; dy <= 1; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int x = at[0] + dx, y = at[1] + dy, z = at[2] + dz;
            if (x < 0 || y < 0 || z < 0 || x >= blocks[0] || y >= blocks[1] || z >= blocks[2])
            {
              continue;
            }
            const size_t n = x + y * nx + z * nxy;
            if (distance[n] == unreached)
            {
              distance[n] = static_cast<unsigned char>(d + 1);
              next.push_back(n);
            }
          }
        }
      }
    }
    front.swap(next);
  }
  return distance;
}

//------------------------------------------------------------------------------
vtkRayMarchOccupancyGrid::vtkRayMarchOccupancyGrid() = default;
vtkRayMarchOccupancyGrid::~vtkRayMarchOccupancyGrid() = default;

//------------------------------------------------------------------------------
void vtkRayMarchOccupancyGrid::SetVolume(vtkDataArray* scalars,
  const int dims[3],
  const double range[2])
{
  ComputeBlockRanges(scalars, dims, range, this->Blocks, this->MinMax);
  this->VolumeChanged = true;
}

//------------------------------------------------------------------------------
void vtkRayMarchOccupancyGrid::Update(vtkOpenGLRenderWindow* window,
  const std::vector<float>* table,
  bool linearTable,
  long version)
{
  const bool current = this->Texture && this->Texture->GetContext() == window &&
    this->Texture->GetHandle() != 0 && !this->VolumeChanged && version == this->BuiltVersion;
  if (current || this->MinMax.empty())
  {
    return;
  }
  std::vector<unsigned char> occupied = Classify(this->MinMax, table, linearTable);
  size_t empty = 0;
  for (unsigned char o : occupied)
  {
    empty += o == 0;
  }
  this->EmptyShare = static_cast<double>(empty) / occupied.size();
  std::vector<unsigned char> distances = ChebyshevDistances(occupied, this->Blocks);
  vtkRayMarchUploadTexture3D(window,
    this->Texture,
    GL_R8,
    GL_RED,
    vtkTextureObject::Nearest,
    this->Blocks.data(),
    1,
    VTK_UNSIGNED_CHAR,
    distances.data());
  this->BuiltVersion = version;
  this->VolumeChanged = false;
  ++this->BuildCount;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkRayMarchOccupancyGrid::GetTexture() const
{
  return this->Texture;
}

//------------------------------------------------------------------------------
void vtkRayMarchOccupancyGrid::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->BuiltVersion = -1;
}

//------------------------------------------------------------------------------
void vtkRayMarchOccupancyGrid::Bind(vtkShaderProgram* program, const int dims[3]) const
{
  this->Texture->Activate();
  program->SetUniformi("in_occupancy", this->Texture->GetTextureUnit());
  const float size[3] = {
    static_cast<float>(dims[0]), static_cast<float>(dims[1]), static_cast<float>(dims[2])
  };
  program->SetUniform3f("in_volumeSize", size);
  program->SetUniformf("in_blockSize", static_cast<float>(BlockSize));
}

//------------------------------------------------------------------------------
void vtkRayMarchOccupancyGrid::Unbind() const
{
  this->Texture->Deactivate();
}
