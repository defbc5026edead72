/**
 * @class   vtkRayMarchRaySetup
 * @brief   Everything a fragment needs to build its ray, composed in double on the CPU.
 *
 * Coordinates (VTK's names): texture coordinates TC in [0,1]^3 over the 3D texture; model
 * coordinates MC, the image's physical coordinates (origin, spacing, direction); world WC,
 * MC moved by the vtkVolume's matrix; normalized device coordinates NDC.
 *
 * Point data sit at texel centres: index i of N maps to TC (i + 0.5) / N, so the box that
 * holds the data is [0.5 / N, 1 - 0.5 / N] on each axis, as in vtkGPUVolumeRayCastMapper.
 * For cell data the image is the lattice of the cell centres (vtkRayMarchCellLattice) and
 * the box is the points' box, [0, 1]: VTK 9.1 stretches a cell texture over it.
 * Composing NDC -> TC in double keeps float ray positions exact to about 1e-7 of the box even
 * when the volume sits far from the world origin.
 */
#ifndef vtkRayMarchRaySetup_h
#define vtkRayMarchRaySetup_h

#include "vtkRayMarchMapperModule.h" // for export macro

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkCamera;
class vtkImageData;
class vtkMatrix4x4;
class vtkPlaneCollection;

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchRaySetup
{
public:
  /// Row-major 4x4 (element [4 * row + column]).
  using Matrix4 = std::array<double, 16>;

  /// NDC -> TC: inverse(worldToNDC * modelToWorld) followed by MC -> TC.
  Matrix4 NDCToTC{};
  /// TC -> NDC, the product it inverts (the depth of a point in TC).
  Matrix4 TCToNDC{};
  /// Linear part of TC -> MC, row-major 3x3: lengths along a ray in model units.
  std::array<double, 9> TCToMC{};
  /// MC -> TC, affine, row-major 4x4.
  Matrix4 MCToTC{};
  /// The data's box in TC.
  std::array<double, 3> BoxMinTC{};
  std::array<double, 3> BoxMaxTC{};
  /**
   * For a piece of a larger whole (Compute's wholeExtent): the whole's box in this piece's TC,
   * whose entry starts the sample lattice. The piece's own box then ends 1e-3 texel short of
   * each face it shares with another piece (max faces) and starts 1e-3 texel before it (min
   * faces), so that a sample on such a face belongs to exactly one piece, the one above.
   */
  bool Piece = false;
  /// A piece's TC units in the whole's TC units, per axis (N / N_whole; 1 for the whole).
  std::array<double, 3> WholeTCPerTC{ { 1.0, 1.0, 1.0 } };
  std::array<double, 3> WholeBoxMinTC{};
  std::array<double, 3> WholeBoxMaxTC{};
  /// Length of the box's diagonal in MC: no ray inside the box is longer.
  double BoxDiagonalMC = 0.0;
  /// The box's projection, a rectangle in NDC (xmin, ymin, xmax, ymax), clamped to [-1, 1].
  std::array<double, 4> ScreenRectNDC{ { -1.0, -1.0, 1.0, 1.0 } };
  /**
   * NDC depth of the plane where rays start: -1 (the near plane), or, when the near plane
   * cuts the box (camera inside), the near plane pushed in by max(0.001 (far - near),
   * 1.19e-4) as vtkGPUVolumeRayCastMapper does.
   */
  double NearCapNDC = -1.0;
  /// The camera's position in TC (for the headlight).
  std::array<double, 3> CameraPositionTC{};
  /// Clipping planes in TC, (nx, ny, nz, w): a point is kept where n.p + w >= 0.
  std::vector<std::array<double, 4>> ClippingPlanesTC;
  /// The same planes in world coordinates: origin, unit normal, origin, ... (w unused).
  std::vector<std::array<double, 4>> ClippingPlanesWorld;
  /// VTK 9.1's unadjusted texture -> world map (TC 0 and 1 at the first and last points),
  /// as its clipping and lighting use it, its inverse, and the true texture -> world linear
  /// part (row-major).
  Matrix4 VTKClipTCToWorld{};
  Matrix4 VTKClipWorldToTC{};
  /// The same map of the whole for a piece (in the piece's TC), and its inverse: the planes
  /// placed as one texture of the whole places them (bricks use it). The own for the whole.
  Matrix4 VTKWholeClipTCToWorld{};
  Matrix4 VTKWholeClipWorldToTC{};
  std::array<double, 9> TCToWorldLinear{};

  /**
   * Fill every member. `modelToWorld` is the vtkVolume's matrix; the camera's projection is
   * taken for the viewport's `aspect` (width / height), z in [-1, 1], as vtkOpenGLCamera
   * does. `planes` (world coordinates) may be null. `wholeExtent`, when not null, is the
   * extent of the whole of which the image is a piece (it holds the image's extent);
   * `ownedExtent`, when not null, the part of the image that is this piece's (within the
   * image's extent; the layers around it are ghosts, read for interpolation and gradients
   * but not marched). `cellLattice`: `image` is the lattice of an input's cell centres, whose
   * box reaches half a texel further. Returns false when the image has no points.
   */
  bool Compute(vtkImageData* image,
    vtkMatrix4x4* modelToWorld,
    vtkCamera* camera,
    double aspect,
    vtkPlaneCollection* planes,
    const int* wholeExtent = nullptr,
    const int* ownedExtent = nullptr,
    bool cellLattice = false);

  /// Row-major product a * b.
  static Matrix4 Multiply(const Matrix4& a, const Matrix4& b);
  /// Apply an affine or projective row-major matrix to a point (divides by w).
  static std::array<double, 3> TransformPoint(const Matrix4& m, const std::array<double, 3>& p);

private:
  // The phases of Compute, in its order.
  /// BoxMinTC, BoxMaxTC, MCToTC and TCToMC from index -> MC; returns TC -> MC.
  Matrix4 ComputeTextureToModel(const Matrix4& indexToMC,
    const int dims[3],
    const int extent[6],
    bool cellLattice);
  /// Piece, WholeBoxMinTC, WholeBoxMaxTC and the piece's shifted faces.
  void ComputePieceBoxes(const int dims[3],
    const int extent[6],
    const int wholeExtent[6],
    const int ownedExtent[6]);
  /// BoxDiagonalMC, the distance in MC between the box's first and last corners.
  void ComputeBoxDiagonal(const Matrix4& tcToMC);
  /// ScreenRectNDC, the box's corners projected by TC -> NDC.
  void ComputeScreenRect(const Matrix4& tcToNDC);
  /// NearCapNDC, from the corners' depths along the camera's direction of projection.
  void ComputeNearCap(vtkCamera* camera, const Matrix4& tcToWorld, const Matrix4& worldToNDC);
  /// VTKClipTCToWorld, VTKClipWorldToTC and TCToWorldLinear.
  void ComputeVTKClipMatrices(const Matrix4& indexToMC,
    const Matrix4& mcToWorld,
    const Matrix4& tcToWorld,
    const int dims[3],
    const int extent[6],
    const int* wholeExtent,
    bool cellLattice);
  /// ClippingPlanesTC and ClippingPlanesWorld from the world planes.
  void ComputeClippingPlanes(vtkPlaneCollection* planes, const Matrix4& tcToWorld);
};

#endif
