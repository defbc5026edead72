// No empty-space skipping: every sample index is visited.
int skipEmptySpace(int index, vec3 posTC, float tFirst)
{
  return index;
}
