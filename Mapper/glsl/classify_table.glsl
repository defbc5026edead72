// Classification by the transfer-function table (vtkRayMarchTransferFunctionTable): a 1D
// RGBA texture of W entries over the density range [0, 1]; its alpha is already the opacity
// of one step. 1D, not W x 1 as VTK's: a linear lookup reads 2 texels instead of 4.
uniform sampler1D in_transferFunction;

vec4 classify(float density)
{
  return textureLod(in_transferFunction, density, 0.0);
}
