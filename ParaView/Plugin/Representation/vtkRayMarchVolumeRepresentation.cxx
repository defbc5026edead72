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

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::SetSampleDistance(double distance)
{
  this->RayMarchMapper->SetSampleDistance(distance);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::SetAutoAdjustSampleDistances(int on)
{
  this->RayMarchMapper->SetAutoAdjustSampleDistances(on);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::SetUseJittering(int on)
{
  this->RayMarchMapper->SetUseJittering(on);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::SetJitterNoise(int noise)
{
  this->RayMarchMapper->SetJitterNoise(noise);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::SetPreIntegration(int on)
{
  this->RayMarchMapper->SetPreIntegration(on);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::SetEmptySpaceSkipping(int on)
{
  this->RayMarchMapper->SetEmptySpaceSkipping(on);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::SetProgressiveRefinement(int on)
{
  this->RayMarchMapper->SetProgressiveRefinement(on);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::SetProgressiveFrames(int frames)
{
  this->RayMarchMapper->SetProgressiveFrames(frames);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RayMarchMapper:\n";
  this->RayMarchMapper->PrintSelf(os, indent.GetNextIndent());
}
