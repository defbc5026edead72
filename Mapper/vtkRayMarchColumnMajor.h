/**
 * @file    vtkRayMarchColumnMajor.h
 * @brief   Row-major double matrices as the column-major floats glUniformMatrix*fv(...,
 *          GL_FALSE, ...) expects: the matrices are composed in double on the CPU
 *          (vtkRayMarchRaySetup) and rounded to float once, here.
 */
#ifndef vtkRayMarchColumnMajor_h
#define vtkRayMarchColumnMajor_h

#include <array> // for std::array

template<int N>
std::array<float, N * N> vtkRayMarchColumnMajor(const double* rowMajor)
{
  std::array<float, N * N> out{};
  for (int r = 0; r < N; ++r)
  {
    for (int c = 0; c < N; ++c)
    {
      out[c * N + r] = static_cast<float>(rowMajor[r * N + c]);
    }
  }
  return out;
}

#endif
// VTK-HeaderTest-Exclude: vtkRayMarchColumnMajor.h
