#include "vtkRayMarchProgressiveRefinement.h"

#include <cmath>

//------------------------------------------------------------------------------
double vtkRayMarchProgressiveRefinement::Rotation(int k)
{
  const double x = k * GoldenRatioConjugate;
  return x - std::floor(x);
}

//------------------------------------------------------------------------------
vtkRayMarchProgressiveRefinement::Plan vtkRayMarchProgressiveRefinement::Next(bool changed,
  int frames,
  bool preview,
  int halvings) const
{
  Plan plan;
  plan.Restarted = changed || !this->Started;
  int accumulated = plan.Restarted ? 0 : this->Accumulated;
  plan.Level = plan.Restarted ? 0 : this->Level;
  if (accumulated >= frames && plan.Level < halvings)
  {
    plan.Level++; // the next level: half the step, a new mean
    accumulated = 0;
  }
  const bool previewShown = plan.Restarted ? false : this->PreviewShown;
  if (preview && !previewShown && accumulated == 0)
  {
    plan.What = Kind::Preview;
    plan.Clear = true;
    return plan;
  }
  if (accumulated >= frames)
  {
    plan.What = Kind::Show;
    plan.Divisor = accumulated;
    return plan;
  }
  plan.What = Kind::March;
  plan.Clear = accumulated == 0;
  plan.Rotation = Rotation(accumulated);
  plan.Divisor = accumulated + 1;
  plan.Converges = plan.Divisor == frames && plan.Level >= halvings;
  return plan;
}

//------------------------------------------------------------------------------
void vtkRayMarchProgressiveRefinement::Commit(const Plan& plan)
{
  if (plan.Restarted)
  {
    this->Started = true;
    this->Accumulated = 0;
    this->PreviewShown = false;
  }
  this->Level = plan.Level;
  this->Converged = plan.What == Kind::Show || plan.Converges;
  if (plan.What == Kind::Preview)
  {
    this->PreviewShown = true;
  }
  else if (plan.What == Kind::March)
  {
    this->Accumulated = plan.Divisor;
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchProgressiveRefinement::Reset()
{
  this->Started = false;
  this->Accumulated = 0;
  this->Level = 0;
  this->PreviewShown = false;
  this->Converged = false;
}
