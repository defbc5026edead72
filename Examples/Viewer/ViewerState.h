/**
 * @file ViewerState.h
 * @brief What the viewer knows besides its settings: the volume, the status line, the frames.
 *
 * Plain values, written by ViewerApp (and its scene), shown by ViewerPanel and read by the
 * scripted session's state table (ViewerStateTable).
 */
#ifndef ViewerState_h
#define ViewerState_h

#include "vtkRayMarchImageMetrics.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <iostream>
#include <string>
#include <vector>

/** The steady clock, in seconds (frame times). */
inline double ViewerSeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/** The volume on show (none before the first one loads). */
struct ViewerVolume
{
  vtkSmartPointer<vtkImageData> Image;  ///< null: no volume yet
  std::string Label;                    ///< the file's name, or "phantom N^3"
  std::string Path;                     ///< the file (empty for the phantom)
  std::string Info;                     ///< "NXxNYxNZ type [min, max]"
  double Range[2] = { 0.0, 1.0 };       ///< the scalars' range
  double Center[3] = { 0.0, 0.0, 0.0 }; ///< the centre of the data's bounds
  bool UploadedOurs = false;            ///< vtkRayMarchVolumeMapper drew a frame of it
  bool UploadedVtk = false;             ///< vtkGPUVolumeRayCastMapper drew a frame of it
};

/** The panel's status line and the reader's progress. */
struct ViewerStatus
{
  std::string Text;
  bool IsError = false;
  std::string LoadStage;              ///< what the reader or the first upload is doing
  double Progress = -1.0;             ///< [0, 1] while loading; < 0 otherwise
  int ProgressEvents = 0;             ///< the last read's progress events
  bool ReaderReportsProgress = false; ///< whether the last reader reported more than 0 and 1

  /// Set the line; an error also goes to stderr.
  void Set(const std::string& text, bool error = false)
  {
    this->Text = text;
    this->IsError = error;
    if (error)
    {
      std::cerr << "raymarch-viewer: " << text << "\n";
    }
  }
};

/** One recorded scene frame: its time, and what ours was given and did. */
struct ViewerSceneFrame
{
  double Ms = 0.0;              ///< the frame (GPU work included)
  double AllocatedMsOurs = 0.0; ///< vtkProp::GetAllocatedRenderTime of our volume
  double ReductionOurs = 1.0;   ///< vtkRayMarchVolumeMapper::GetReductionFactor
};

/** What the frames measured. */
struct ViewerFrameStats
{
  double FrameMs = 0.0; ///< the last frame that drew the scene
  double PanelMs = 0.0; ///< the last frame that only drew the panel (over the kept image)
  double OurMs = 0.0;   ///< difference mode: our mapper's render
  double VtkMs = 0.0;   ///< difference mode: VTK's mapper's render
  int FullFrames = 0;
  int PanelFrames = 0;
  /// Scene frames are kept in SceneFrames from the first ViewerApp::ResetFrameTimes on (a
  /// script's `frame-times reset`), not in a plain session, where they would only pile up.
  bool RecordSceneFrames = false;
  std::vector<ViewerSceneFrame> SceneFrames;
  vtkRayMarchImageMetrics::Result Difference; ///< difference mode: ours against VTK's
};

#endif
