/**
 * @class   vtkRayMarchTransferFunction2DTable
 * @brief   The property's 2D transfer function (TF_2D) as a 2D RGBA texture, as VTK 9.1
 *          makes it.
 *
 * vtkOpenGLVolumeTransferFunction2D (VTK 9.1) uploads the property's TransferFunction2D, a
 * vtkImageData of 4 float components (x: the scalar over its range, y: the gradient
 * magnitude over [0, (max - min) / 4]), resized by vtkImageResize (its defaults, output
 * dimensions) to W x H, W = max(1024, the power of two nearest to its width), H likewise
 * for a height above 1, filtered as the property's interpolation type; its opacity is not
 * corrected for the step. This table does the same, with the same filter.
 */
#ifndef vtkRayMarchTransferFunction2DTable_h
#define vtkRayMarchTransferFunction2DTable_h

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkTimeStamp.h"    // for vtkTimeStamp

#include <string> // for std::string

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class vtkRayMarchTransferFunction2DTable
{
public:
  /// Whether `function` is what VTK 9.1 can upload: a 2D image of 4 float components.
  static bool IsUsable(vtkImageData* function, std::string& why);

  /// The texture size VTK 9.1 gives a function of `width` x `height` texels.
  static void TextureSize(int width, int height, int maxSize, int size[2]);

  vtkRayMarchTransferFunction2DTable();
  ~vtkRayMarchTransferFunction2DTable();

  /// Rebuild and upload the texture when the function or the window changed (`property`'s
  /// function must be usable, see IsUsable).
  void Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property);

  /// Activate the texture and set in_transferFunction2D to its unit.
  void Bind(vtkShaderProgram* program) const;
  void Unbind() const;
  int GetBuildCount() const { return this->BuildCount; }

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Texture;
  vtkTimeStamp BuildTime;
  vtkImageData* BuiltFunction = nullptr; // identity only
  int BuildCount = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchTransferFunction2DTable.h
