// The optional blend hooks' defaults, placed right after the blend file: a blend defines
// blendSample() and only those of beginBlend(), flushBlend() and endBlend() it needs, each
// announced by its RAYMARCH_BLEND_DEFINES_* macro; the others do nothing here.
#ifndef RAYMARCH_BLEND_DEFINES_BEGIN
void beginBlend(float tFirst)
{
}
#endif

#ifndef RAYMARCH_BLEND_DEFINES_FLUSH
void flushBlend(inout vec4 color)
{
}
#endif

#ifndef RAYMARCH_BLEND_DEFINES_END
void endBlend(float tEnd, inout vec4 color)
{
}
#endif
