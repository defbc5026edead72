/**
 * @class   vtkRayMarchFeatureSet
 * @brief   What a scene asks of the ray marcher: the key of a shader variant.
 *
 * vtkRayMarchVolumeMapper fills one from its settings and the vtkVolumeProperty each frame;
 * vtkRayMarchShaderComposer turns it into GLSL that holds only the features that are on.
 * Two equal feature sets give the same source, so VTK's shader cache compiles each variant
 * once.
 */
#ifndef vtkRayMarchFeatureSet_h
#define vtkRayMarchFeatureSet_h

struct vtkRayMarchFeatureSet
{
  /// Colour and opacity from the 1D lookup table, or the lab's (d, d, d, d).
  bool TransferFunction = true;
  /// Opacity correction exp(-tau ds) as VTK (false: the lab's first-order ds * alpha).
  bool OpacityCorrected = true;
  /// First sample offset by a noise texture instead of one whole step.
  bool Jitter = false;
  /// Number of VTK clipping planes (0 to 8) that shorten each ray.
  int ClippingPlanes = 0;
  /// Rays stop at opaque geometry already in the depth buffer.
  bool OpaqueDepth = true;

  bool operator==(const vtkRayMarchFeatureSet& o) const
  {
    return this->TransferFunction == o.TransferFunction &&
      this->OpacityCorrected == o.OpacityCorrected && this->Jitter == o.Jitter &&
      this->ClippingPlanes == o.ClippingPlanes && this->OpaqueDepth == o.OpaqueDepth;
  }
  bool operator!=(const vtkRayMarchFeatureSet& o) const { return !(*this == o); }
};

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchFeatureSet.h
