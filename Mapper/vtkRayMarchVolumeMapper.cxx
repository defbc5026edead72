#include "vtkRayMarchVolumeMapper.h"

#include "vtkRayMarchBrickImages.h"
#include "vtkRayMarchBrickLayout.h"
#include "vtkRayMarchCellLattice.h"
#include "vtkRayMarchColumnMajor.h"
#include "vtkRayMarchContextResources.h"
#include "vtkRayMarchFeatureSelector.h"
#include "vtkRayMarchFrameSignature.h"
#include "vtkRayMarchLighting.h"
#include "vtkRayMarchOccupancyGrid.h"
#include "vtkRayMarchRaySetup.h"
#include "vtkRayMarchShaderComposer.h"

#include "vtkAutoInit.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredData.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>

// The mapper draws with OpenGL: make sure the OpenGL render window factory is registered
// for programs that link this module but forget vtk_module_autoinit.
VTK_MODULE_INIT(vtkRenderingOpenGL2);

vtkStandardNewMacro(vtkRayMarchVolumeMapper);

namespace
{
// (value - min) / (max - min), not clamped to [0, 1] (VTK compares and differences such
// densities as they are), bounded to +-1e30 so that float keeps it finite; `constant` for a
// constant volume.
float UnclampedDensity(double value, const double range[2], float constant)
{
  const double width = range[1] - range[0];
  if (!(width > 0.0))
  {
    return constant;
  }
  return static_cast<float>(std::min(std::max((value - range[0]) / width, -1e30), 1e30));
}

// The point extent of the image's cells that are not ghosts (vtkGhostType's DUPLICATECELL),
// which lie inside a shell of ghost layers: the first and the last such cell in memory
// order are its corners (cells i..j hold points i..j + 1). The image's extent when it has no
// ghost cells; false when every cell is a ghost.
bool NonGhostExtent(vtkImageData* image, int owned[6])
{
  image->GetExtent(owned);
  auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
    image->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  if (!ghosts || ghosts->GetNumberOfTuples() != image->GetNumberOfCells())
  {
    return true;
  }
  int pointExtent[6];
  image->GetExtent(pointExtent);
  const vtkIdType cells = ghosts->GetNumberOfTuples();
  vtkIdType first = 0;
  while (first < cells && (ghosts->GetValue(first) & vtkDataSetAttributes::DUPLICATECELL))
  {
    ++first;
  }
  if (first == cells)
  {
    return false;
  }
  vtkIdType last = cells - 1;
  while (ghosts->GetValue(last) & vtkDataSetAttributes::DUPLICATECELL)
  {
    --last;
  }
  int low[3], high[3];
  vtkStructuredData::ComputeCellStructuredCoordsForExtent(first, pointExtent, low);
  vtkStructuredData::ComputeCellStructuredCoordsForExtent(last, pointExtent, high);
  for (int a = 0; a < 3; ++a)
  {
    if (pointExtent[2 * a] < pointExtent[2 * a + 1]) // an axis with cells
    {
      owned[2 * a] = low[a];
      owned[2 * a + 1] = high[a] + 1;
    }
  }
  return true;
}

}

// One frame of progressive refinement: committed to its schedule once drawn (its signature
// kept); a frame that stopped half way (an error) leaves the sum unknown: a restart.
struct vtkRayMarchProgressiveFrame
{
  vtkRayMarchProgressiveRefinement* Schedule = nullptr; // null: refinement off
  vtkRayMarchFrameSignature* Committed = nullptr;       // the last committed frame's
  vtkRayMarchProgressiveRefinement::Plan Plan;
  vtkRayMarchFrameSignature Signature;
  bool Drawn = false;

  vtkRayMarchProgressiveFrame() = default;
  vtkRayMarchProgressiveFrame(const vtkRayMarchProgressiveFrame&) = delete;
  vtkRayMarchProgressiveFrame& operator=(const vtkRayMarchProgressiveFrame&) = delete;
  ~vtkRayMarchProgressiveFrame()
  {
    if (this->Schedule && this->Drawn)
    {
      this->Schedule->Commit(this->Plan);
      *this->Committed = std::move(this->Signature);
    }
    else if (this->Schedule)
    {
      this->Schedule->Reset();
    }
  }
};

//------------------------------------------------------------------------------
class vtkRayMarchVolumeMapper::vtkInternals
{
public:
  // What the mapper keeps in each render window it draws in (a window's OpenGL objects
  // live in its own context).
  std::map<vtkOpenGLRenderWindow*, std::unique_ptr<vtkRayMarchContextResources>> Contexts;
  vtkRayMarchContextResources* Last = nullptr; // the resources of the last frame drawn
  vtkSmartPointer<vtkDataArray> LookupTable;
  vtkSmartPointer<vtkImageData> JitterNoiseImage;
  vtkRayMarchCellLattice CellLattice; // what cell scalars are rendered as
  vtkSmartPointer<vtkImageData> MaskInput;
  vtkRayMarchCellLattice MaskLattice; // a cell mask's
  vtkShaderProgram* LastProgram = nullptr;
  std::string FragmentShader;
  std::string VertexShader;
  vtkRayMarchFeatureSet Features;
  bool HaveShader = false;
  int VolumeUploads = 0; // over every context
  int TableBuilds = 0;
  // The (cap, step) pair the truncation warning was last given for.
  std::array<double, 2> WarnedTruncation{ { -1.0, -1.0 } };
  // The step the "longer than every ray" warning was last given for.
  double WarnedLongStep = -1.0;
  double WarnedIsoValue = std::numeric_limits<double>::quiet_NaN();
  bool WarnedNoSampleShading = false; // multisampled, without per-sample coverage
  bool WarnedNoIsoValues = false;
  bool LastTableLookupRefined = false;     // the last frame chose the refined lookup
  bool LastFrameSkippedEmptySpace = false; // the last draw's shader leapt empty blocks
  double Step = 0.0; // the step of the frame being drawn (GetActualSampleDistance)
  // vtkGPUVolumeRayCastMapper's frame timing (ComputeReductionFactor).
  double ReductionFactor = 1.0;
  double TimeToDraw = 0.0;
  double SmallTimeToDraw = 0.0; // frames given less than a second
  double BigTimeToDraw = 0.0;
  bool OnlyDrewMean = false; // the last frame drew the converged mean, marching nothing
  bool Converged = false;    // the last frame completed progressive refinement
  // Bricking (RenderBricks): the layout, the bricks' images, the brick RenderFrame draws
  // (-1: the whole volume) and the whole's scalars meanwhile, whether it drew.
  vtkRayMarchBrickLayout BrickLayout;
  vtkRayMarchBrickImages BrickImages;
  vtkRayMarchBrickImages MaskBrickImages;   // the mask's, in the same bricks
  vtkDataArray* WholeMaskScalars = nullptr; // the mask's scalars while the bricks are drawn
  int CurrentBrick = -1;
  bool BricksReadFront = false; // this frame's bricks are drawn front to back, under
  // Progressive refinement of a bricked frame: the step and noise rotation of every brick.
  bool BrickProgressive = false;
  double BrickProgressiveStep = 0.0;
  double BrickRotation = 0.0;
  vtkRayMarchFeatureSet BrickFeatures; // the last brick's
  vtkDataArray* WholeScalars = nullptr;
  bool FrameDrawn = false;
  int BrickCount = 1;                    // of the last frame
  int EmptyBrickCount = 0;               // of them, those neither uploaded nor marched
  int StreamedBrickCount = 0;            // bricks freed to make room under GPUMemoryBudget
  std::vector<long long> BrickLastDrawn; // per brick, when it was last drawn (BrickClock)
  long long BrickClock = 0;
  std::array<double, 2> WarnedBudget{ { -1.0, -1.0 } }; // (budget, need) last warned of

  vtkRayMarchContextResources& ContextOf(vtkOpenGLRenderWindow* window)
  {
    auto& resources = this->Contexts[window];
    if (!resources)
    {
      resources.reset(new vtkRayMarchContextResources);
    }
    return *resources;
  }

  // Free `window`'s objects, its context being current (VTK's contract). VTK also calls
  // this with no window while a window starts; then nothing is freed: each window's
  // objects are freed with it, in its own context.
  void Release(vtkWindow* window)
  {
    auto it = this->Contexts.find(static_cast<vtkOpenGLRenderWindow*>(window));
    if (!window || it == this->Contexts.end())
    {
      return;
    }
    it->second->ReleaseGraphicsResources(window);
    if (this->Last == it->second.get())
    {
      this->Last = nullptr;
      this->LastProgram = nullptr;
    }
    this->Contexts.erase(it);
  }
};

//------------------------------------------------------------------------------
vtkRayMarchVolumeMapper::vtkRayMarchVolumeMapper()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkRayMarchVolumeMapper::~vtkRayMarchVolumeMapper() = default;

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetLookupTable(vtkDataArray* rgba)
{
  if (this->Internals->LookupTable != rgba)
  {
    this->Internals->LookupTable = rgba;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkDataArray* vtkRayMarchVolumeMapper::GetLookupTable() const
{
  return this->Internals->LookupTable;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetJitterNoiseImage(vtkImageData* image)
{
  if (this->Internals->JitterNoiseImage != image)
  {
    this->Internals->JitterNoiseImage = image;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkRayMarchVolumeMapper::GetJitterNoiseImage() const
{
  return this->Internals->JitterNoiseImage;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetMaskInput(vtkImageData* mask)
{
  if (this->Internals->MaskInput != mask)
  {
    this->Internals->MaskInput = mask;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkRayMarchVolumeMapper::GetMaskInput() const
{
  return this->Internals->MaskInput;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::GetLastFrameSkippedEmptySpace() const
{
  return this->Internals->LastFrameSkippedEmptySpace;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::LeapsPay(const vtkRayMarchFeatureSet& features,
  const vtkRayMarchContextResources& gpu,
  vtkImageData* image) const
{
  // Only the bare sample is cheap enough for the lookups to lose (AutomaticEmptySpaceSkipping).
  const bool bareSample = !features.Shading && !features.GradientOpacity &&
    !features.TransferFunction2D && !features.LabelMap && features.ComponentCount == 1;
  if (!this->AutomaticEmptySpaceSkipping || !bareSample)
  {
    return true;
  }
  const double* spacing = image->GetSpacing();
  const double voxel =
    std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  const double stepInVoxels = voxel > 0.0 ? this->Internals->Step / voxel : 0.0;
  return vtkRayMarchOccupancyGrid::LeapsPay(gpu.Occupancy.GetEmptyShare(), stepInVoxels);
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::GetLastTableLookupRefined() const
{
  return this->Internals->LastTableLookupRefined;
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeMapper::GetEmptyBlockShare() const
{
  const vtkRayMarchContextResources* last = this->Internals->Last;
  return this->EmptySpaceSkipping && last ? last->Occupancy.GetEmptyShare() : 0.0;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::GetNumberOfBricks() const
{
  return this->Internals->BrickCount;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::GetNumberOfStreamedBricks() const
{
  return this->Internals->StreamedBrickCount;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::GetNumberOfEmptyBricks() const
{
  return this->Internals->EmptyBrickCount;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::GetVolumeUploadCount() const
{
  return this->Internals->VolumeUploads;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::GetTableBuildCount() const
{
  return this->Internals->TableBuilds;
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkRayMarchVolumeMapper::GetLastShaderProgram() const
{
  return this->Internals->LastProgram;
}

//------------------------------------------------------------------------------
const char* vtkRayMarchVolumeMapper::GetLastFragmentShaderSource() const
{
  return this->Internals->FragmentShader.c_str();
}

//------------------------------------------------------------------------------
double* vtkRayMarchVolumeMapper::GetBounds()
{
  this->Superclass::GetBounds();
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image || image->GetNumberOfPoints() == 0)
  {
    return this->Bounds;
  }
  // The box the rays march: the points' box, and one voxel wide across an axis of one
  // point (vtkRayMarchRaySetup), so that VTK's automatic clipping range holds it.
  int extent[6];
  image->GetExtent(extent);
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    const bool single = extent[2 * a] == extent[2 * a + 1];
    lo[a] = extent[2 * a] - (single ? 0.5 : 0.0);
    hi[a] = extent[2 * a + 1] + (single ? 0.5 : 0.0);
  }
  vtkMath::UninitializeBounds(this->Bounds);
  for (int corner = 0; corner < 8; ++corner)
  {
    const double index[3] = {
      (corner & 1) ? hi[0] : lo[0], (corner & 2) ? hi[1] : lo[1], (corner & 4) ? hi[2] : lo[2]
    };
    double x[3];
    image->TransformContinuousIndexToPhysicalPoint(index, x);
    for (int a = 0; a < 3; ++a)
    {
      if (corner == 0 || x[a] < this->Bounds[2 * a])
      {
        this->Bounds[2 * a] = x[a];
      }
      if (corner == 0 || x[a] > this->Bounds[2 * a + 1])
      {
        this->Bounds[2 * a + 1] = x[a];
      }
    }
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetSampleDistance(double distance)
{
  if (!std::isfinite(distance) || !(distance > 0.0))
  {
    vtkErrorMacro("SampleDistance must be > 0 and finite, not " << distance << "; it stays "
                                                                << this->SampleDistance);
    return;
  }
  distance = std::max(distance, 1e-12);
  if (this->SampleDistance != distance)
  {
    this->SampleDistance = distance;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeMapper::GetActualSampleDistance() const
{
  return this->Internals->Step;
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeMapper::StepFor(vtkImageData* image, vtkVolume* vol)
{
  if (!this->AutoAdjustSampleDistances)
  {
    if (this->LockSampleDistanceToInputSpacing)
    {
      // VTK 9.1: half the mean spacing, less for volumes under 100 voxels a side
      // (vtkVolumeMapper::SpacingAdjustedSampleDistance).
      double spacing[3];
      image->GetSpacing(spacing);
      int extent[6];
      image->GetExtent(extent);
      return std::max(this->SpacingAdjustedSampleDistance(spacing, extent), 1e-12);
    }
    return this->SampleDistance;
  }
  // vtkOpenGLGPUVolumeRayCastMapper 9.1 (UpdateSamplingDistance, still frames): the smallest
  // spacing, each axis scaled by the length of its column of the volume's matrix.
  const double* spacing = image->GetSpacing();
  vtkMatrix4x4* matrix = vol->GetMatrix();
  double step = VTK_DOUBLE_MAX;
  for (int a = 0; a < 3; ++a)
  {
    const double column[3] = {
      matrix->GetElement(0, a), matrix->GetElement(1, a), matrix->GetElement(2, a)
    };
    step = std::min(step, std::abs(spacing[a] * vtkMath::Norm(column)));
  }
  if (!(std::isfinite(step) && step > 0.0))
  {
    return this->SampleDistance;
  }
  // To go faster (reduction factor < 1), longer steps: step / factor.
  const double factor = this->Internals->ReductionFactor;
  return std::max(factor < 1.0 && factor > 0.0 ? step / factor : step, 1e-12);
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Release(window);
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  // As vtkGPUVolumeRayCastMapper 9.1: the reduction factor from the time the volume was
  // given and the last frames' times, then the frame, timed on the CPU as VTK times it. A
  // frame with a budget (AutoAdjustSampleDistances, less than a second) waits for the GPU
  // before the clock stops (glFinish): the CPU alone only queues the work (on llvmpipe it
  // saw a third of a 160 ms frame and never reduced, while VTK's own frame, which waits for
  // its work, did), and the budget is about the frame the user sees.
  const double allocated = vol->GetAllocatedRenderTime();
  this->ComputeReductionFactor(allocated);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  this->Internals->LastFrameSkippedEmptySpace = false; // any draw (brick) of it sets it
  this->RenderFrame(ren, vol);
  if (this->AutoAdjustSampleDistances && allocated < 1.0)
  {
    glFinish();
  }
  timer->StopTimer();
  vtkInternals& in = *this->Internals;
  if (!in.OnlyDrewMean) // a converged frame's time says nothing about a marched one
  {
    in.TimeToDraw = timer->GetElapsedTime();
    (allocated < 1.0 ? in.SmallTimeToDraw : in.BigTimeToDraw) = in.TimeToDraw;
  }
  if (in.Converged)
  {
    int frames = this->GetProgressiveFrameCount();
    this->InvokeEvent(ProgressiveRefinementConvergedEvent, &frames);
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetProgressiveFirstStep(double step)
{
  if (!std::isfinite(step) || step < 0.0)
  {
    vtkErrorMacro("ProgressiveFirstStep must be >= 0 (0: no preview) and finite, not "
      << step << "; it stays " << this->ProgressiveFirstStep);
    return;
  }
  if (this->ProgressiveFirstStep != step)
  {
    this->ProgressiveFirstStep = step;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::GetProgressiveFrameCount() const
{
  const vtkRayMarchProgressiveRefinement* p = this->ActiveProgressiveSchedule();
  return p ? p->GetFrameCount() : 0;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::GetProgressiveLevel() const
{
  const vtkRayMarchProgressiveRefinement* p = this->ActiveProgressiveSchedule();
  return p ? p->GetLevel() : 0;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::GetProgressiveRefinementConverged() const
{
  const vtkRayMarchProgressiveRefinement* p = this->ActiveProgressiveSchedule();
  return p && p->IsConverged();
}

//------------------------------------------------------------------------------
const vtkRayMarchProgressiveRefinement* vtkRayMarchVolumeMapper::ActiveProgressiveSchedule() const
{
  // The schedule of the window drawn last, while progressive refinement is on.
  const vtkRayMarchContextResources* last = this->Internals->Last;
  return this->ProgressiveRefinement && last ? &last->Progressive : nullptr;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::ComputeReductionFactor(double allocatedTime)
{
  // vtkOpenGLGPUVolumeRayCastMapper::ComputeReductionFactor (VTK 9.1), the same steps.
  vtkInternals& in = *this->Internals;
  if (!this->AutoAdjustSampleDistances)
  {
    in.ReductionFactor = 1.0 / this->ImageSampleDistance;
    return;
  }
  if (in.TimeToDraw == 0.0)
  {
    return; // the first frame keeps its factor
  }
  double timeToDraw = allocatedTime < 1.0 ? in.SmallTimeToDraw : in.BigTimeToDraw;
  if (allocatedTime < 1.0 && timeToDraw == 0.0)
  {
    timeToDraw = in.BigTimeToDraw / 3.0;
  }
  if (timeToDraw == 0.0)
  {
    timeToDraw = 10.0;
  }
  const double fullTime = timeToDraw / in.ReductionFactor;
  double factor = std::min((allocatedTime / fullTime + in.ReductionFactor) / 2.0, 1.0);
  // VTK's discrete steps, so that the sample distance does not flicker (unless continuous).
  if (!this->ContinuousReductionFactor)
  {
    factor = factor < 0.2 ? 0.1 : (factor < 0.5 ? 0.2 : (factor < 1.0 ? 0.5 : factor));
  }
  if (1.0 / factor > this->MaximumImageSampleDistance)
  {
    factor = 1.0 / this->MaximumImageSampleDistance;
  }
  if (1.0 / factor < this->MinimumImageSampleDistance)
  {
    factor = 1.0 / this->MinimumImageSampleDistance;
  }
  in.ReductionFactor = factor;
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeMapper::GetReductionFactor() const
{
  return this->Internals->ReductionFactor;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::RenderFrame(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  in.OnlyDrewMean = false;
  in.Converged = false;
  in.FrameDrawn = false;
  vtkImageData* image = nullptr;
  vtkDataArray* scalars = nullptr;
  bool cellData = false;
  if (!this->ValidateInput(image, scalars, cellData))
  {
    return;
  }
  // Cell scalars are drawn as the point scalars of the cell centres' lattice (VTK 9.1's
  // texture of the cell dimensions), over the input's box.
  vtkImageData* input = image;
  if (cellData)
  {
    std::string latticeError;
    image = in.CellLattice.Update(input, scalars, latticeError);
    if (!image)
    {
      vtkErrorMacro(<< latticeError);
      return;
    }
  }
  vtkVolumeProperty* property = vol->GetProperty();
  if (this->BlendMode == ISOSURFACE_BLEND &&
    property->GetIsoSurfaceValues()->GetNumberOfContours() == 0)
  {
    // As vtkGPUVolumeRayCastMapper 9.1: nothing to draw (and no error), but say so once.
    if (!in.WarnedNoIsoValues)
    {
      vtkWarningMacro("isosurface blend without iso values draws nothing: set one with "
                      "vtkVolumeProperty::GetIsoSurfaceValues()->SetValue(0, value)");
      in.WarnedNoIsoValues = true;
    }
    return;
  }
  if (InsideDepthPeeling(vol))
  {
    vtkErrorMacro("the renderer peels volumes with its translucent geometry "
                  "(UseDepthPeeling and UseDepthPeelingForVolumes), which this mapper cannot "
                  "take part in: turn UseDepthPeelingForVolumes off (the volume is then drawn "
                  "after the translucent geometry) or use vtkGPUVolumeRayCastMapper");
    return;
  }
  in.Step = this->StepFor(input, vol);
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("no OpenGL render window: this mapper needs an OpenGL 3.2 context");
    return;
  }
  vtkRayMarchContextResources& frameResources = in.ContextOf(window);
  if (in.CurrentBrick < 0)
  {
    in.Last = &frameResources;
    vtkOpenGLClearErrorMacro();
    if (this->RenderBricks(ren, vol, window, frameResources, image, scalars, cellData))
    {
      return;
    }
  }
  // A brick (RenderBricks) is drawn as a piece of the input, with its own resources.
  const bool brick = in.CurrentBrick >= 0;
  vtkRayMarchContextResources& gpu =
    brick ? *frameResources.Bricks[in.CurrentBrick] : frameResources;
  if (brick)
  {
    image = in.BrickImages.GetImage(in.CurrentBrick);
    scalars = in.BrickImages.GetScalars(in.CurrentBrick);
  }

  // The 3D texture, uploaded only when the input changed.
  std::string error;
  const int uploads = gpu.Volume.GetUploadCount();
  gpu.Volume.SetMemoryLimit(static_cast<long long>(this->VolumeMemoryLimit));
  gpu.Volume.SetVTKValueScale(this->VTKCompatible != 0);
  gpu.Volume.SetVTKComponentStorage(this->VTKCompatible != 0);
  gpu.Volume.SetRangeSource(brick ? in.WholeScalars : nullptr);
  // A large conversion is reported as VTK's filters report theirs: ProgressEvent, GetProgress.
  auto progress = [this](double fraction, const std::string& what)
  {
    this->SetProgressText(what.c_str());
    this->UpdateProgress(fraction);
  };
  if (!gpu.Volume.Update(window, image, scalars, error, progress))
  {
    vtkErrorMacro("cannot render this volume: " << error);
    return;
  }
  in.VolumeUploads += gpu.Volume.GetUploadCount() - uploads;
  gpu.Volume.SetLinearInterpolation(property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION);

  int width, height, originX, originY;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  if (width < 1 || height < 1)
  {
    return;
  }

  // Progressive refinement: what this frame does; once converged, only the mean is drawn. A
  // brick takes its frame's (RenderBricks').
  vtkRayMarchProgressiveFrame progressive;
  if (this->ProgressiveRefinement && !brick &&
    !this->BeginProgressiveFrame(ren, vol, window, gpu, image, scalars, progressive))
  {
    return;
  }
  if (brick && in.BrickProgressive)
  {
    in.Step = in.BrickProgressiveStep;
  }

  // Rays: matrices, the data's box and the clipping planes, in texture coordinates; for a
  // piece of a larger whole, the whole's box too, and the piece's own part of the image
  // (without its ghost layers).
  int wholeExtent[6];
  int ownedExtent[6];
  if (!this->PieceWholeExtent(input, wholeExtent))
  {
    return;
  }
  if (cellData)
  {
    // Pieces are point lattices here (ParaView's volume representation's): cell scalars of a
    // piece of a larger whole would need the cell lattice's own whole extent.
    int extent[6];
    input->GetExtent(extent);
    if (!std::equal(extent, extent + 6, wholeExtent))
    {
      vtkErrorMacro("cell scalars of a piece of a larger whole (WholeExtent or the pipeline's "
                    "WHOLE_EXTENT beyond the input's extent) are not supported");
      return;
    }
  }
  if (!NonGhostExtent(brick ? input : image, ownedExtent))
  {
    vtkErrorMacro("every cell of the input is a ghost cell (vtkGhostType): nothing to draw");
    return;
  }
  if (brick)
  {
    // The brick's own cells, of those the input owns.
    const auto& owned = in.BrickLayout.GetBricks()[in.CurrentBrick].Owned;
    for (int a = 0; a < 3; ++a)
    {
      ownedExtent[2 * a] = std::max(ownedExtent[2 * a], owned[2 * a]);
      ownedExtent[2 * a + 1] = std::min(ownedExtent[2 * a + 1], owned[2 * a + 1]);
      if (ownedExtent[2 * a] > ownedExtent[2 * a + 1])
      {
        in.FrameDrawn = true; // nothing of this brick is the input's own: nothing to draw
        return;
      }
    }
  }
  vtkRayMarchRaySetup rays;
  if (!rays.Compute(image,
        vol->GetMatrix(),
        ren->GetActiveCamera(),
        ren->GetTiledAspectRatio(),
        this->ClippingPlanes,
        cellData ? nullptr : wholeExtent,
        cellData ? nullptr : ownedExtent,
        cellData))
  {
    vtkErrorMacro("the input image has no points");
    return;
  }

  // The shader variant for this scene, and its program.
  int lightCount = 0;
  const int lightComplexity = vtkRayMarchLighting::Complexity(ren, lightCount);
  if (property->GetShade(0) && lightCount > vtkRayMarchLighting::MaximumLights)
  {
    vtkErrorMacro("shading takes at most " << vtkRayMarchLighting::MaximumLights
                                           << " lights that are on, as VTK 9.1's; the renderer has "
                                           << lightCount);
    return;
  }
  // VTK shades the composite and isosurface blends (the lab's isosurface has its own light).
  const bool vtkShaded = property->GetShade(0) &&
    (this->BlendMode == COMPOSITE_BLEND ||
      (this->BlendMode == ISOSURFACE_BLEND && this->IsoSurfaceModel == VTK_ISOSURFACE));
  if (vtkShaded && !ren->GetTwoSidedLighting() && this->VTKCompatible)
  {
    vtkErrorMacro("one-sided lighting (vtkRenderer::TwoSidedLightingOff) cannot be rendered as "
                  "vtkGPUVolumeRayCastMapper 9.1 renders it: it lights with the gradient, which "
                  "points into the denser side, and takes pow() of the negative N.H there, "
                  "which GLSL leaves undefined. Turn TwoSidedLighting on, or VTKCompatible off "
                  "(ours then lights the surface that faces out)");
    return;
  }
  vtkRayMarchFeatureSelection selection;
  if (!vtkRayMarchFeatureSelector::Select(this,
        property,
        vtkRayMarchFeatureSelector::SceneHasOtherProps(ren, vol),
        static_cast<int>(rays.ClippingPlanesTC.size()),
        gpu.Volume.GetScalarRange(),
        selection,
        this->ImageSampleDistance != 1.0 || progressive.Schedule ? 0 : FrameSamples(),
        lightComplexity,
        scalars->GetNumberOfComponents()))
  {
    vtkErrorMacro(<< selection.Error);
    return;
  }
  if (progressive.Schedule || (brick && in.BrickProgressive))
  {
    selection.Features.Jitter = true; // each frame of the mean its own rotation
  }
  selection.Features.Piece = rays.Piece;
  selection.Features.Brick = brick;
  selection.Features.BrickReadsFront = brick && in.BricksReadFront;
  const std::string brickRefusal = brick ? this->BrickRefusal(selection.Features) : "";
  if (!brickRefusal.empty())
  {
    vtkErrorMacro("a volume drawn in bricks (MaximumBrickSize "
      << this->MaximumBrickSize << ", or past one texture) cannot render " << brickRefusal);
    return;
  }
  if (selection.Features.Cropping && !image->GetDirectionMatrix()->IsIdentity())
  {
    vtkErrorMacro("cropping an image with a direction matrix is not supported: its cropping "
                  "planes are along the data's axes");
    return;
  }
  this->WarnAboutIsoValues(selection, gpu.Volume.GetScalarRange());
  const vtkRayMarchFeatureSet& features = selection.Features;

  // Classification, noise and occupancy, rebuilt only when what they hold changed.
  if (!this->UpdateClassification(window, gpu, frameResources, property, image, scalars, features))
  {
    return;
  }
  if (features.EmptySpaceSkipping &&
    (gpu.Occupancy.GetEmptyShare() == 0.0 || !this->LeapsPay(features, gpu, image)))
  {
    // No block to leap, or too few samples in them to pay for the lookups: the same samples
    // without the lookups (the lab's presets leave no block empty; skipping's shader took up
    // to 1.12 x the time there, docs/performance.md).
    selection.Features.EmptySpaceSkipping = false;
    selection.Features.InteriorEmptySpaceSkipping = false;
  }
  in.LastFrameSkippedEmptySpace = in.LastFrameSkippedEmptySpace || features.EmptySpaceSkipping;
  vtkShaderProgram* program = this->ReadyProgram(window, features);
  if (!program)
  {
    vtkErrorMacro("the ray-marching shader did not compile or link (see the messages above)");
    return;
  }
  if (features.BinaryMask || features.LabelMap)
  {
    // A brick's mask is its brick of the mask (RenderBricks checked and cut it).
    vtkDataArray* maskScalars = brick ? in.MaskBrickImages.GetScalars(in.CurrentBrick)
                                      : this->CheckedMaskScalars(input, cellData);
    vtkImageData* mask =
      brick ? in.MaskBrickImages.GetImage(in.CurrentBrick) : in.MaskInput.GetPointer();
    if (!maskScalars ||
      !this->UpdateMask(
        window, gpu, mask, maskScalars, cellData, brick ? in.WholeMaskScalars : nullptr))
    {
      return;
    }
  }
  const double cap = this->SampleCap(rays, features);

  // The depth of the opaque geometry drawn so far.
  if (features.OpaqueDepth && !brick) // RenderBricks took it before binding its target
  {
    gpu.Depth.Capture(window, originX, originY, width, height);
  }

  // Rays for a reduced viewport (ImageSampleDistance) drawn into an offscreen target, or
  // added to progressive refinement's sum.
  int rayViewport[4] = { originX, originY, width, height };
  // A brick draws into RenderBricks' target, already bound.
  vtkRayMarchReducedImage* offscreen = brick ? nullptr
    : progressive.Schedule                   ? &gpu.Accumulation
    : this->ImageSampleDistance != 1.0       ? &gpu.Reduced
                                             : nullptr;
  if (offscreen || brick)
  {
    vtkRayMarchReducedImage::ReducedSize(width, height, this->ImageSampleDistance, rayViewport + 2);
    rayViewport[0] = rayViewport[1] = 0;
  }
  if (offscreen)
  {
    if (!offscreen->Begin(window, rayViewport + 2, !progressive.Schedule || progressive.Plan.Clear))
    {
      vtkErrorMacro("cannot make the offscreen target of "
        << (progressive.Schedule ? "progressive refinement" : "ImageSampleDistance"));
      return;
    }
  }
  frameResources.Depth.SetFragmentViewport(rayViewport);

  // Uniforms, grouped by owner: the mapper's (rays, samples, planes, iso values), the
  // lighting's, then each resource binds its own texture.
  this->SetMapperUniforms(program, rays, selection, gpu.Volume.GetScalarRange(), cap, property);
  if (features.Cropping)
  {
    this->SetCroppingUniforms(program, input, cellData, brick ? image : nullptr);
  }
  if (features.ClippedVoxelIntensity)
  {
    this->SetClippedIntensityUniform(program, property, gpu.Volume);
  }
  if (features.CoverageSamples > 0)
  {
    vtkRayMarchProxyQuad::SetCoverageUniforms(
      program, features.CoverageSamples, originX, originY, width, height);
  }
  if (features.Shading)
  {
    vtkRayMarchLighting::SetUniforms(program, ren, property, rays);
  }
  if (features.LightComplexity >= 2)
  {
    vtkRayMarchLighting::SetSceneLightUniforms(
      program, ren, image, rays, features.LightComplexity, features.Piece ? wholeExtent : nullptr);
  }
  const bool gradientMagnitude =
    features.GradientOpacity || features.TransferFunction2D || features.LabelGradientOpacity;
  if (features.Shading || gradientMagnitude)
  {
    // VTK's normal under VTKCompatible, for VTK's lighting model (not the lab's isosurface).
    const bool vtkNormal =
      this->VTKCompatible && features.Blend != vtkRayMarchFeatureSet::BlendKind::IsoSurfaceLab;
    vtkRayMarchLighting::SetGradientUniforms(program,
      image,
      this->GradientStep,
      gradientMagnitude,
      features.Piece ? wholeExtent : nullptr,
      vtkNormal);
  }
  if (features.TransferFunction2D && property->GetDisableGradientOpacity())
  {
    // VTK 9.1 computes no gradient magnitude then: its 2D table is read at m = 0.
    const float none[3] = { 0.0f, 0.0f, 0.0f };
    program->SetUniform3f("in_gradientMagnitudeScale", none);
  }
  int dims[3];
  image->GetDimensions(dims);
  frameResources.Bind(program,
    features,
    dims,
    progressive.Schedule             ? progressive.Plan.Rotation
      : brick && in.BrickProgressive ? in.BrickRotation
                                     : this->JitterRotation,
    &gpu);
  if (features.BrickReadsFront)
  {
    vtkTextureObject* front = frameResources.BrickTarget.GetTexture();
    front->Activate();
    program->SetUniformi("in_frontImage", front->GetTextureUnit());
  }
  using DepthMode = vtkRayMarchProxyQuad::DepthMode;
  frameResources.Quad.Draw(window,
    program,
    rays.ScreenRectNDC,
    rayViewport[2],
    rayViewport[3],
    features.IsoSurfaceDepth                                 ? DepthMode::Write
      : vtkRayMarchShaderComposer::TestsEntryDepth(features) ? DepthMode::Test
                                                             : DepthMode::None,
    progressive.Schedule ? vtkRayMarchProxyQuad::BlendMode::Add
      : brick && vtkRayMarchBrickResolve::Resolves(features.Blend)
      ? vtkRayMarchBrickResolve::CombineMode(features.Blend)
      : features.BrickReadsFront ? vtkRayMarchProxyQuad::BlendMode::Under
                                 : vtkRayMarchProxyQuad::BlendMode::Over);
  if (features.BrickReadsFront)
  {
    frameResources.BrickTarget.GetTexture()->Deactivate();
    vtkRayMarchReducedImage::TextureBarrier(); // the next brick reads what this one drew
  }
  if (brick)
  {
    in.BrickFeatures = features; // what RenderBricks resolves the projections with
  }
  frameResources.Unbind(features, &gpu);
  if (offscreen)
  {
    offscreen->End(window, originX, originY, width, height, 1.0 / progressive.Plan.Divisor);
  }
  progressive.Drawn = true;
  in.FrameDrawn = true;
  in.Converged = progressive.Schedule && progressive.Plan.Converges;
  vtkOpenGLCheckErrorMacro("failed after rendering the volume");
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::BeginProgressiveFrame(vtkRenderer* ren,
  vtkVolume* vol,
  vtkOpenGLRenderWindow* window,
  vtkRayMarchContextResources& gpu,
  vtkImageData* image,
  vtkDataArray* scalars,
  vtkRayMarchProgressiveFrame& progressive)
{
  vtkInternals& in = *this->Internals;
  int width, height, originX, originY;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  const int viewport[4] = { originX, originY, width, height };
  progressive.Schedule = &gpu.Progressive;
  progressive.Committed = &gpu.ProgressiveSignature;
  progressive.Signature =
    vtkRayMarchFrameSignature::Of(ren, vol, this, image, scalars, viewport, in.Step, in.MaskInput);
  progressive.Plan = gpu.Progressive.Next(!progressive.Signature.Matches(gpu.ProgressiveSignature),
    this->ProgressiveFrames,
    this->ProgressiveFirstStep > in.Step,
    this->ProgressiveHalvings);
  using Refinement = vtkRayMarchProgressiveRefinement;
  if (progressive.Plan.What == Refinement::Kind::Show)
  {
    gpu.Accumulation.Draw(window, originX, originY, width, height, 1.0 / progressive.Plan.Divisor);
    progressive.Drawn = true;
    in.OnlyDrewMean = true;
    return false;
  }
  in.Step = progressive.Plan.What == Refinement::Kind::Preview
    ? this->ProgressiveFirstStep
    : std::ldexp(in.Step, -progressive.Plan.Level); // the level's step / 2^L
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::RenderBricks(vtkRenderer* ren,
  vtkVolume* vol,
  vtkOpenGLRenderWindow* window,
  vtkRayMarchContextResources& gpu,
  vtkImageData* image,
  vtkDataArray* scalars,
  bool cellData)
{
  vtkInternals& in = *this->Internals;
  in.BrickCount = 1;
  int dims[3];
  image->GetDimensions(dims);
  // The overlap: the gradient's taps (h N / (N - 1) voxels, vtkRayMarchLighting) and, for the
  // blends that start from the sample before a brick's first (isosurface crossings,
  // pre-integrated segments), one step (step / spacing voxels at most along an axis).
  const double* spacing = image->GetSpacing();
  // (Progressive refinement's preview may march at its own, longer step.)
  const bool primed = this->BlendMode == ISOSURFACE_BLEND || this->PreIntegration;
  const double longestStep =
    this->ProgressiveRefinement ? std::max(in.Step, this->ProgressiveFirstStep) : in.Step;
  double gradientVoxels = 0.0;
  double stepVoxels = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    gradientVoxels =
      std::max(gradientVoxels, this->GradientStep * dims[a] / std::max(dims[a] - 1.0, 1.0));
    stepVoxels = primed ? std::max(stepVoxels, longestStep / std::abs(spacing[a])) : 0.0;
  }
  const int overlap = vtkRayMarchBrickLayout::OverlapFor(gradientVoxels, stepVoxels);
  int size = this->MaximumBrickSize;
  if (size == 0)
  {
    gpu.Volume.SetMemoryLimit(static_cast<long long>(this->VolumeMemoryLimit));
    gpu.Volume.SetVTKComponentStorage(this->VTKCompatible != 0);
    // Bricks help only a volume too large: cell data and scalars of more components than a
    // texel holds are refused by the one texture's own checks.
    if (cellData || gpu.Volume.Fits(window, scalars, dims) ||
      scalars->GetNumberOfComponents() > vtkRayMarchVolumeTexture::MaximumComponents)
    {
      this->ReleaseBricks(window, gpu);
      return false; // one texture (cell data: its own checks refuse it)
    }
    size = this->AutomaticBrickSize(window, gpu, image, scalars, overlap);
    if (size == 0)
    {
      vtkErrorMacro("the volume fits neither one texture nor bricks of "
        << 2 * overlap + 2 << " points a side (the least that holds a cell and its overlap of "
        << overlap << "): raise VolumeMemoryLimit");
      return true;
    }
  }
  else if (dims[0] <= size && dims[1] <= size && dims[2] <= size)
  {
    this->ReleaseBricks(window, gpu);
    return false; // one brick: the volume as it is
  }
  if (cellData)
  {
    vtkErrorMacro("a volume drawn in bricks (MaximumBrickSize "
      << this->MaximumBrickSize << ", or past one texture) cannot render cell scalars");
    return true;
  }
  std::string error;
  if (!in.BrickLayout.Split(image->GetExtent(), size, overlap, error))
  {
    vtkErrorMacro("cannot split the volume into bricks: " << error);
    return true;
  }
  in.BrickImages.Update(image, scalars, in.BrickLayout);
  // The mask in the same bricks (a mask's dimensions are the input's).
  in.WholeMaskScalars = nullptr;
  if (in.MaskInput)
  {
    in.WholeMaskScalars = this->CheckedMaskScalars(image, false);
    if (!in.WholeMaskScalars)
    {
      return true;
    }
    in.MaskBrickImages.Update(in.MaskInput, in.WholeMaskScalars, in.BrickLayout);
  }
  else
  {
    in.MaskBrickImages.Clear();
  }
  gpu.Volume.ReleaseGraphicsResources(window); // the whole's texture, if it had one
  const size_t count = in.BrickLayout.GetBricks().size();
  while (gpu.Bricks.size() > count)
  {
    gpu.Bricks.back()->ReleaseGraphicsResources(window);
    gpu.Bricks.pop_back();
  }
  while (gpu.Bricks.size() < count)
  {
    gpu.Bricks.emplace_back(new vtkRayMarchContextResources);
  }

  // Back to front, for the camera in the volume's continuous point indices (world -> model
  // by the inverse of the volume's matrix, model -> index by the image's).
  vtkCamera* camera = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> worldToModel;
  vtkMatrix4x4::Invert(vol->GetMatrix(), worldToModel);
  auto toIndex = [&](const double world[3], double index[3])
  {
    const double point[4] = { world[0], world[1], world[2], 1.0 };
    double model[4];
    worldToModel->MultiplyPoint(point, model);
    image->TransformPhysicalPointToContinuousIndex(model, index);
  };
  const bool parallel = camera->GetParallelProjection() != 0;
  double eye[3];
  toIndex(camera->GetPosition(), eye);
  if (parallel)
  {
    double focal[3];
    toIndex(camera->GetFocalPoint(), focal);
    for (int a = 0; a < 3; ++a)
    {
      eye[a] = focal[a] - eye[a]; // the direction of projection
    }
  }

  // Each brick blended over the ones behind it in a float target (an 8-bit frame would round
  // at every brick), which is then drawn over the frame as one volume is: premultiplied
  // over, at ImageSampleDistance's size. The opaque geometry's depth is taken from the frame
  // before the target is bound.
  int width, height, originX, originY;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  if (width < 1 || height < 1)
  {
    return true;
  }
  const bool otherProps = vtkRayMarchFeatureSelector::SceneHasOtherProps(ren, vol);
  if (otherProps)
  {
    gpu.Depth.Capture(window, originX, originY, width, height);
  }
  // Progressive refinement: the frame's plan, its step and noise rotation for every brick
  // (once converged only the mean is drawn); its image is added to the sum (single-sampled,
  // as one texture's).
  vtkRayMarchProgressiveFrame progressive;
  in.BrickProgressive = false;
  if (this->ProgressiveRefinement)
  {
    if (!this->BeginProgressiveFrame(ren, vol, window, gpu, image, scalars, progressive))
    {
      return true;
    }
    in.BrickProgressive = true;
    in.BrickProgressiveStep = in.Step;
    in.BrickRotation = progressive.Plan.Rotation;
  }
  // The frame's samples a pixel (before the target is bound): VTK's reduced image has one.
  const int frameSamples =
    this->ImageSampleDistance == 1.0 && !progressive.Schedule ? this->FrameSamples() : 0;
  int targetSize[2];
  vtkRayMarchReducedImage::ReducedSize(width, height, this->ImageSampleDistance, targetSize);
  // The projections' bricks write partial results (vtkRayMarchBrickResolve), combined from
  // the value that means "nothing yet".
  using Resolve = vtkRayMarchBrickResolve;
  const auto projection = vtkRayMarchFeatureSelector::ProjectionOf(this->BlendMode);
  const bool resolves = Resolve::Resolves(projection);
  const auto clearValue = Resolve::ClearValue(projection);
  if (!gpu.BrickTarget.Begin(window, targetSize, true, resolves ? clearValue.data() : nullptr))
  {
    vtkErrorMacro("cannot make the float target the bricks are drawn into");
    return true;
  }
  in.WholeScalars = scalars;
  in.BrickCount = static_cast<int>(count);
  in.EmptyBrickCount = 0;
  in.StreamedBrickCount = 0;
  in.BrickLastDrawn.resize(count, -1);
  double frameBytes = 0.0; // what this frame's bricks take
  int drawn = -1; // the first brick drawn, whose frame brought the shared tables up to date
  in.BrickFeatures = vtkRayMarchFeatureSet(); // until a brick is drawn
  // Composited bricks front to back, each under those in front and reading their opacity,
  // so that each ray ends where one texture's does; without a texture barrier back to front,
  // each over those behind (a ray then ends only within its brick: bricks behind a ray's end
  // add at most 1/255 of their light).
  in.BricksReadFront = !resolves && vtkRayMarchReducedImage::CanReadWhileDrawing();
  std::vector<int> order = in.BrickLayout.BackToFront(eye, parallel);
  if (in.BricksReadFront)
  {
    std::reverse(order.begin(), order.end());
  }
  for (int b : order)
  {
    if (drawn >= 0 && this->BrickIsEmpty(gpu, b, drawn, vol->GetProperty()))
    {
      ++in.EmptyBrickCount; // neither uploaded nor marched
      continue;
    }
    int brickDims[3];
    in.BrickImages.GetImage(b)->GetDimensions(brickDims);
    const double bytes =
      vtkRayMarchVolumeTexture::TextureBytes(in.BrickImages.GetScalars(b), brickDims);
    frameBytes += bytes;
    if (this->GPUMemoryBudget > 0 && gpu.Bricks[b]->Volume.GetTextureBytes() == 0.0)
    {
      in.StreamedBrickCount += this->MakeRoomForBrick(window, gpu, b, bytes);
    }
    in.CurrentBrick = b;
    this->RenderFrame(ren, vol);
    in.BrickLastDrawn[b] = ++in.BrickClock;
    if (!in.FrameDrawn)
    {
      break; // an error, said once
    }
    drawn = drawn < 0 ? b : drawn;
  }
  const double budget = static_cast<double>(this->GPUMemoryBudget);
  if (budget > 0.0 && frameBytes > budget &&
    (in.WarnedBudget[0] != budget || in.WarnedBudget[1] != frameBytes))
  {
    vtkWarningMacro("this frame's bricks need " << frameBytes / 1048576.0
                                                << " MiB of textures, more than GPUMemoryBudget ("
                                                << budget / 1048576.0
                                                << " MiB): they are streamed, each frame "
                                                   "uploading again those it freed ("
                                                << in.StreamedBrickCount
                                                << " this frame). Raise the budget to keep "
                                                   "them resident");
    in.WarnedBudget = { { budget, frameBytes } };
  }
  in.CurrentBrick = -1;
  in.WholeScalars = nullptr;
  in.WholeMaskScalars = nullptr;
  in.BricksReadFront = false;
  in.BrickProgressive = false;
  gpu.BrickTarget.Finish(window);
  this->DrawBricksOverFrame(
    ren, vol, window, gpu, image, otherProps, frameSamples, progressive, targetSize);
  return true;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::DrawBricksOverFrame(vtkRenderer* ren,
  vtkVolume* vol,
  vtkOpenGLRenderWindow* window,
  vtkRayMarchContextResources& gpu,
  vtkImageData* image,
  bool otherProps,
  int frameSamples,
  vtkRayMarchProgressiveFrame& progressive,
  const int targetSize[2])
{
  // The bricks' image (the projections' resolved first) over the viewport: added to
  // progressive refinement's sum, or on the samples the whole box covers in a multisampled
  // frame, or as one volume's reduced image is drawn.
  vtkInternals& in = *this->Internals;
  using Resolve = vtkRayMarchBrickResolve;
  int width, height, originX, originY;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  vtkRayMarchReducedImage* result = &gpu.BrickTarget;
  if (Resolve::Resolves(vtkRayMarchFeatureSelector::ProjectionOf(this->BlendMode)))
  {
    if (!Resolve::Resolves(in.BrickFeatures.Blend))
    {
      return; // no brick drawn: nothing to resolve
    }
    result = gpu.BrickResolve.Resolve(window, gpu.BrickTarget, in.BrickFeatures, gpu.Table);
    if (!result)
    {
      vtkErrorMacro("cannot resolve the bricks' projection (its float target or shader)");
      return;
    }
  }
  if (progressive.Schedule)
  {
    // The frame's bricks added to the sum, whose mean is drawn.
    if (gpu.Accumulation.Begin(window, targetSize, progressive.Plan.Clear))
    {
      result->Draw(window, 0, 0, targetSize[0], targetSize[1], 1.0, true);
      gpu.Accumulation.End(window, originX, originY, width, height, 1.0 / progressive.Plan.Divisor);
      progressive.Drawn = in.FrameDrawn;
      in.Converged = in.FrameDrawn && progressive.Plan.Converges;
    }
    else
    {
      vtkErrorMacro("cannot make the offscreen target of progressive refinement");
    }
  }
  else if (frameSamples > 1)
  {
    // A multisampled frame: the samples the whole box covers, as one texture's fragments.
    vtkRayMarchRaySetup wholeRays;
    int wholeExtent[6], ownedExtent[6];
    if (this->PieceWholeExtent(image, wholeExtent) && NonGhostExtent(image, ownedExtent) &&
      wholeRays.Compute(image,
        vol->GetMatrix(),
        ren->GetActiveCamera(),
        ren->GetTiledAspectRatio(),
        nullptr,
        wholeExtent,
        ownedExtent,
        false) &&
      !Resolve::DrawCovered(window,
        *result,
        wholeRays,
        frameSamples,
        otherProps,
        gpu.Quad,
        originX,
        originY,
        width,
        height))
    {
      vtkErrorMacro("the shader that draws the bricks over a multisampled frame did not compile");
    }
  }
  else
  {
    result->Draw(window, originX, originY, width, height);
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::ReleaseBricks(vtkOpenGLRenderWindow* window,
  vtkRayMarchContextResources& gpu)
{
  // Back to one texture: the bricks' textures and their host copies go.
  for (auto& brick : gpu.Bricks)
  {
    brick->ReleaseGraphicsResources(window);
  }
  gpu.Bricks.clear();
  this->Internals->BrickImages.Clear();
  this->Internals->MaskBrickImages.Clear();
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::MakeRoomForBrick(vtkOpenGLRenderWindow* window,
  vtkRayMarchContextResources& gpu,
  int brick,
  double need)
{
  vtkInternals& in = *this->Internals;
  double resident = 0.0;
  for (const auto& b : gpu.Bricks)
  {
    resident += b->Volume.GetTextureBytes();
  }
  int freed = 0;
  while (resident + need > static_cast<double>(this->GPUMemoryBudget))
  {
    int victim = -1; // the resident brick drawn longest ago
    for (size_t b = 0; b < gpu.Bricks.size(); ++b)
    {
      if (static_cast<int>(b) != brick && gpu.Bricks[b]->Volume.GetTextureBytes() > 0.0 &&
        (victim < 0 || in.BrickLastDrawn[b] < in.BrickLastDrawn[victim]))
      {
        victim = static_cast<int>(b);
      }
    }
    if (victim < 0)
    {
      break; // nothing left to free: the brick alone is over the budget
    }
    resident -= gpu.Bricks[victim]->Volume.GetTextureBytes();
    gpu.Bricks[victim]->ReleaseGraphicsResources(window);
    ++freed;
  }
  return freed;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::BrickIsEmpty(vtkRayMarchContextResources& gpu,
  int brick,
  int drawn,
  vtkVolumeProperty* property)
{
  // Composite blend of one component with a 1D classification: a brick whose densities (its
  // stored points', which bound every trilinear read in it) the table maps to zero opacity
  // adds nothing, shaded or not. The test is the occupancy grid's (one block: the brick) on
  // the table brick `drawn` just updated. Pre-integration integrates another table: not
  // skipped.
  vtkInternals& in = *this->Internals;
  // (A label map's labels have their own functions: not skipped.)
  if (this->BlendMode != COMPOSITE_BLEND || this->PreIntegration ||
    (in.MaskInput && this->MaskType == LabelMapMaskType) ||
    in.WholeScalars->GetNumberOfComponents() != 1 ||
    property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    return false;
  }
  vtkDataArray* scalars = in.BrickImages.GetScalars(brick);
  double values[2];
  scalars->GetRange(values, 0);
  double normalization[2];
  gpu.Bricks[drawn]->Volume.GetNormalizationRange(normalization, 0);
  const double width = normalization[1] - normalization[0];
  if (!(width > 0.0) || !std::isfinite(values[0]) || !std::isfinite(values[1]))
  {
    return false;
  }
  // Density as the shader reads it; float data may hold NaN, which it reads as density 0.
  std::vector<float> minMax = { static_cast<float>((values[0] - normalization[0]) / width),
    static_cast<float>((values[1] - normalization[0]) / width) };
  if (scalars->GetDataType() == VTK_FLOAT || scalars->GetDataType() == VTK_DOUBLE)
  {
    minMax[0] = std::min(minMax[0], 0.0f);
  }
  const bool grayscale = this->Classification == GRAYSCALE;
  return vtkRayMarchOccupancyGrid::Classify(
           minMax, grayscale ? nullptr : &gpu.Table.GetData(), gpu.Table.GetLinear())[0] == 0;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::AutomaticBrickSize(vtkOpenGLRenderWindow* window,
  vtkRayMarchContextResources& gpu,
  vtkImageData* image,
  vtkDataArray* scalars,
  int overlap)
{
  // Halving from the context's largest 3D texture (or the volume's longest side).
  int dims[3];
  image->GetDimensions(dims);
  const int largest = vtkTextureObject::GetMaximumTextureSize3D(window);
  int size = std::max(dims[0], std::max(dims[1], dims[2]));
  if (largest > 0)
  {
    size = std::min(size, largest);
  }
  for (; size >= 2 * overlap + 2; size /= 2)
  {
    const int brick[3] = {
      std::min(dims[0], size), std::min(dims[1], size), std::min(dims[2], size)
    };
    if (gpu.Volume.Fits(window, scalars, brick))
    {
      return size;
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
std::string vtkRayMarchVolumeMapper::BrickRefusal(const vtkRayMarchFeatureSet& features) const
{
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  if (features.IsoSurfaceDepth)
  {
    return "RenderIsoSurfaceDepth";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::InsideDepthPeeling(vtkVolume* vol)
{
  // vtkOpenGLRenderPass::PreRender lists each pass in the props it draws; VTK's dual depth
  // peeling draws the volumes in its own peels, with shader code of its own.
  vtkInformation* keys = vol->GetPropertyKeys();
  if (!keys || !keys->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return false;
  }
  const int count = keys->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < count; ++i)
  {
    if (vtkDualDepthPeelingPass::SafeDownCast(keys->Get(vtkOpenGLRenderPass::RenderPasses(), i)))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeMapper::FrameSamples()
{
  // The samples per pixel of the framebuffer drawn into (VTK's render framebuffer is
  // multisampled by default); per-sample coverage needs ARB_sample_shading (GL 4.0).
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  if (samples > 1 && !GLEW_ARB_sample_shading && !GLEW_VERSION_4_0)
  {
    if (!this->Internals->WarnedNoSampleShading)
    {
      vtkWarningMacro("the frame is multisampled but this context lacks ARB_sample_shading: the "
                      "volume's edges are not antialiased as vtkGPUVolumeRayCastMapper's are");
      this->Internals->WarnedNoSampleShading = true;
    }
    return 0;
  }
  return samples;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::ValidateInput(vtkImageData*& image,
  vtkDataArray*& scalars,
  bool& cellData)
{
  // What to draw: a vtkImageData with one component of point or cell scalars.
  image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image)
  {
    vtkErrorMacro("no input: set a vtkImageData with SetInputData or SetInputConnection");
    return false;
  }
  if (image->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("the input image is empty");
    return false;
  }
  int cellFlag = 0;
  scalars = vtkAbstractMapper::GetScalars(
    image, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkErrorMacro("the input has no scalars to render");
    return false;
  }
  cellData = cellFlag == 1;
  // Before anything reads the array: it must hold a value for every point (cell).
  const vtkIdType needed = cellData ? image->GetNumberOfCells() : image->GetNumberOfPoints();
  if (scalars->GetNumberOfTuples() < needed)
  {
    vtkErrorMacro("the " << (cellData ? "cell" : "point") << " scalars '"
                         << (scalars->GetName() ? scalars->GetName() : "") << "' hold "
                         << scalars->GetNumberOfTuples() << " values but the image has " << needed
                         << (cellData ? " cells" : " points"));
    return false;
  }
  const double* spacing = image->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    if (!(spacing[a] != 0.0) || !std::isfinite(spacing[a]))
    {
      vtkErrorMacro("the input's spacing (" << spacing[0] << ", " << spacing[1] << ", "
                                            << spacing[2]
                                            << ") has a zero or non-finite component: the "
                                               "volume has no extent to march along it");
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::PieceWholeExtent(vtkImageData* image, int whole[6])
{
  // WholeExtent when set, else the pipeline's WHOLE_EXTENT, else the image's own extent.
  int extent[6];
  image->GetExtent(extent);
  std::copy(extent, extent + 6, whole);
  vtkInformation* info =
    this->GetNumberOfInputConnections(0) ? this->GetInputInformation() : nullptr;
  if (this->WholeExtent[0] <= this->WholeExtent[1] &&
    this->WholeExtent[2] <= this->WholeExtent[3] && this->WholeExtent[4] <= this->WholeExtent[5])
  {
    std::copy(this->WholeExtent, this->WholeExtent + 6, whole);
  }
  else if (info && info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  }
  for (int a = 0; a < 3; ++a)
  {
    if (whole[2 * a] > extent[2 * a] || whole[2 * a + 1] < extent[2 * a + 1])
    {
      vtkErrorMacro("the whole extent ("
        << whole[0] << ", " << whole[1] << ", " << whole[2] << ", " << whole[3] << ", " << whole[4]
        << ", " << whole[5] << ") does not hold the input's extent (" << extent[0] << ", "
        << extent[1] << ", " << extent[2] << ", " << extent[3] << ", " << extent[4] << ", "
        << extent[5] << ")");
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::WarnAboutIsoValues(const vtkRayMarchFeatureSelection& selection,
  const double range[2])
{
  vtkInternals& in = *this->Internals;
  const bool lab = this->IsoSurfaceModel == LAB_ISOSURFACE;
  for (double v : selection.UnreachableIsoValues)
  {
    if (in.WarnedIsoValue != v)
    {
      vtkWarningMacro("iso value "
        << v << " is at or beyond the end of the data's range [" << range[0] << ", " << range[1]
        << "]: no density " << (lab ? "reaches" : "passes") << " it, so it may draw nothing");
      in.WarnedIsoValue = v;
    }
  }
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkRayMarchVolumeMapper::ReadyProgram(vtkOpenGLRenderWindow* window,
  const vtkRayMarchFeatureSet& features)
{
  vtkInternals& in = *this->Internals;
  if (!in.HaveShader || features != in.Features)
  {
    in.Features = features;
    in.VertexShader = vtkRayMarchShaderComposer::VertexShader();
    in.FragmentShader = vtkRayMarchShaderComposer::FragmentShader(features);
    in.HaveShader = true;
  }
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    in.VertexShader.c_str(), in.FragmentShader.c_str(), "");
  in.LastProgram = program;
  return program;
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeMapper::OpacityExponent(vtkVolumeProperty* property) const
{
  // Opacity of one step: r = step / ScalarOpacityUnitDistance.
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  return this->Internals->Step / (unitDistance > 0.0 ? unitDistance : 1.0);
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::UpdateClassification(vtkOpenGLRenderWindow* window,
  vtkRayMarchContextResources& gpu,
  vtkRayMarchContextResources& tables,
  vtkVolumeProperty* property,
  vtkImageData* image,
  vtkDataArray* scalars,
  const vtkRayMarchFeatureSet& features)
{
  vtkInternals& in = *this->Internals;
  const double* range = gpu.Volume.GetScalarRange();
  const double opacityExponent = this->OpacityExponent(property);
  // VTK's isosurface crossings use the table's opacity as it is; so do its projections and
  // first-order compositing, whose features have OpacityCorrected off.
  const bool corrected =
    features.OpacityCorrected && features.Blend != vtkRayMarchFeatureSet::BlendKind::IsoSurfaceVTK;
  const double tableExponent = corrected ? opacityExponent : 0.0;
  const int builds = tables.Table.GetBuildCount() + tables.ComponentTables.GetBuildCount();
  // TABLE_LOOKUP_AUTOMATIC: refined where every filtered read costs (a software rasterizer).
  const bool refined = this->TableLookup == TABLE_LOOKUP_REFINED ||
    (this->TableLookup == TABLE_LOOKUP_AUTOMATIC && gpu.RendersInSoftware());
  in.LastTableLookupRefined = refined;
  std::string error;
  if (features.ComponentCount > 1)
  {
    // 2 to 4 components: the tables VTK 9.1 gives them (composite blend, corrected).
    if (!tables.ComponentTables.Update(window,
          property,
          features.Components,
          features.ComponentCount,
          gpu.Volume,
          in.Step,
          this->VTKCompatible != 0,
          refined,
          error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
  }
  else if (features.TransferFunction2D)
  {
    const int before = tables.Table2D.GetBuildCount();
    tables.Table2D.Update(window, property);
    in.TableBuilds += tables.Table2D.GetBuildCount() - before;
  }
  else if (this->Classification == LOOKUP_TABLE)
  {
    if (!in.LookupTable ||
      !tables.Table.UpdateRaw(window,
        in.LookupTable,
        tableExponent,
        this->LookupTableInterpolation == VTK_LINEAR_INTERPOLATION,
        refined))
    {
      vtkErrorMacro("LOOKUP_TABLE classification needs SetLookupTable() with an array of N >= 1 "
                    "tuples of 4 components (r, g, b, alpha)");
      return false;
    }
  }
  else if (features.TransferFunction)
  {
    if (property->GetScalarOpacity(0)->GetSize() == 0)
    {
      vtkErrorMacro("the volume property's scalar-opacity function has no points: every "
                    "sample would be transparent. Add points (AddPoint) to it");
      return false;
    }
    tables.Table.Update(window, property, range, tableExponent, this->VTKCompatible != 0, refined);
  }
  in.TableBuilds += tables.Table.GetBuildCount() + tables.ComponentTables.GetBuildCount() - builds;
  if (features.GradientOpacity)
  {
    tables.GradientOpacity.Update(window, property, range);
  }
  if (features.LabelMap)
  {
    gpu.LabelMap.Update(window, property, range, features.LabelGradientOpacity);
  }
  if (features.PreIntegrated)
  {
    // The 1D classification (colour, opacity per unit distance) at densities i / 1023.
    tables.PreIntegration.Update(window, this->RawClassification(property, range), opacityExponent);
  }
  if (features.PrecomputedGradients)
  {
    // Once per volume and gradient step.
    int dims[3];
    image->GetDimensions(dims);
    gpu.Gradients.Update(window,
      scalars,
      dims,
      image->GetSpacing(),
      range,
      this->GradientStep,
      gpu.Volume.GetUploadCount());
  }
  if (features.EmptySpaceSkipping)
  {
    // Block ranges once per volume and normalization range; occupancy whenever the
    // classification changes. The densities are the shader's: normalized by the range the
    // texture is read with (under VTKCompatible VTK's k v, GetNormalizationRange), not the
    // scalar range, which put 8-bit densities up to (k - 1) v / (max - min) = 1/255 below
    // the shader's (3 entries of a 1024-wide table, 51 of a refined one).
    double normalization[2];
    gpu.Volume.GetNormalizationRange(normalization, 0);
    if (gpu.OccupancyVolumeUpload != gpu.Volume.GetUploadCount() ||
      normalization[0] != gpu.OccupancyRange[0] || normalization[1] != gpu.OccupancyRange[1])
    {
      int dims[3];
      image->GetDimensions(dims);
      gpu.Occupancy.SetVolume(scalars, dims, normalization);
      gpu.OccupancyVolumeUpload = gpu.Volume.GetUploadCount();
      gpu.OccupancyRange[0] = normalization[0];
      gpu.OccupancyRange[1] = normalization[1];
    }
    const bool grayscale = !features.TransferFunction;
    const long version =
      grayscale ? -2 : 2L * tables.Table.GetBuildCount() + tables.Table.GetLinear();
    gpu.Occupancy.Update(
      window, grayscale ? nullptr : &tables.Table.GetData(), tables.Table.GetLinear(), version);
  }
  if (features.Jitter &&
    !tables.Noise.Update(window, this->JitterNoise, in.JitterNoiseImage, error))
  {
    vtkErrorMacro("cannot jitter: " << error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkRayMarchVolumeMapper::CheckedMaskScalars(vtkImageData* input, bool cellData)
{
  // VTK 9.1 (LoadMask): the mask's scalars by the input's ScalarMode and array.
  vtkImageData* mask = this->Internals->MaskInput;
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    mask, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  int dims[3], maskDims[3];
  input->GetDimensions(dims);
  mask->GetDimensions(maskDims);
  const vtkIdType needed = cellData ? input->GetNumberOfCells() : input->GetNumberOfPoints();
  if (!scalars || (cellFlag == 1) != cellData || scalars->GetNumberOfComponents() != 1 ||
    scalars->GetNumberOfTuples() < needed || dims[0] != maskDims[0] || dims[1] != maskDims[1] ||
    dims[2] != maskDims[2])
  {
    vtkErrorMacro("the mask (SetMaskInput) must be an image of the input's dimensions ("
      << dims[0] << " x " << dims[1] << " x " << dims[2] << ") with one component of "
      << (cellData ? "cell" : "point") << " scalars, found by the input's ScalarMode and array");
    return nullptr;
  }
  return scalars;
}

//------------------------------------------------------------------------------
bool vtkRayMarchVolumeMapper::UpdateMask(vtkOpenGLRenderWindow* window,
  vtkRayMarchContextResources& gpu,
  vtkImageData* mask,
  vtkDataArray* scalars,
  bool cellData,
  vtkDataArray* wholeScalars)
{
  // Uploaded as a texture over the same texture coordinates, read nearest (VTK 9.1); a
  // brick's by the whole mask's range.
  std::string error;
  vtkImageData* image = cellData ? this->Internals->MaskLattice.Update(mask, scalars, error) : mask;
  gpu.Mask.SetVTKValueScale(true); // a label map's values as VTK normalizes them
  gpu.Mask.SetRangeSource(wholeScalars);
  if (!image || !gpu.Mask.Update(window, image, scalars, error))
  {
    vtkErrorMacro("cannot use the mask (SetMaskInput): " << error);
    return false;
  }
  gpu.Mask.SetLinearInterpolation(false);
  return true;
}

//------------------------------------------------------------------------------
double vtkRayMarchVolumeMapper::SampleCap(const vtkRayMarchRaySetup& rays,
  const vtkRayMarchFeatureSet& features)
{
  vtkInternals& in = *this->Internals;
  const double step = in.Step;
  // A brick's rays are the whole's: the whole box's diagonal (|TC -> MC of its two corners|).
  double diagonal = rays.BoxDiagonalMC;
  if (features.Brick)
  {
    double span[3], spanMC[3];
    for (int a = 0; a < 3; ++a)
    {
      span[a] = rays.WholeBoxMaxTC[a] - rays.WholeBoxMinTC[a];
    }
    vtkMatrix3x3::MultiplyPoint(rays.TCToMC.data(), span, spanMC);
    diagonal = vtkMath::Norm(spanMC);
  }
  // A step longer than every ray through the box: no ray takes a sample inside (the first
  // lies one whole step in); VTK's rule takes that one outside, pre-integration each ray as
  // one segment between its two ends. Say so rather than draw next to nothing in silence.
  if (step >= diagonal && in.WarnedLongStep != step)
  {
    vtkWarningMacro("the step "
      << step
      << (this->AutoAdjustSampleDistances ? " (AutoAdjustSampleDistances)" : " (SampleDistance)")
      << " is not shorter than the longest ray through the volume (" << diagonal << "): "
      << (features.PreIntegrated          ? "each ray is one pre-integrated segment, from where it "
                                            "enters to where it leaves"
             : features.FirstSampleAlways ? "each ray takes one sample, one step past where it "
                                            "enters (VTK's rule: the first sample is always taken)"
                                          : "no ray takes a sample"));
    in.WarnedLongStep = step;
  }

  // The sample cap: as many samples as the longest ray needs, or the user's cap.
  const double needed = std::ceil(diagonal / step) + 1.0;
  double cap = this->MaximumNumberOfSamples > 0 ? this->MaximumNumberOfSamples : needed;
  cap = std::min(cap, static_cast<double>(HardSampleLimit));
  if (cap < needed && (in.WarnedTruncation[0] != cap || in.WarnedTruncation[1] != step))
  {
    const bool capped = this->MaximumNumberOfSamples == 0 || cap < this->MaximumNumberOfSamples;
    vtkWarningMacro("rays are cut at " << static_cast<long long>(cap)
                                       << " samples but the longest needs "
                                       << static_cast<long long>(needed) << "; "
                                       << (capped ? "that is the most a ray may take "
                                                    "(HardSampleLimit): use a larger SampleDistance"
                                                  : "set MaximumNumberOfSamples to 0 (or more) to "
                                                    "march every ray to its end"));
    in.WarnedTruncation = { { cap, step } };
  }
  return cap;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetMapperUniforms(vtkShaderProgram* program,
  const vtkRayMarchRaySetup& rays,
  const vtkRayMarchFeatureSelection& selection,
  const double range[2],
  double cap,
  vtkVolumeProperty* property)
{
  const vtkRayMarchFeatureSet& features = selection.Features;
  const auto ndcToTC = vtkRayMarchColumnMajor<4>(rays.NDCToTC.data());
  const auto tcToMC = vtkRayMarchColumnMajor<3>(rays.TCToMC.data());
  program->SetUniformMatrix4x4("in_ndcToTC", const_cast<float*>(ndcToTC.data()));
  program->SetUniformMatrix3x3("in_tcToMC", const_cast<float*>(tcToMC.data()));
  program->SetUniform3f("in_boxMinTC", rays.BoxMinTC.data());
  program->SetUniform3f("in_boxMaxTC", rays.BoxMaxTC.data());
  if (features.Piece)
  {
    program->SetUniform3f("in_wholeBoxMinTC", rays.WholeBoxMinTC.data());
    program->SetUniform3f("in_wholeBoxMaxTC", rays.WholeBoxMaxTC.data());
  }
  program->SetUniformf("in_sampleDistance", static_cast<float>(this->Internals->Step));
  program->SetUniformi("in_maximumNumberOfSamples", static_cast<int>(cap));
  program->SetUniformf("in_opacityThreshold", 1.0f - 1.0f / 255.0f);
  program->SetUniformf("in_nearCapNDC", static_cast<float>(rays.NearCapNDC));
  // Grayscale's step opacity, the first-order weight and the additive scale (the table of
  // the opacity-corrected blends has it baked in; the other projections use none).
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  const bool projection = vtkRayMarchFeatureSet::IsProjection(features.Blend);
  if ((!features.TransferFunction && features.OpacityCorrected && !features.PreIntegrated) ||
    (!features.OpacityCorrected && !projection) || features.Blend == Blend::Additive)
  {
    program->SetUniformf("in_opacityExponent", static_cast<float>(this->OpacityExponent(property)));
  }
  if (features.Blend == Blend::Additive)
  {
    program->SetUniformf("in_faintOpacityLimit",
      this->VTKCompatible
        ? static_cast<float>(vtkRayMarchTransferFunctionTable::VTKUncorrectedOpacity)
        : -1.0f);
  }
  if (features.Blend == Blend::AverageIntensity)
  {
    // AverageIPScalarRange (scalar units, default the whole double range) as densities.
    const float bounds[2] = { UnclampedDensity(this->AverageIPScalarRange[0], range, -1e30f),
      UnclampedDensity(this->AverageIPScalarRange[1], range, 1e30f) };
    program->SetUniform2f("in_averageRange", bounds);
  }
  if (features.LabelMap)
  {
    program->SetUniformf("in_maskBlendFactor", this->MaskBlendFactor);
  }
  SetClippingUniforms(program, rays, features);
  if (!selection.IsoValues.empty())
  {
    // Iso values as normalized densities, padded so every density has a bracket.
    std::vector<float> normalized{ -1e20f };
    for (double v : selection.IsoValues)
    {
      normalized.push_back(
        static_cast<float>(vtkRayMarchVolumeTexture::NormalizedDensity(v, range)));
    }
    normalized.push_back(1e20f);
    program->SetUniform1fv("in_isoValues", static_cast<int>(normalized.size()), normalized.data());
  }
  if (features.IsoSurfaceDepth || vtkRayMarchShaderComposer::TestsEntryDepth(features))
  {
    const auto columns = vtkRayMarchColumnMajor<4>(rays.TCToNDC.data());
    program->SetUniformMatrix4x4("in_tcToNDC", const_cast<float*>(columns.data()));
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetClippingUniforms(vtkShaderProgram* program,
  const vtkRayMarchRaySetup& rays,
  const vtkRayMarchFeatureSet& features)
{
  using Clip = vtkRayMarchFeatureSet::ClipKind;
  if (features.Clip == Clip::None)
  {
    return;
  }
  std::vector<float> planes;
  for (const auto& p : rays.ClippingPlanesTC)
  {
    planes.insert(planes.end(), p.begin(), p.end());
  }
  if (features.Clip == Clip::Wedge)
  {
    program->SetUniform4fv("in_wedgePlanesTC", 2, planes.data());
    return;
  }
  const int count = features.ClippingPlanes;
  if (features.Clip == Clip::Planes)
  {
    program->SetUniform4fv("in_clippingPlanesTC", count, planes.data());
    return;
  }
  // VTK 9.1's placement (clip_planes_vtk.glsl): world-space planes and VTK's matrices.
  std::vector<float> origins, normals;
  for (size_t p = 0; p < rays.ClippingPlanesWorld.size(); p += 2)
  {
    const auto& o = rays.ClippingPlanesWorld[p];
    const auto& n = rays.ClippingPlanesWorld[p + 1];
    origins.insert(origins.end(), o.begin(), o.end());
    normals.insert(normals.end(), n.begin(), n.end());
  }
  program->SetUniform4fv("in_clipOriginsWC", count, origins.data());
  program->SetUniform4fv("in_clipNormalsWC", count, normals.data());
  // A brick places them as the whole's texture does (clip_planes_vtk.glsl moves the whole ray).
  const auto toWorld = vtkRayMarchColumnMajor<4>(
    (features.Brick ? rays.VTKWholeClipTCToWorld : rays.VTKClipTCToWorld).data());
  const auto toTC = vtkRayMarchColumnMajor<4>(
    (features.Brick ? rays.VTKWholeClipWorldToTC : rays.VTKClipWorldToTC).data());
  const auto linear = vtkRayMarchColumnMajor<3>(rays.TCToWorldLinear.data());
  program->SetUniformMatrix4x4("in_vtkClipTCToWC", const_cast<float*>(toWorld.data()));
  program->SetUniformMatrix4x4("in_vtkClipWCToTC", const_cast<float*>(toTC.data()));
  program->SetUniformMatrix3x3("in_tcToWCLinear", const_cast<float*>(linear.data()));
  if (features.Brick)
  {
    program->SetUniform3f("in_wholeTCPerTC", rays.WholeTCPerTC.data());
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetClippedIntensityUniform(vtkShaderProgram* program,
  vtkVolumeProperty* property,
  const vtkRayMarchVolumeTexture& volume)
{
  const double* range = volume.GetScalarRange();
  const int texelType = volume.GetUploadedType();
  // The intensity takes the density's scale and bias, unclamped (its default,
  // -VTK_FLOAT_MAX, is far below any data). VTK
  // 9.1 puts it in as a raw texel value, which for 8- and 16-bit data it stores
  // normalized: as VTK under VTKCompatible, in scalar units otherwise.
  const double value = property->GetClippedVoxelIntensity() *
    (this->VTKCompatible ? vtkRayMarchVolumeTexture::VTKTexelToValue(texelType) : 1.0);
  program->SetUniformf("in_clippedDensity", UnclampedDensity(value, range, 0.0f));
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::SetCroppingUniforms(vtkShaderProgram* program,
  vtkImageData* input,
  bool cellData,
  vtkImageData* brick)
{
  // VTK 9.1 (SetCroppingRegions): the planes, in the input's coordinates, clamped to the
  // points' bounds, then as fractions f of those bounds per axis. VTK takes f itself as the
  // texture coordinate (its unadjusted dataset -> texture matrix), which moves a plane
  // towards the middle of the texture by up to half a voxel; the exact coordinate of the
  // plane is (0.5 + f (N - 1)) / N, points lying at texel centres; cell data's texture
  // spans the points' bounds, so there f is exact.
  int dims[3];
  input->GetDimensions(dims);
  const double* origin = input->GetOrigin();
  const double* spacing = input->GetSpacing();
  const double* planes = this->CroppingRegionPlanes;
  float low[3], high[3];
  for (int a = 0; a < 3; ++a)
  {
    const double length = spacing[a] * (dims[a] - 1);
    float* out[2] = { &low[a], &high[a] };
    for (int side = 0; side < 2; ++side)
    {
      double f = length != 0.0 ? (planes[2 * a + side] - origin[a]) / length : 0.5;
      f = std::min(std::max(f, 0.0), 1.0);
      const double tc = this->VTKCompatible || cellData ? f : (0.5 + f * (dims[a] - 1)) / dims[a];
      *out[side] = static_cast<float>(tc);
    }
  }
  if (brick)
  {
    // Input TC t lies at t N - 0.5 points past the input's first; in the brick's TC that is
    // (t N - s) / N_b, s the brick's first point less the input's.
    int brickDims[3];
    brick->GetDimensions(brickDims);
    const int* brickExtent = brick->GetExtent();
    const int* inputExtent = input->GetExtent();
    for (int a = 0; a < 3; ++a)
    {
      const double shift = brickExtent[2 * a] - inputExtent[2 * a];
      low[a] = static_cast<float>((low[a] * dims[a] - shift) / brickDims[a]);
      high[a] = static_cast<float>((high[a] * dims[a] - shift) / brickDims[a]);
    }
  }
  program->SetUniform3f("in_cropLowTC", low);
  program->SetUniform3f("in_cropHighTC", high);
  program->SetUniformi("in_cropFlags", this->CroppingRegionFlags);
}

//------------------------------------------------------------------------------
std::vector<float> vtkRayMarchVolumeMapper::RawClassification(vtkVolumeProperty* property,
  const double range[2]) const
{
  const int width = 1024;
  std::vector<float> rgba(4 * width);
  if (this->Classification == TRANSFER_FUNCTION)
  {
    vtkRayMarchTransferFunctionTable::Bake(property, range, width, 0.0, rgba);
    return rgba;
  }
  std::vector<float> table;
  vtkDataArray* lookup = this->Internals->LookupTable;
  const bool lut = this->Classification == LOOKUP_TABLE &&
    vtkRayMarchTransferFunctionTable::BakeRaw(lookup, 0.0, table);
  const int n = lut ? static_cast<int>(table.size() / 4) : 0;
  const bool linear = this->LookupTableInterpolation == VTK_LINEAR_INTERPOLATION;
  for (int i = 0; i < width; ++i)
  {
    const double d = static_cast<double>(i) / (width - 1);
    for (int c = 0; c < 4; ++c)
    {
      if (!lut) // grayscale: (d, d, d, d)
      {
        rgba[4 * i + c] = static_cast<float>(d);
        continue;
      }
      // The raw table as the shader reads it: texel centres at (j + 0.5) / n.
      const double x = d * n - 0.5;
      if (linear)
      {
        const int j = std::min(std::max(static_cast<int>(std::floor(x)), 0), n - 1);
        const int k = std::min(j + 1, n - 1);
        const double f = std::min(std::max(x - std::floor(x), 0.0), 1.0);
        rgba[4 * i + c] =
          static_cast<float>(x < 0 ? table[c] : (1 - f) * table[4 * j + c] + f * table[4 * k + c]);
      }
      else
      {
        const int j = std::min(std::max(static_cast<int>(std::floor(d * n)), 0), n - 1);
        rgba[4 * i + c] = table[4 * j + c];
      }
    }
  }
  return rgba;
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "MaximumNumberOfSamples: " << this->MaximumNumberOfSamples << "\n";
  os << indent << "Classification: " << this->Classification << "\n";
  os << indent << "LookupTable: " << this->Internals->LookupTable.Get() << "\n";
  os << indent << "LookupTableInterpolation: " << this->LookupTableInterpolation << "\n";
  os << indent << "TableLookup: " << this->TableLookup << "\n";
  os << indent << "Compositing: " << this->Compositing << "\n";
  os << indent << "UseJittering: " << this->UseJittering << "\n";
  os << indent << "JitterNoise: " << this->JitterNoise << "\n";
  os << indent << "JitterNoiseImage: " << this->Internals->JitterNoiseImage.Get() << "\n";
  os << indent << "JitterRotation: " << this->JitterRotation << "\n";
  os << indent << "IsoSurfaceModel: " << this->IsoSurfaceModel << "\n";
  os << indent << "GradientStep: " << this->GradientStep << "\n";
  os << indent << "IsoSurfaceRefinementSteps: " << this->IsoSurfaceRefinementSteps << "\n";
  os << indent << "RenderIsoSurfaceDepth: " << this->RenderIsoSurfaceDepth << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "InteriorEmptySpaceSkipping: " << this->InteriorEmptySpaceSkipping << "\n";
  os << indent << "AutomaticEmptySpaceSkipping: " << this->AutomaticEmptySpaceSkipping << "\n";
  os << indent << "PrecomputedGradients: " << this->PrecomputedGradients << "\n";
  os << indent << "PreIntegration: " << this->PreIntegration << "\n";
  os << indent << "ClipMode: " << this->ClipMode << "\n";
  os << indent << "VTKCompatible: " << this->VTKCompatible << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "ContinuousReductionFactor: " << this->ContinuousReductionFactor << "\n";
  os << indent << "VolumeMemoryLimit: " << this->VolumeMemoryLimit << "\n";
  os << indent << "MaximumBrickSize: " << this->MaximumBrickSize << "\n";
  os << indent << "GPUMemoryBudget: " << this->GPUMemoryBudget << "\n";
  os << indent << "ProgressiveRefinement: " << this->ProgressiveRefinement << "\n";
  os << indent << "ProgressiveFrames: " << this->ProgressiveFrames << "\n";
  os << indent << "ProgressiveFirstStep: " << this->ProgressiveFirstStep << "\n";
  os << indent << "ProgressiveHalvings: " << this->ProgressiveHalvings << "\n";
  os << indent << "MaskInput: " << this->Internals->MaskInput.Get() << "\n";
  os << indent << "MaskType: " << this->MaskType << "\n";
  os << indent << "MaskBlendFactor: " << this->MaskBlendFactor << "\n";
}
