#include "vtkRayMarchVolumeRepresentation.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRayMarchVolumeMapper.h"
#include "vtkStreamingDemandDrivenPipeline.h"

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
int vtkRayMarchVolumeRepresentation::RequestUpdateExtent(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    inputVector[0]->GetInformationObject(i)->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkRayMarchVolumeRepresentation::RequestData(vtkInformation* request,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  if (input && input->HasAnyGhostCells() && vtkImageData::SafeDownCast(this->Cache))
  {
    // The bounds, the outline and the ordering stay the cropped piece's (the superclass's).
    vtkNew<vtkImageData> withGhosts;
    withGhosts->ShallowCopy(input);
    this->Cache = withGhosts;
  }
  return 1;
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
vtkRayMarchForwardToMapper(InteriorEmptySpaceSkipping, int);
vtkRayMarchForwardToMapper(AutomaticEmptySpaceSkipping, int);
vtkRayMarchForwardToMapper(TableLookup, int);
vtkRayMarchForwardToMapper(MaximumBrickSize, int);
vtkRayMarchForwardToMapper(GPUMemoryBudget, vtkIdType);
vtkRayMarchForwardToMapper(ProgressiveRefinement, int);
vtkRayMarchForwardToMapper(ProgressiveFrames, int);
vtkRayMarchForwardToMapper(ProgressiveHalvings, int);
#undef vtkRayMarchForwardToMapper

//------------------------------------------------------------------------------
int vtkRayMarchVolumeRepresentation::GetNumberOfBricks() const
{
  return this->RayMarchMapper->GetNumberOfBricks();
}

//------------------------------------------------------------------------------
void vtkRayMarchVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RayMarchMapper:\n";
  this->RayMarchMapper->PrintSelf(os, indent.GetNextIndent());
}
