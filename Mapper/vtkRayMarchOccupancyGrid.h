/**
 * @class   vtkRayMarchOccupancyGrid
 * @brief   Empty-space skipping: which blocks of the volume the transfer function leaves empty.
 *
 * The volume is cut into blocks of BlockSize^3 voxels. Once per volume, each block's
 * [min, max] normalized density is taken over its voxels and a one-voxel apron on every side
 * (the voxels a trilinear or nearest sample inside the block can reach, and those a sample a
 * rounding error outside its faces can reach), normalized by the range the shader's density
 * is (the volume texture's GetNormalizationRange, VTK's k v under VTKCompatible). Whenever
 * the classification changes, a block is marked empty when the opacity is zero over its
 * whole [min, max]: for a lookup table, every entry that a lookup in that range can touch,
 * widened by one entry and at least 1/1024 of the density range on each side against float
 * rounding, has alpha 0; for grayscale, max is 0. Rays leap over empty
 * blocks (Mapper/glsl/skip_blocks.glsl) and resume on the same sample lattice, so skipping
 * changes no sample that counts: the image is the same as without it.
 *
 * The texture is an R8 3D texture, one texel a block, holding the block's Chebyshev
 * (chessboard) distance d to the nearest occupied block, in blocks: 0 for an occupied block,
 * else every block within d - 1 of it along each axis is empty too, so a ray can leap out of
 * that cube with one lookup (capped at 255; 255 also where no block is occupied).
 */
#ifndef vtkRayMarchOccupancyGrid_h
#define vtkRayMarchOccupancyGrid_h

#include "vtkRayMarchMapperModule.h" // for export macro
#include "vtkSmartPointer.h"         // for vtkSmartPointer

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkDataArray;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchOccupancyGrid
{
public:
  /// Voxels along each side of a block.
  static constexpr int BlockSize = 8;

  /**
   * Per-block [min, max] of the normalized density (value - range[0]) / (range[1] -
   * range[0]) of component 0, with the one-voxel apron; non-finite values count as the
   * ends of the range, as the volume texture stores them. Blocks are x-fastest.
   */
  static void ComputeBlockRanges(vtkDataArray* scalars,
    const int dims[3],
    const double range[2],
    std::array<int, 3>& blocks,
    std::vector<float>& minMax);

  /**
   * 1 for each block that can have opacity, 0 for an empty one. `table` is the lookup table
   * (W x RGBA, alpha the opacity used), or null for grayscale (alpha = density).
   */
  static std::vector<unsigned char> Classify(const std::vector<float>& minMax,
    const std::vector<float>* table,
    bool linearTable);

  /**
   * The Chebyshev distance of each block to the nearest occupied one, min(d, 255), from
   * `occupied` (Classify's, x-fastest over `blocks`): d = min over occupied o of
   * max_a |o_a - b_a|, found by a breadth-first search over the 26 neighbours (one step
   * each). Blocks outside the grid count as empty (no sample lies there).
   */
  static std::vector<unsigned char> ChebyshevDistances(const std::vector<unsigned char>& occupied,
    const std::array<int, 3>& blocks);

  vtkRayMarchOccupancyGrid();
  ~vtkRayMarchOccupancyGrid();

  /// New block ranges for a new volume (call when the volume was uploaded).
  void SetVolume(vtkDataArray* scalars, const int dims[3], const double range[2]);

  /// Rebuild the occupancy texture when the classification's `version` changed.
  void Update(vtkOpenGLRenderWindow* window,
    const std::vector<float>* table,
    bool linearTable,
    long version);

  vtkTextureObject* GetTexture() const;

  /**
   * Activate the occupancy and set in_occupancy, in_volumeSize (the volume's points per
   * axis, `dims`) and in_blockSize (skip_blocks.glsl).
   */
  void Bind(vtkShaderProgram* program, const int dims[3]) const;
  void Unbind() const;
  const std::array<int, 3>& GetBlocks() const { return this->Blocks; }
  /// Share of blocks marked empty by the last Update.
  double GetEmptyShare() const { return this->EmptyShare; }

  /**
   * Whether leaping can pay for an unshaded sample at a step of `stepInVoxels`: when the
   * empty blocks hold, on average, at least one sample per block a ray crosses,
   *   E B / step >= 1   (E the empty share, B = BlockSize voxels).
   * Below it the leaps' lookups cost more than the samples they save (llvmpipe, trunk CT at
   * 4 voxels: E = 0.20, E B / step = 0.41, the ray's bounds 1.04 to 1.07 x the time without;
   * head CT at 4 voxels: 1.08, 0.82 to 0.87 x; docs/performance.md, fifth session).
   */
  static bool LeapsPay(double emptyShare, double stepInVoxels)
  {
    return emptyShare * BlockSize >= stepInVoxels;
  }
  int GetBuildCount() const { return this->BuildCount; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  std::array<int, 3> Blocks{ { 0, 0, 0 } };
  std::vector<float> MinMax;
  long BuiltVersion = -1;
  bool VolumeChanged = true;
  double EmptyShare = 0.0;
  int BuildCount = 0;
};

#endif
