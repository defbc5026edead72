//VTK::System::Dec

// vtkRayMarch vertex shader: one quad that covers the volume's box on screen, given directly
// in normalized device coordinates. Each fragment then builds its own ray (raymarch_fs.glsl)
// from three points in homogeneous texture coordinates: on the near plane, on the far plane
// and on the near cap. They are linear in NDC x and y, so linear (noperspective)
// interpolation gives each fragment in_ndcToTC * (x, y, z, 1) at its own NDC x, y, which
// it gets the same way.
in vec2 vertexNDC;

uniform mat4 in_ndcToTC;
uniform float in_nearCapNDC;

noperspective out vec2 v_ndcXY;
noperspective out vec4 v_nearTC;
noperspective out vec4 v_farTC;
noperspective out vec4 v_capTC;

void main()
{
  v_ndcXY = vertexNDC;
  v_nearTC = in_ndcToTC * vec4(vertexNDC, -1.0, 1.0);
  v_farTC = in_ndcToTC * vec4(vertexNDC, 1.0, 1.0);
  v_capTC = in_ndcToTC * vec4(vertexNDC, in_nearCapNDC, 1.0);
  gl_Position = vec4(vertexNDC, 0.0, 1.0);
}
