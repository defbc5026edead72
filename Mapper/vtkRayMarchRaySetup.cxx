#include "vtkRayMarchRaySetup.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

#include <algorithm>
#include <cmath>

namespace
{
vtkRayMarchRaySetup::Matrix4 FromVTK(vtkMatrix4x4* m)
{
  vtkRayMarchRaySetup::Matrix4 out{};
  for (int i = 0; i < 16; ++i)
  {
    out[i] = m->GetElement(i / 4, i % 4);
  }
  return out;
}

vtkRayMarchRaySetup::Matrix4 Invert(const vtkRayMarchRaySetup::Matrix4& m)
{
  vtkRayMarchRaySetup::Matrix4 out{};
  vtkMatrix4x4::Invert(m.data(), out.data());
  return out;
}

// Corner `corner` (bit a set: the maximum on axis a) of the box [lo, hi], homogeneous.
std::array<double, 4> BoxCorner(const std::array<double, 3>& lo,
  const std::array<double, 3>& hi,
  int corner)
{
  return {
    (corner & 1) ? hi[0] : lo[0], (corner & 2) ? hi[1] : lo[1], (corner & 4) ? hi[2] : lo[2], 1.0
  };
}
}

//------------------------------------------------------------------------------
vtkRayMarchRaySetup::Matrix4 vtkRayMarchRaySetup::Multiply(const Matrix4& a, const Matrix4& b)
{
  Matrix4 out{};
  vtkMatrix4x4::Multiply4x4(a.data(), b.data(), out.data());
  return out;
}

//------------------------------------------------------------------------------
std::array<double, 3> vtkRayMarchRaySetup::TransformPoint(const Matrix4& m,
  const std::array<double, 3>& p)
{
  double in[4] = { p[0], p[1], p[2], 1.0 };
  double out[4];
  vtkMatrix4x4::MultiplyPoint(m.data(), in, out);
  return { out[0] / out[3], out[1] / out[3], out[2] / out[3] };
}

//------------------------------------------------------------------------------
bool vtkRayMarchRaySetup::Compute(vtkImageData* image,
  vtkMatrix4x4* modelToWorld,
  vtkCamera* camera,
  double aspect,
  vtkPlaneCollection* planes,
  const int* wholeExtent,
  const int* ownedExtent,
  bool cellLattice)
{
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    return false;
  }
  int extent[6];
  image->GetExtent(extent);

  // Index -> MC (origin, spacing and direction of the image), then TC -> MC -> WC -> NDC.
  const Matrix4 indexToMC = FromVTK(image->GetIndexToPhysicalMatrix());
  const Matrix4 tcToMC = this->ComputeTextureToModel(indexToMC, dims, extent, cellLattice);
  this->Piece = false;
  this->WholeTCPerTC = { { 1.0, 1.0, 1.0 } };
  if (wholeExtent)
  {
    this->ComputePieceBoxes(dims, extent, wholeExtent, ownedExtent ? ownedExtent : extent);
  }
  const Matrix4 mcToWorld = FromVTK(modelToWorld);
  const Matrix4 worldToNDC = FromVTK(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  const Matrix4 tcToWorld = Multiply(mcToWorld, tcToMC);
  const Matrix4 tcToNDC = Multiply(worldToNDC, tcToWorld);
  this->NDCToTC = Invert(tcToNDC);
  this->TCToNDC = tcToNDC;

  this->ComputeBoxDiagonal(tcToMC);
  this->ComputeScreenRect(tcToNDC);
  this->ComputeNearCap(camera, tcToWorld, worldToNDC);

  double cameraPosition[3];
  camera->GetPosition(cameraPosition);
  this->CameraPositionTC =
    TransformPoint(Invert(tcToWorld), { cameraPosition[0], cameraPosition[1], cameraPosition[2] });

  this->ClippingPlanesTC.clear();
  this->ClippingPlanesWorld.clear();
  this->ComputeVTKClipMatrices(
    indexToMC, mcToWorld, tcToWorld, dims, extent, wholeExtent, cellLattice);
  if (planes)
  {
    this->ComputeClippingPlanes(planes, tcToWorld);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkRayMarchRaySetup::Matrix4 vtkRayMarchRaySetup::ComputeTextureToModel(const Matrix4& indexToMC,
  const int dims[3],
  const int extent[6],
  bool cellLattice)
{
  // Index -> TC: tc = (i - extent_min + 0.5) / N.
  Matrix4 indexToTC{};
  for (int a = 0; a < 3; ++a)
  {
    indexToTC[5 * a] = 1.0 / dims[a];
    indexToTC[4 * a + 3] = (0.5 - extent[2 * a]) / dims[a];
    // Point data lie at texel centres: the data's box spans [0.5 / N, 1 - 0.5 / N]. A single
    // slice (N = 1) gets the width of one voxel so that it still has a box to march through.
    // Cell data fill their texture to its edges, the points' box (VTK 9.1).
    const bool edges = cellLattice || dims[a] == 1;
    this->BoxMinTC[a] = edges ? 0.0 : 0.5 / dims[a];
    this->BoxMaxTC[a] = edges ? 1.0 : 1.0 - 0.5 / dims[a];
  }
  indexToTC[15] = 1.0;
  // TC -> MC = (index -> MC) (TC -> index).
  const Matrix4 tcToMC = Multiply(indexToMC, Invert(indexToTC));
  this->MCToTC = Invert(tcToMC);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->TCToMC[3 * r + c] = tcToMC[4 * r + c];
    }
  }
  return tcToMC;
}

//------------------------------------------------------------------------------
void vtkRayMarchRaySetup::ComputePieceBoxes(const int dims[3],
  const int extent[6],
  const int wholeExtent[6],
  const int ownedExtent[6])
{
  // Index i lies at TC (i - extent_min + 0.5) / N (ComputeTextureToModel). The box is the
  // owned extent's: the image's layers around it are ghosts, read, never marched.
  const double faceShift = 1e-3; // texels
  for (int a = 0; a < 3; ++a)
  {
    this->WholeTCPerTC[a] =
      static_cast<double>(dims[a]) / (wholeExtent[2 * a + 1] - wholeExtent[2 * a] + 1);
    if (dims[a] < 2)
    {
      continue; // a single slice keeps its one-voxel box
    }
    this->WholeBoxMinTC[a] = (wholeExtent[2 * a] - extent[2 * a] + 0.5) / dims[a];
    this->WholeBoxMaxTC[a] = (wholeExtent[2 * a + 1] - extent[2 * a] + 0.5) / dims[a];
    if (ownedExtent[2 * a] != extent[2 * a] || ownedExtent[2 * a + 1] != extent[2 * a + 1])
    {
      this->BoxMinTC[a] = (ownedExtent[2 * a] - extent[2 * a] + 0.5) / dims[a];
      this->BoxMaxTC[a] = (ownedExtent[2 * a + 1] - extent[2 * a] + 0.5) / dims[a];
    }
    if (ownedExtent[2 * a] > wholeExtent[2 * a])
    {
      this->BoxMinTC[a] -= faceShift / dims[a];
      this->Piece = true;
    }
    if (ownedExtent[2 * a + 1] < wholeExtent[2 * a + 1])
    {
      this->BoxMaxTC[a] -= faceShift / dims[a];
      this->Piece = true;
    }
  }
  if (!this->Piece)
  {
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < 2)
    {
      this->WholeBoxMinTC[a] = this->BoxMinTC[a];
      this->WholeBoxMaxTC[a] = this->BoxMaxTC[a];
    }
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchRaySetup::ComputeBoxDiagonal(const Matrix4& tcToMC)
{
  // |TC -> MC (BoxMaxTC) - TC -> MC (BoxMinTC)|.
  const auto first = BoxCorner(this->BoxMinTC, this->BoxMaxTC, 0);
  const auto last = BoxCorner(this->BoxMinTC, this->BoxMaxTC, 7);
  const auto cornerMin = TransformPoint(tcToMC, { first[0], first[1], first[2] });
  const auto cornerMax = TransformPoint(tcToMC, { last[0], last[1], last[2] });
  this->BoxDiagonalMC =
    std::sqrt(vtkMath::Distance2BetweenPoints(cornerMin.data(), cornerMax.data()));
}

//------------------------------------------------------------------------------
void vtkRayMarchRaySetup::ComputeScreenRect(const Matrix4& tcToNDC)
{
  // The bounding rectangle of the corners' (x / w, y / w), clamped to [-1, 1].
  double rect[4] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  bool behindCamera = false;
  for (int corner = 0; corner < 8; ++corner)
  {
    const auto p = BoxCorner(this->BoxMinTC, this->BoxMaxTC, corner);
    double ndc[4];
    vtkMatrix4x4::MultiplyPoint(tcToNDC.data(), p.data(), ndc);
    if (ndc[3] <= 1e-12 * (std::abs(ndc[0]) + std::abs(ndc[1]) + std::abs(ndc[2]) + 1e-300))
    {
      behindCamera = true;
      continue;
    }
    for (int a = 0; a < 2; ++a)
    {
      rect[a] = std::min(rect[a], ndc[a] / ndc[3]);
      rect[a + 2] = std::max(rect[a + 2], ndc[a] / ndc[3]);
    }
  }
  if (behindCamera)
  {
    // Part of the box is behind the eye (the camera may be inside it): cover the viewport.
    this->ScreenRectNDC = { -1.0, -1.0, 1.0, 1.0 };
    return;
  }
  for (int a = 0; a < 4; ++a)
  {
    this->ScreenRectNDC[a] = std::max(-1.0, std::min(1.0, rect[a]));
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchRaySetup::ComputeNearCap(vtkCamera* camera,
  const Matrix4& tcToWorld,
  const Matrix4& worldToNDC)
{
  // The corners' view depths (x - eye).dop, against the near distance.
  double cameraPosition[3], projection[3], clipping[2];
  camera->GetPosition(cameraPosition);
  camera->GetDirectionOfProjection(projection);
  camera->GetClippingRange(clipping);
  // A piece's (a brick's) cap is the whole's, so that its rays start where the whole's do.
  const auto& low = this->Piece ? this->WholeBoxMinTC : this->BoxMinTC;
  const auto& high = this->Piece ? this->WholeBoxMaxTC : this->BoxMaxTC;
  double depthMin = VTK_DOUBLE_MAX, depthMax = -VTK_DOUBLE_MAX;
  for (int corner = 0; corner < 8; ++corner)
  {
    const auto p = BoxCorner(low, high, corner);
    const auto world = TransformPoint(tcToWorld, { p[0], p[1], p[2] });
    const double depth = (world[0] - cameraPosition[0]) * projection[0] +
      (world[1] - cameraPosition[1]) * projection[1] +
      (world[2] - cameraPosition[2]) * projection[2];
    depthMin = std::min(depthMin, depth);
    depthMax = std::max(depthMax, depth);
  }
  // Only when the near plane cuts the box (vtkOpenGLGPUVolumeRayCastMapper's
  // IsCameraInside): the NDC depth of eye + (near + offset) dop, with offset
  // max(0.001 (far - near), 1000 FLT_EPSILON).
  this->NearCapNDC = -1.0;
  if (depthMin <= clipping[0] && depthMax >= clipping[0])
  {
    const double offset = std::max((clipping[1] - clipping[0]) * 0.001, 1.1920929e-4);
    const double capDepth = clipping[0] + offset;
    double cap[4] = { cameraPosition[0] + capDepth * projection[0],
      cameraPosition[1] + capDepth * projection[1],
      cameraPosition[2] + capDepth * projection[2],
      1.0 };
    double capNDC[4];
    vtkMatrix4x4::MultiplyPoint(worldToNDC.data(), cap, capNDC);
    this->NearCapNDC = std::min(1.0, std::max(-1.0, capNDC[2] / capNDC[3]));
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchRaySetup::ComputeVTKClipMatrices(const Matrix4& indexToMC,
  const Matrix4& mcToWorld,
  const Matrix4& tcToWorld,
  const int dims[3],
  const int extent[6],
  const int* wholeExtent,
  bool cellLattice)
{
  // VTK 9.1's clipping maps texture coordinates as if 0 and 1 were the first and last
  // points (its unadjusted TextureToDataset matrix), not texel edges:
  // index = (N - 1) tc + extent_min. For cell data those points are the input's, half a
  // cell beyond the lattice's first and last: index = N tc + extent_min - 1/2.
  // The whole's matrix for a piece (a brick) of a whole of Nw points from w, in the piece's
  // TC (the clipping planes' placement as one texture of the whole): its point
  // i = N tc + e - 1/2 lies at the whole's tc (i - w + 1/2) / Nw, so
  // index = (Nw - 1) / Nw (N tc + e - w) + w, the first form when the piece is the whole.
  auto unadjusted = [&](bool whole)
  {
    Matrix4 tcToIndex{};
    for (int a = 0; a < 3; ++a)
    {
      if (cellLattice)
      {
        tcToIndex[5 * a] = dims[a];
        tcToIndex[4 * a + 3] = extent[2 * a] - 0.5;
        continue;
      }
      if (!whole)
      {
        tcToIndex[5 * a] = dims[a] - 1.0;
        tcToIndex[4 * a + 3] = extent[2 * a];
        continue;
      }
      const int w = wholeExtent[2 * a];
      const double points = wholeExtent[2 * a + 1] - w + 1.0;
      const double shrink = (points - 1.0) / points;
      tcToIndex[5 * a] = shrink * dims[a];
      tcToIndex[4 * a + 3] = shrink * (extent[2 * a] - w) + w;
    }
    tcToIndex[15] = 1.0;
    return Multiply(mcToWorld, Multiply(indexToMC, tcToIndex));
  };
  this->VTKClipTCToWorld = unadjusted(false);
  this->VTKClipWorldToTC = Invert(this->VTKClipTCToWorld);
  this->VTKWholeClipTCToWorld =
    wholeExtent && !cellLattice ? unadjusted(true) : this->VTKClipTCToWorld;
  this->VTKWholeClipWorldToTC = Invert(this->VTKWholeClipTCToWorld);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->TCToWorldLinear[3 * r + c] = tcToWorld[4 * r + c];
    }
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchRaySetup::ComputeClippingPlanes(vtkPlaneCollection* planes,
  const Matrix4& tcToWorld)
{
  // World -> TC: keep n.(x - o) >= 0 with x = A p + b (p in TC) becomes
  // (A^T n).p + n.(b - o) >= 0.
  for (int i = 0; i < planes->GetNumberOfItems(); ++i)
  {
    vtkPlane* plane = planes->GetItem(i);
    double n[3], o[3];
    plane->GetNormal(n);
    plane->GetOrigin(o);
    std::array<double, 4> planeTC{};
    for (int c = 0; c < 3; ++c)
    {
      planeTC[c] = n[0] * tcToWorld[c] + n[1] * tcToWorld[4 + c] + n[2] * tcToWorld[8 + c];
    }
    planeTC[3] =
      n[0] * (tcToWorld[3] - o[0]) + n[1] * (tcToWorld[7] - o[1]) + n[2] * (tcToWorld[11] - o[2]);
    this->ClippingPlanesTC.push_back(planeTC);
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    this->ClippingPlanesWorld.push_back({ { o[0], o[1], o[2], 0.0 } });
    this->ClippingPlanesWorld.push_back({ { n[0] / length, n[1] / length, n[2] / length, 0.0 } });
  }
}
