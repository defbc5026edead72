/**
 * @file ViewerScriptImages.h
 * @brief What the scripted session measures on the window's images (RGB, rows bottom to top,
 * as vtkRenderWindow::GetPixelData gives them; boxes are x, y, w, h from the top-left).
 */
#ifndef ViewerScriptImages_h
#define ViewerScriptImages_h

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

/** The part [x, x + w) x [y, y + h) (rows from the top) of a bottom-up RGB image. */
vtkSmartPointer<vtkImageData> Crop(vtkImageData* image, const int box[4]);

/** Mean absolute difference (levels) over the RGB channels of two images of one size; -1
 * when they differ in size or are not 8-bit. */
double MeanDifference(vtkImageData* a, vtkImageData* b);

/** Mean of @p channel (r, g, b or gray); @p known is false for another channel. */
double Mean(vtkImageData* image, const std::string& channel, bool& known);

/** Paint the rectangles (x, y, w, h from the top-left) black, in place. */
void MaskBoxes(vtkImageData* image, const std::vector<std::array<int, 4>>& boxes);

/** Write @p image as a PNG; false when the writer failed. */
bool WritePng(vtkImageData* image, const std::string& path);

#endif
