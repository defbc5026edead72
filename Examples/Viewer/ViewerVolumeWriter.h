/**
 * @file ViewerVolumeWriter.h
 * @brief Write the viewer's volume to a file (the scripted session's `save-volume`).
 */
#ifndef ViewerVolumeWriter_h
#define ViewerVolumeWriter_h

#include <string>

class vtkImageData;

/**
 * Write @p image to @p path by its extension: .vti (VTK XML), .mhd / .mha (MetaImage,
 * uncompressed), .nii / .nii.gz (NIfTI). False with @p error when there is no image, the
 * extension is none of these, or the writer failed.
 */
bool SaveVolume(vtkImageData* image, const std::string& path, std::string& error);

#endif
