// No hit refinement (VTK 9.1): the hit is the sample after the crossing.
float refineHit(float tBefore, float densityBefore, float tAfter, float densityAfter, float iso)
{
  return tAfter;
}
