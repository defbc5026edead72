//VTK::System::Dec

// vtkRayMarch vertex shader: one quad that covers the volume's box on screen, given directly
// in normalized device coordinates. Each fragment then builds its own ray (raymarch_fs.glsl).
in vec2 vertexNDC;

void main()
{
  gl_Position = vec4(vertexNDC, 0.0, 1.0);
}
