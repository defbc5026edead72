/**
 * @class   vtkRayMarchBrickLayout
 * @brief   A volume's point extent split into bricks that each fit one 3D texture, and the
 *          order in which to draw them.
 *
 * The bricks own a partition of the volume's cells: brick i along an axis owns the points
 * [lo_i, hi_i] with hi_i = lo_(i+1) (neighbours share their face's points; the mapper's
 * piece rule gives a sample on such a face to the brick above it). Each brick stores its
 * owned points and up to `overlap` points more beyond every face it shares with another
 * brick (clamped to the volume), which trilinear reads, central-difference gradients and the
 * sample before a brick's first (isosurface crossings, pre-integrated segments) need; so a
 * brick's texture holds at most `maximumPoints` points along each axis.
 *
 * Visibility order: along any ray the bricks it crosses follow one another through a face,
 * and every grid coordinate moves away from the camera's grid cell (perspective) or along
 * the view direction (parallel); so the sum over axes of those distances grows from brick to
 * brick along every ray, and sorting by it, largest first, draws every brick after those it
 * hides. (For an axis-aligned grid of boxes; ties cannot hide each other.)
 *
 * Pure CPU: no OpenGL, unit-tested alone.
 */
#ifndef vtkRayMarchBrickLayout_h
#define vtkRayMarchBrickLayout_h

#include "vtkRayMarchMapperModule.h" // for export macro

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchBrickLayout
{
public:
  struct Brick
  {
    std::array<int, 6> Owned;  ///< the points whose cells it marches
    std::array<int, 6> Stored; ///< the points its texture holds (Owned and the overlap)
    std::array<int, 3> Grid;   ///< its position in the grid of bricks
  };

  /**
   * Split `extent` (points) into the fewest bricks per axis whose stored points number at
   * most `maximumPoints`, with `overlap` points beyond each shared face. Returns false with
   * `error` when `maximumPoints` cannot hold a brick of one cell and its two overlaps
   * (maximumPoints < 2 overlap + 2).
   */
  bool Split(const int extent[6], int maximumPoints, int overlap, std::string& error);

  const std::vector<Brick>& GetBricks() const { return this->Bricks; }
  /// Bricks along each axis.
  const std::array<int, 3>& GetGrid() const { return this->Grid; }
  int GetOverlap() const { return this->Overlap; }
  int GetMaximumPoints() const { return this->MaximumPoints; }

  /**
   * The bricks' indices, back to front: for a perspective camera at `eye` (continuous point
   * index coordinates of the volume), or, when `parallel`, for one looking along `eye` (a
   * direction in index coordinates).
   */
  std::vector<int> BackToFront(const double eye[3], bool parallel) const;

  /**
   * The overlap that keeps a brick's reads inside its texture: the farther of the gradient's
   * taps (gradientVoxels: the mapper's h N / (N - 1) for N points) and the sample before the
   * first (one step, stepVoxels along the axis where it spans most voxels), rounded up, plus
   * one point for the trilinear read's far corner.
   */
  static int OverlapFor(double gradientVoxels, double stepVoxels);

private:
  std::vector<Brick> Bricks;
  std::array<int, 3> Grid{ { 0, 0, 0 } };
  // Each axis's brick boundaries: points lo_0 < lo_1 < ... < lo_n = the extent's last.
  std::array<std::vector<int>, 3> Boundaries;
  int Overlap = 0;
  int MaximumPoints = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchBrickLayout.h
