// Isosurface hits leave the depth buffer as it is.
void recordHit(float t)
{
}

void finishRay()
{
}
