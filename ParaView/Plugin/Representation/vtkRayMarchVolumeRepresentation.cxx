#include "vtkRayMarchVolumeRepresentation.h"

#include "vtkObjectFactory.h"
#include "vtkRayMarchVolumeMapper.h"

vtkStandardNewMacro(vtkRayMarchVolumeRepresentation);

//------------------------------------------------------------------------------
vtkRayMarchVolumeRepresentation::vtkRayMarchVolumeRepresentation()
{
  // VolumeMapper (a vtkSmartPointer) releases the superclass's mapper.
  this->RayMarchMapper = vtkRayMarchVolumeMapper::New();
  this->VolumeMapper = this->RayMarchMapper;
  this->RayMarchMapper->Delete();
}

//------------------------------------------------------------------------------
vtkRayMarchVolumeRepresentation::~vtkRayMarchVolumeRepresentation() = default;

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  this->RayMarchMapper->SetWholeExtent(this->WholeExtent);
}

// The mapper's settings, passed on as they are (the mapper checks them).
#define vtkRayMarchForwardToMapper(name, type)                                                     \
  void vtkRayMarchVolumeRepresentation::Set##name(type value)                                      \
  {                                                                                                \
    this->RayMarchMapper->Set##name(value);                                                        \
    this->Modified();                                                                              \
  }
vtkRayMarchForwardToMapper(SampleDistance, double);
vtkRayMarchForwardToMapper(AutoAdjustSampleDistances, int);
vtkRayMarchForwardToMapper(UseJittering, int);
vtkRayMarchForwardToMapper(JitterNoise, int);
vtkRayMarchForwardToMapper(PreIntegration, int);
vtkRayMarchForwardToMapper(EmptySpaceSkipping, int);
vtkRayMarchForwardToMapper(ProgressiveRefinement, int);
vtkRayMarchForwardToMapper(ProgressiveFrames, int);
#undef vtkRayMarchForwardToMapper

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RayMarchMapper:\n";
  this->RayMarchMapper->PrintSelf(os, indent.GetNextIndent());
}
