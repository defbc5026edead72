// No clipping planes.
void clipRayInterval(inout float tEnter, inout float tStop)
{
}
