/**
 * @class   vtkRayMarchProgressiveRefinement
 * @brief   The schedule of progressive refinement: which frame marches, with which jitter
 *          rotation, and when the accumulation restarts or has converged (no OpenGL).
 *
 * Each frame is told whether anything that changes the image changed since the last frame
 * drawn (vtkRayMarchFrameSignature). While nothing does, frame k (k = 0, 1, ...) marches with
 * the jitter rotation r_k = fract(k phi), phi = 0.618033988749895 the golden ratio's
 * conjugate (a rank-1 lattice, the most evenly spread 1D low-discrepancy sequence: Kronecker;
 * r_0 = 0 is the unrotated noise), and is added to the accumulated sum; the frame shown is the
 * sum / (k + 1). A change restarts at k = 0. After `frames` frames nothing marches:
 * the mean is shown again. With a preview (a coarser first step), the first frame after a
 * restart is the preview, shown alone and not counted; the next one clears it and is k = 0.
 *
 * Halvings n > 0: after `frames` frames at a level L (L = 0 first), the step halves (level
 * L + 1, the step / 2^(L + 1)) and a new mean starts at k = 0 (the sum cleared: the mean of
 * jittered frames keeps the compositing's bias at its step, e^{-s sum sigma} averaged over
 * the offset is not e^{-integral sigma} (Jensen), and that bias falls as the step does), until
 * level n has its `frames` frames. A new level's first frame at half the step is about as
 * accurate as the last mean at the step before (docs/performance.md, "The dial").
 */
#ifndef vtkRayMarchProgressiveRefinement_h
#define vtkRayMarchProgressiveRefinement_h

#include "vtkRayMarchMapperModule.h" // for export macro

class VTKRAYMARCHMAPPER_EXPORT vtkRayMarchProgressiveRefinement
{
public:
  /// The golden ratio's conjugate, (sqrt(5) - 1) / 2.
  static constexpr double GoldenRatioConjugate = 0.618033988749895;

  /// r_k = fract(k phi), in [0, 1).
  static double Rotation(int k);

  enum class Kind
  {
    Preview, ///< march at the coarse step into the cleared sum, show it alone
    March,   ///< march at the frame's step, add to the sum, show the mean
    Show     ///< converged: show the mean, march nothing
  };

  /// What one frame does.
  struct Plan
  {
    Kind What = Kind::March;
    bool Restarted = false; ///< something changed (or the first frame, or after Reset)
    bool Clear = false;     ///< clear the sum before drawing
    double Rotation = 0.0;  ///< the jitter rotation of the frame marched
    int Divisor = 1;        ///< the frames in the sum after this frame (the mean's divisor)
    int Level = 0;          ///< halvings of the step for this frame (the step / 2^Level)
    bool Converges = false; ///< this frame is the last one marched
  };

  /**
   * The plan of the next frame: `changed` whether the image's inputs changed since the last
   * frame committed, `frames` frames to converge (>= 1) and whether a preview comes first.
   * Changes nothing: Commit does, once the frame is drawn.
   */
  Plan Next(bool changed, int frames, bool preview, int halvings = 0) const;

  /// The frame of `plan` was drawn.
  void Commit(const Plan& plan);

  /// Forget everything: the next frame restarts.
  void Reset();

  /// Frames in the mean last shown (0 before the first, and after a preview), at its level.
  int GetFrameCount() const { return this->Accumulated; }
  /// The level of the mean last shown (halvings of the step).
  int GetLevel() const { return this->Level; }
  /// Whether the last frame committed completed the refinement (or showed its mean after).
  bool IsConverged() const { return this->Converged; }

private:
  bool Started = false; // a frame was committed since the last Reset
  int Accumulated = 0;
  int Level = 0;
  bool PreviewShown = false;
  bool Converged = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchProgressiveRefinement.h
