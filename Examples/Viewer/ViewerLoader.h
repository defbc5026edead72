/**
 * @file ViewerLoader.h
 * @brief Read a volume as ReadVolume does, and report the reader's progress while it reads.
 *
 * ReadVolume (raymarchVolumeIO.h) is the authority on what a readable volume is and on the
 * messages for one that is not. It makes its reader inside, though, so nothing can listen to
 * that reader's vtkCommand::ProgressEvent. LoadVolume first runs ReadVolume's checks before
 * reading (CheckVolumeBeforeReading: the header, the size it asks for against memory), then
 * makes the same reader for the same forms (NIfTI, VTK XML image, NRRD, DICOM file or
 * folder), listens to its progress, and checks the
 * output as ReadVolume does (point scalars, exactly one component, at least one voxel). When
 * anything goes wrong on that path (a reader error or warning, a bad output) it asks ReadVolume
 * itself, so that the message (or, rarely, the image) is ReadVolume's. MetaImage (.mha/.mhd)
 * goes straight to ReadVolume: vtkMetaImageReader only reports 0 and 1, and ReadVolume checks
 * its raw data size, which the reader does not.
 */
#ifndef ViewerLoader_h
#define ViewerLoader_h

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>

struct ViewerLoadResult
{
  vtkSmartPointer<vtkImageData> Image; ///< null on failure
  std::string Error;                   ///< ReadVolume's one-line message on failure
  int ProgressEvents = 0;              ///< how many progress events the reader sent
  bool ReportsProgress = false;        ///< false for the readers that only report 0 and 1
  double Seconds = 0.0;                ///< wall time of the read
};

/**
 * Read @p path. @p progress is called with a value in [0, 1] each time the reader reports
 * progress (and once with 0 before it starts), with a short description of the stage.
 */
ViewerLoadResult LoadVolume(const std::string& path,
  const std::function<void(double progress, const std::string& stage)>& progress);

#endif
