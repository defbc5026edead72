// A volume split into two pieces (one process's share each, as ParaView's ranks hold them)
// renders as the whole when each piece's mapper knows the whole extent (WholeExtent): its
// samples lie on the whole's lattice. Each piece is drawn alone into a float framebuffer,
// the two composited front to back on the CPU (C = C_front + (1 - A_front) C_back,
// premultiplied), against the whole drawn the same way: no 8-bit framebuffer in between.
#include "RayMarchTestUtilities.h"
#include "TestPhantomFloatStage.h"

#include "vtkRayMarchVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkExtractVOI.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct PiecesStage : raymarch_test::PhantomFloatStage
{
  // The premultiplied RGBA float image of `extent` (a piece of the image, or all of it),
  // with `ghostLayers` layers of ghost cells (vtkGhostType) beyond each face it shares with
  // the rest of the image.
  std::vector<float> Render(const int extent[6],
    bool wholeLattice,
    bool jitter,
    int ghostLayers = 0)
  {
    const int* whole = this->Image->GetExtent();
    int padded[6];
    for (int a = 0; a < 3; ++a)
    {
      padded[2 * a] = std::max(whole[2 * a], extent[2 * a] - ghostLayers);
      padded[2 * a + 1] = std::min(whole[2 * a + 1], extent[2 * a + 1] + ghostLayers);
    }
    vtkNew<vtkExtractVOI> piece;
    piece->SetInputData(this->Image);
    piece->SetVOI(padded[0], padded[1], padded[2], padded[3], padded[4], padded[5]);
    piece->Update();
    vtkImageData* data = piece->GetOutput();
    if (ghostLayers > 0)
    {
      // Cell (i, j, k) is a ghost where it lies outside the piece's own cells.
      vtkNew<vtkUnsignedCharArray> ghosts;
      ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
      ghosts->SetNumberOfTuples(data->GetNumberOfCells());
      vtkIdType id = 0;
      for (int k = padded[4]; k < std::max(padded[5], padded[4] + 1); ++k)
      {
        for (int j = padded[2]; j < std::max(padded[3], padded[2] + 1); ++j)
        {
          for (int i = padded[0]; i < std::max(padded[1], padded[0] + 1); ++i, ++id)
          {
            const bool own = i >= extent[0] && i < extent[1] && j >= extent[2] && j < extent[3] &&
              k >= extent[4] && k < extent[5];
            ghosts->SetValue(id, own ? 0 : vtkDataSetAttributes::DUPLICATECELL);
          }
        }
      }
      data->GetCellData()->AddArray(ghosts);
    }
    vtkNew<vtkRayMarchVolumeMapper> mapper;
    mapper->SetInputData(data);
    mapper->SetAutoAdjustSampleDistances(0);
    mapper->SetSampleDistance(0.7);
    mapper->SetUseJittering(jitter);
    if (wholeLattice)
    {
      mapper->SetWholeExtent(this->Image->GetExtent());
    }
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(this->Property);
    this->Renderer->AddVolume(volume);
    auto pixels = raymarch_test::RenderVolumeToFloat(this->Window, this->Renderer, volume);
    this->Renderer->RemoveVolume(volume);
    return pixels;
  }

  // The two pieces of the image split at the middle point plane of `axis` (they share it),
  // composited in visibility order, and the PSNR (RGB, on 0..255) against the whole.
  double SplitPSNR(int axis, bool wholeLattice, bool jitter, int ghostLayers = 0)
  {
    const int* whole = this->Image->GetExtent();
    std::array<int, 6> low{}, high{};
    std::copy(whole, whole + 6, low.begin());
    std::copy(whole, whole + 6, high.begin());
    const int middle = (whole[2 * axis] + whole[2 * axis + 1]) / 2;
    low[2 * axis + 1] = middle;
    high[2 * axis] = middle;
    const auto reference = this->Render(whole, false, jitter);
    auto front = this->Render(low.data(), wholeLattice, jitter, ghostLayers);
    auto back = this->Render(high.data(), wholeLattice, jitter, ghostLayers);
    // The piece nearer the camera along the split axis is in front.
    double position[3], origin[3], spacing[3];
    this->Renderer->GetActiveCamera()->GetPosition(position);
    this->Image->GetOrigin(origin);
    this->Image->GetSpacing(spacing);
    if (position[axis] > origin[axis] + middle * spacing[axis])
    {
      std::swap(front, back);
    }
    double squared = 0.0;
    size_t count = 0;
    for (size_t p = 0; p < reference.size(); p += 4)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double composited = front[p + c] + (1.0 - front[p + 3]) * back[p + c];
        const double d = 255.0 * (composited - reference[p + c]);
        squared += d * d;
        ++count;
      }
    }
    const double rmse = std::sqrt(squared / count);
    return rmse > 0.0 ? 20.0 * std::log10(255.0 / rmse) : 1000.0;
  }
};
}

// On the whole's lattice the pieces give the whole's image (>= 60 dB, the bar for
// ranks); with each piece restarting its rays at its own entry (no WholeExtent) the seam shows.
TEST(Pieces, OnTheWholeLatticeTheyCompositeToTheWhole)
{
  PiecesStage stage;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (bool jitter : { false, true })
    {
      const double lattice = stage.SplitPSNR(axis, true, jitter);
      const double restarted = stage.SplitPSNR(axis, false, jitter);
      std::cout << "axis " << axis << (jitter ? " jittered" : "") << ": " << lattice
                << " dB on the whole lattice, " << restarted << " dB restarted\n";
      EXPECT_GE(lattice, 60.0) << "axis " << axis << " jitter " << jitter;
      EXPECT_GT(lattice, restarted) << "axis " << axis << " jitter " << jitter;
    }
  }
}

// Shaded, the gradients at the seam need the neighbour's points: with one ghost layer each
// side (read, not marched) the pieces give the whole's image; without, each piece's gradient
// is one-sided at its faces.
TEST(Pieces, GhostLayersGiveTheSeamItsGradients)
{
  PiecesStage stage;
  stage.Property->ShadeOn();
  for (int axis = 0; axis < 3; ++axis)
  {
    const double ghosts = stage.SplitPSNR(axis, true, false, 1);
    const double none = stage.SplitPSNR(axis, true, false, 0);
    std::cout << "axis " << axis << ", shaded: " << ghosts << " dB with a ghost layer, " << none
              << " dB without\n";
    EXPECT_GE(ghosts, 60.0) << "axis " << axis;
    EXPECT_GT(ghosts, none) << "axis " << axis;
  }
}

// A whole extent that does not hold the input's extent is refused with an error.
TEST(Pieces, AWholeExtentSmallerThanTheInputIsRefused)
{
  PiecesStage stage;
  vtkNew<vtkRayMarchVolumeMapper> mapper;
  mapper->SetInputData(stage.Image);
  mapper->SetWholeExtent(0, 10, 0, 10, 0, 10);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(stage.Property);
  stage.Renderer->AddVolume(volume);
  raymarch_test::Messages messages(mapper);
  stage.Window->Render();
  EXPECT_EQ(raymarch_test::Messages::Count(messages.Errors, "does not hold the input's extent"), 1u)
    << messages.Errors;
}
