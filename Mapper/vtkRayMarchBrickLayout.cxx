#include "vtkRayMarchBrickLayout.h"

#include <algorithm>
#include <cmath>
#include <numeric>

//------------------------------------------------------------------------------
bool vtkRayMarchBrickLayout::Split(const int extent[6],
  int maximumPoints,
  int overlap,
  std::string& error)
{
  this->Bricks.clear();
  this->Overlap = std::max(overlap, 0);
  this->MaximumPoints = maximumPoints;
  // An interior brick stores its cells + 1 points and an overlap each side.
  const int ownedCells = maximumPoints - 1 - 2 * this->Overlap;
  for (int a = 0; a < 3; ++a)
  {
    const int lo = extent[2 * a];
    const int cells = extent[2 * a + 1] - lo;
    std::vector<int>& bounds = this->Boundaries[a];
    bounds.clear();
    int count = 1;
    if (cells + 1 > maximumPoints)
    {
      if (ownedCells < 1)
      {
        error = "a brick of at most " + std::to_string(maximumPoints) +
          " points a side cannot hold one cell and its overlap of " +
          std::to_string(this->Overlap) + " points on each side (at least " +
          std::to_string(2 * this->Overlap + 2) + " points)";
        this->Grid = { { 0, 0, 0 } };
        return false;
      }
      count = (cells + ownedCells - 1) / ownedCells;
    }
    // Cells shared out evenly: boundary i at lo + round(i cells / count).
    for (int i = 0; i <= count; ++i)
    {
      bounds.push_back(
        lo + static_cast<int>((static_cast<long long>(i) * cells + count / 2) / count));
    }
    this->Grid[a] = count;
  }
  for (int k = 0; k < this->Grid[2]; ++k)
  {
    for (int j = 0; j < this->Grid[1]; ++j)
    {
      for (int i = 0; i < this->Grid[0]; ++i)
      {
        Brick brick;
        brick.Grid = { { i, j, k } };
        for (int a = 0; a < 3; ++a)
        {
          const std::vector<int>& bounds = this->Boundaries[a];
          const int g = brick.Grid[a];
          brick.Owned[2 * a] = bounds[g];
          brick.Owned[2 * a + 1] = bounds[g + 1];
          brick.Stored[2 * a] = std::max(extent[2 * a], bounds[g] - this->Overlap);
          brick.Stored[2 * a + 1] = std::min(extent[2 * a + 1], bounds[g + 1] + this->Overlap);
        }
        this->Bricks.push_back(brick);
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
std::vector<int> vtkRayMarchBrickLayout::BackToFront(const double eye[3], bool parallel) const
{
  // Per axis, each grid slab's distance from the camera: its number of slabs away from the
  // camera's slab (perspective), or its rank along the view direction (parallel).
  std::array<std::vector<int>, 3> distance;
  for (int a = 0; a < 3; ++a)
  {
    const std::vector<int>& bounds = this->Boundaries[a];
    const int count = this->Grid[a];
    distance[a].resize(count);
    int camera = 0; // the slab holding the eye: the number of inner boundaries below it
    for (int g = 1; g < count; ++g)
    {
      camera += eye[a] >= bounds[g] ? 1 : 0;
    }
    for (int g = 0; g < count; ++g)
    {
      distance[a][g] =
        parallel ? (eye[a] > 0.0 ? g : (eye[a] < 0.0 ? count - 1 - g : 0)) : std::abs(g - camera);
    }
  }
  std::vector<int> key(this->Bricks.size());
  for (size_t b = 0; b < this->Bricks.size(); ++b)
  {
    const auto& grid = this->Bricks[b].Grid;
    key[b] = distance[0][grid[0]] + distance[1][grid[1]] + distance[2][grid[2]];
  }
  std::vector<int> order(this->Bricks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&key](int x, int y) { return key[x] > key[y]; });
  return order;
}

//------------------------------------------------------------------------------
int vtkRayMarchBrickLayout::OverlapFor(double gradientVoxels, double stepVoxels)
{
  const double reach = std::max(gradientVoxels, stepVoxels);
  return static_cast<int>(std::ceil(std::min(reach, 1e6))) + 1;
}
