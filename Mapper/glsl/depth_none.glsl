// No opaque geometry to stop the rays.
float opaqueGeometryDistance(vec2 ndcXY)
{
  return 3.4e38;
}
