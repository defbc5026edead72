// No jitter: the first sample lies one whole step inside the box (VTK: g_rayJitter = g_dirStep).
float rayStartOffset()
{
  return 1.0;
}
