#include "vtkRayMarchComponentTables.h"

#include "vtkRayMarchVolumeTexture.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"

//------------------------------------------------------------------------------
bool vtkRayMarchComponentTables::Update(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* property,
  vtkRayMarchFeatureSet::ComponentKind kind,
  int count,
  const vtkRayMarchVolumeTexture& volume,
  double step,
  bool vtkRules,
  bool refined,
  std::string& error)
{
  using Kind = vtkRayMarchFeatureSet::ComponentKind;
  // Per table: whose functions (colour, opacity), over which component's range.
  struct Source
  {
    int Color, Opacity, Range;
  };
  std::array<Source, 4> sources{};
  this->Independent = kind == Kind::Independent;
  if (this->Independent)
  {
    this->Used = count;
    for (int i = 0; i < count; ++i)
    {
      sources[i] = { i, i, i };
      this->Weights[i] = static_cast<float>(property->GetComponentWeight(i));
    }
  }
  else if (kind == Kind::ColorOpacity)
  {
    this->Used = 2;
    sources[0] = { 0, 0, 0 };
    sources[1] = { 0, 0, 1 };
  }
  else
  {
    this->Used = 1;
    sources[0] = { 0, 0, 3 };
  }
  for (int t = 0; t < this->Used; ++t)
  {
    const Source& source = sources[t];
    // The unit distance is the opacity's component's (the table's range component), as VTK.
    const int unit = this->Independent ? source.Opacity : source.Range;
    vtkPiecewiseFunction* opacity = property->GetScalarOpacity(source.Opacity);
    if (opacity->GetSize() == 0)
    {
      error = "the scalar-opacity function of component " + std::to_string(source.Opacity) +
        " has no points: every sample would be transparent. Add points (AddPoint) to it";
      return false;
    }
    vtkVolumeProperty* functions = this->Entries[t].Functions;
    // VTK 9.1 colours with the RGB function whatever ColorChannels says (see the table).
    if (!vtkRules && property->GetColorChannels(source.Color) == 1)
    {
      functions->SetColor(property->GetGrayTransferFunction(source.Color));
    }
    else
    {
      functions->SetColor(property->GetRGBTransferFunction(source.Color));
    }
    functions->SetScalarOpacity(opacity);
    functions->SetInterpolationType(property->GetInterpolationType());
    const double unitDistance = property->GetScalarOpacityUnitDistance(unit);
    this->Entries[t].Table.Update(window,
      functions,
      volume.GetComponentRange(source.Range),
      step / (unitDistance > 0.0 ? unitDistance : 1.0),
      vtkRules,
      refined);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkRayMarchComponentTables::Bind(vtkShaderProgram* program) const
{
  static const char* const names[4] = {
    "in_componentTable0", "in_componentTable1", "in_componentTable2", "in_componentTable3"
  };
  for (int t = 0; t < this->Used; ++t)
  {
    this->Entries[t].Table.Bind(program, names[t]);
  }
  if (this->Independent)
  {
    program->SetUniform4f("in_componentWeights", this->Weights);
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchComponentTables::Unbind() const
{
  for (int t = 0; t < this->Used; ++t)
  {
    this->Entries[t].Table.Unbind();
  }
}

//------------------------------------------------------------------------------
int vtkRayMarchComponentTables::GetBuildCount() const
{
  int builds = 0;
  for (const Entry& entry : this->Entries)
  {
    builds += entry.Table.GetBuildCount();
  }
  return builds;
}

//------------------------------------------------------------------------------
void vtkRayMarchComponentTables::ReleaseGraphicsResources(vtkWindow* window)
{
  for (Entry& entry : this->Entries)
  {
    entry.Table.ReleaseGraphicsResources(window);
  }
}
