// The table below keeps one row a line: clang-format must not reflow it.
// clang-format off
/**
 * @file ViewerStateTable.h
 * @brief The viewer's state by name, as text: what a script's `expect KEY OP VALUE` reads.
 *
 * One getter per key, each reading ViewerApp's settings, volume, status, frame counts, camera
 * or mapper when it is asked (numbers as a default std::ostream writes them, flags as 0 or 1,
 * vectors as "x y z"). The keys:
 *
 * | keys | what |
 * |---|---|
 * | `mapper` | ours, vtk, side or difference |
 * | `jitter`, `noise` | jitter on (0/1); blue or white |
 * | `threshold`, `threshold.value`, `iso.model` | the isosurface blend (0/1), its normalized value, lab or vtk |
 * | `step`, `h` | the sample distance (physical units), the gradient step (voxels) |
 * | `tf`, `preset`, `shade` | transfer function on (0/1), lab-tissue, ct-bone-skin or grayscale, shading (0/1) |
 * | `skipping`, `preintegration`, `refinement` | empty-space skipping, pre-integration (0/1), hit refinement steps |
 * | `shader.skipping`, `shader.preintegration` | whether our last fragment shader has the feature's code (0/1) |
 * | `clipping`, `clip.mode`, `clip.planes` | clipping on (0/1), wedge or planes, our mapper's plane count |
 * | `planeN.origin`, `planeN.origin.x` (`.y`, `.z`), `planeN.normal`, `planeN.offset`, `planeN.enabled`, `planeN.widget` | plane N (1 or 2); offset: origin . normal |
 * | `blend`, `average.range` | the blend mode (composite, maximum, minimum, average, additive, isosurface), the average's range in fractions of the data's range |
 * | `cropping`, `crop.planes`, `crop.flags` | cropping on (0/1), its planes in fractions of the bounds (x0 x1 y0 y1 z0 z1), its flags (subvolume, fence, inverted-fence, cross, inverted-cross, else 0xHEX) |
 * | `blend.M`, `average.scalars.M`, `cropping.M`, `crop.region.M`, `crop.flags.M` | what mapper M (ours or vtk) holds: its blend mode, AverageIPScalarRange, Cropping, CroppingRegionPlanes (data units), CroppingRegionFlags |
 * | `max.samples`, `max.samples.ours`, `auto-adjust.ours`, `auto-adjust.vtk` | the sample cap (setting, ours' MaximumNumberOfSamples; 1000 with the lab's tissue preset), each mapper's AutoAdjustSampleDistances (0/1) |
 * | `budget`, `update-rate`, `continuous`, `desired-rate`, `reduction.ours` | the frame budget on (0/1), its rate (fps), ours' continuous reduction (0/1), the window's DesiredUpdateRate now (the style sets it while dragging), ours' reduction factor |
 * | `refine`, `refine.target`, `refine.halvings`, `refine.frames`, `refine.level`, `refine.pending` | refinement on (0/1), its frames a level, its halvings, the frames in ours' mean and its level, whether frames remain (0/1) |
 * | `translate`, `rotate`, `scale` | the volume's transform |
 * | `camera.parallel`, `camera.position`, `camera.focal`, `camera.fov`, `camera.near`, `camera.far`, `camera.auto` | the camera; auto: near and far follow the volume |
 * | `volume.loaded`, `volume.label`, `volume.path`, `volume.dims` | the volume |
 * | `status`, `status.error`, `progress.events`, `progress.reported` | the status line, whether it is an error, the last read's progress events, whether its reader reports progress |
 * | `frames.full`, `frames.panel`, `frame.ms`, `panel.ms`, `window.size` | frames drawn with the scene and panel-only, their last times, the window's size |
 * | `frame-times.count`, `frame-times.median`, `frame-times.min-allocated-ms`, `frame-times.min-reduction` | the scene frames since `frame-times reset` (none are kept before the first): how many, the median of their times (ms), the least time VTK's renderer gave ours (ms), ours' least reduction factor |
 * | `imgui.captured`, `entity` | events ImGui took; the selected entity (volume, camera, plane1, plane2) |
 * | `difference.psnr`, `difference.max`, `difference.within2` | difference mode: the metrics of ours against VTK's |
 * | `uploaded.ours`, `uploaded.vtk` | whether each mapper has drawn the current volume (0/1) |
 */
// clang-format on
#ifndef ViewerStateTable_h
#define ViewerStateTable_h

#include <functional>
#include <map>
#include <string>

class ViewerApp;

class ViewerStateTable
{
public:
  explicit ViewerStateTable(ViewerApp& app);

  /// The value of @p key; false when there is no such key.
  bool Get(const std::string& key, std::string& value) const;

private:
  using Getter = std::function<std::string()>;
  void AddSettings(ViewerApp& app);
  void AddPlanes(ViewerApp& app);
  void AddBlendAndCropping(ViewerApp& app);
  void AddCamera(ViewerApp& app);
  void AddVolumeAndStatus(ViewerApp& app);
  void AddFrames(ViewerApp& app);

  std::map<std::string, Getter> Getters;
};

#endif
