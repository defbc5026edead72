// Isosurface hit refinement (Hadwiger et al. 2005): the crossing of `iso` lies between two
// samples; RAYMARCH_REFINEMENT_STEPS bisections of that step leave the hit within
// step / 2^(steps + 1) of the crossing of the interpolated density (step / 32 with 4).
float refineHit(float tBefore, float densityBefore, float tAfter, float densityAfter, float iso)
{
  float a = tBefore;
  float b = tAfter;
  float below = sign(densityBefore - iso);
  for (int i = 0; i < RAYMARCH_REFINEMENT_STEPS; ++i)
  {
    float m = 0.5 * (a + b);
    if (sign(sampleDensity(g_rayOriginTC + m * g_rayDirTC) - iso) == below)
    {
      a = m;
    }
    else
    {
      b = m;
    }
  }
  return 0.5 * (a + b);
}
