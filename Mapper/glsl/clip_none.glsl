// No clipping planes.
void clipRayInterval(inout float tEnter, inout float tExit, inout float tStop)
{
}
