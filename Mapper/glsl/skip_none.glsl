// No empty-space skipping: the ray keeps its whole interval.
void skipEmptyEnds(float tFirst, inout int firstIndex, inout float tExit)
{
}
