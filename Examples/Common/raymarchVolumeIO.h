/**
 * @file raymarchVolumeIO.h
 * @brief Read a scalar volume (one component) from the formats the example programs accept.
 *
 * Part of the static library raymarch_examples_common, shared by raymarch-render and the
 * other example programs.
 */
#ifndef raymarchVolumeIO_h
#define raymarchVolumeIO_h

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <string>

/**
 * Read the volume at @p path, chosen by its form:
 *
 * | path                  | reader                |
 * |-----------------------|-----------------------|
 * | `*.nii`, `*.nii.gz`   | vtkNIFTIImageReader   |
 * | `*.mha`, `*.mhd`      | vtkMetaImageReader    |
 * | `*.vti`               | vtkXMLImageDataReader |
 * | `*.nrrd`, `*.nhdr`    | vtkNrrdReader         |
 * | `*.dcm` (one file)    | vtkDICOMImageReader   |
 * | a folder              | vtkDICOMImageReader (a DICOM series) |
 *
 * Extensions are matched without regard to case. On success returns the image (point
 * scalars with exactly one component, at least one voxel) and leaves @p error empty. On
 * failure (missing or unreadable file, unknown extension, a reader error, empty output,
 * no scalars, or not exactly one component) returns an empty pointer and sets @p error to
 * a one-line message that names the path. Reader errors are caught, not printed.
 */
vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path, std::string& error);

/**
 * Every check ReadVolume makes of @p path before it reads a voxel: the path (exists, readable,
 * not empty, a known form, a folder with files), the header (a NIfTI header's fields, which
 * VTK's reader trusts blindly; the reader's CanReadFile; the reader's own header read), the
 * size the header asks for against this machine's memory and what a vtkIdType counts, and a
 * MetaImage's raw data size. An empty string when the voxels may be read, else ReadVolume's
 * one-line message naming the path. For a program that runs its own reader (to hear its
 * progress): call this first, and let ReadVolume say what is wrong when the read fails.
 */
std::string CheckVolumeBeforeReading(const std::string& path);

/**
 * The fewest points along each axis of a volume that can be rendered: with one point along
 * an axis (a single point, a line, a slice) the volume's box has no extent there, and a ray
 * has nothing to march through; vtkGPUVolumeRayCastMapper draws nothing for it either.
 */
constexpr int MinRenderablePoints = 2;

/** An empty string when @p image has at least MinRenderablePoints along each axis, else one
 * line saying its size and the minimum. */
std::string CheckRenderableExtent(vtkImageData* image);

/** One line listing the accepted forms, for usage texts. */
const char* ReadVolumeSupportedFormats();

#endif
