/**
 * @file BenchmarkScenes.h
 * @brief raymarch-benchmark's scenes (BenchmarkScenes.cxx): a volume, its property and its
 * camera: the phantom, phantom-lab, the trunk CT (trunk-lab, trunk-ct), the head CT (head-ct)
 * and the isosurface.
 */
#ifndef BenchmarkScenes_h
#define BenchmarkScenes_h

#include "BenchmarkCommon.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>
#include <vtkVolumeProperty.h>

#include <functional>
#include <string>

class vtkRenderer;

namespace raymarchBenchmark
{
struct Scene
{
  std::string Name;
  std::string Description;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
  bool Iso = false;
  std::function<void(vtkRenderer*)> Camera; // after ResetCamera
};

/// vtkRayMarchPhantomSource's phantom, @p n^3 voxels of scalar type @p type.
vtkSmartPointer<vtkImageData> Phantom(int n, int type);

/// The smallest of the image's spacings (one voxel along the finest axis).
double SmallestSpacing(vtkImageData* image);

/// The largest of the image's dimensions.
int LargestDimension(vtkImageData* image);

/// The phantom (int16), its smooth CT-like transfer function, an oblique camera.
Scene PhantomScene(int n);

/// The phantom with the lab's tissue preset (opacity per 50 voxels).
Scene PhantomLabScene(int n);

/// The phantom's bone isosurface, shaded.
Scene IsoScene(int n);

/// The trunk CT of --ct as "trunk-lab" (the lab's tissue preset) or "trunk-ct" (ct-bone-skin);
/// false, with the reason in @p message, when it cannot be read.
bool TrunkScene(const std::string& name, const Options& o, Scene& scene, std::string& message);

/// The head CT of --head-ct as "head-ct" (ct-bone-skin, air transparent) or "head-ct-shaded"
/// (the same, Shade on); false, with the reason in @p message, when it cannot be read.
/// TrunkScene's "trunk-ct-shaded" is trunk-ct shaded.
bool HeadScene(const std::string& name, const Options& o, Scene& scene, std::string& message);

/// A CT scene by its name (trunk-lab, trunk-ct, trunk-ct-shaded, head-ct, head-ct-shaded);
/// false, with the reason in @p message.
bool CTScene(const std::string& name, const Options& o, Scene& scene, std::string& message);
} // namespace raymarchBenchmark

#endif
