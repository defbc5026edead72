// Single-sampled frames: the fragment covers its pixel.
void writeSampleCoverage()
{
}
