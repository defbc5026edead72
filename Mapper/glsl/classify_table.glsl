// Classification by the transfer-function table (vtkRayMarchTransferFunctionTable): a W x 1
// RGBA texture over the density range [0, 1]; its alpha is already the opacity of one step.
uniform sampler2D in_transferFunction;

vec4 classify(float density)
{
  return texture(in_transferFunction, vec2(density, 0.5));
}
