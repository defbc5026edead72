/**
 * @file raymarchNiftiHeader.h
 * @brief Check a NIfTI file's header before VTK's reader reads it.
 *
 * VTK 9.1's vtkNIFTIImageReader trusts its header: an unknown datatype makes it read past
 * the end of its type table (a crash), and its CanReadFile looks at the magic only. Part of
 * the static library raymarch_examples_common, used by ReadVolume.
 */
#ifndef raymarchNiftiHeader_h
#define raymarchNiftiHeader_h

#include <string>

/**
 * Read the header of the single-file NIfTI-1 or NIfTI-2 image (or Analyze 7.5 header) at
 * @p path, plain or gzip-compressed, in either byte order, and check the fields VTK's reader
 * relies on:
 *
 * - sizeof_hdr and magic: 348 (NIfTI-1, Analyze) or 540 (NIfTI-2), the whole header readable
 *   (a gzip stream that ends or breaks inside it is named);
 * - datatype: one of those vtkNIFTIImageReader maps to a VTK type (uint8 .. float64,
 *   complex, RGB, RGBA), and bitpix equal to its size in bits;
 * - dim: dim[0] in 1..7, each dim[1..dim[0]] >= 1 and within VTK's int;
 * - pixdim[1..3]: finite;
 * - vox_offset: finite, not negative, past the header in a single file ("n+1": 352, "n+2":
 *   544), and, for an uncompressed file, with the voxels the header describes after it.
 *
 * Returns an empty string when the header passes, else one line naming the field, its value
 * and what was expected.
 */
std::string CheckNiftiHeader(const std::string& path);

#endif
