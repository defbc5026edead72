// Storage of every scalar type and the texel -> density map the shader applies.
#include "RayMarchTestNames.h"
#include "vtkRayMarchVolumeTexture.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtk_glew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace
{
// What OpenGL returns for a stored value: unsigned normalized formats divide by 2^bits - 1,
// signed ones by 2^(bits - 1) - 1 and clamp to -1 (OpenGL 4.5, 2.3.5.1).
double TexelFromStored(double stored, unsigned int internalFormat)
{
  switch (internalFormat)
  {
    case GL_R8:
      return stored / 255.0;
    case GL_R16:
      return stored / 65535.0;
    case GL_R8_SNORM:
      return std::max(stored / 127.0, -1.0);
    case GL_R16_SNORM:
      return std::max(stored / 32767.0, -1.0);
    default:
      return stored;
  }
}

double StoredValue(const std::vector<unsigned char>& buffer, int vtkType, size_t i)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      return buffer[i];
    case VTK_UNSIGNED_SHORT:
      return reinterpret_cast<const std::uint16_t*>(buffer.data())[i];
    case VTK_SIGNED_CHAR:
      return reinterpret_cast<const std::int8_t*>(buffer.data())[i];
    case VTK_SHORT:
      return reinterpret_cast<const std::int16_t*>(buffer.data())[i];
    default:
      return reinterpret_cast<const float*>(buffer.data())[i];
  }
}
}

TEST(VolumeTexture, StorageKeepsPrecisionWithoutGrowing)
{
  EXPECT_EQ(vtkRayMarchVolumeTexture::ChooseStorage(VTK_UNSIGNED_CHAR).InternalFormat,
    static_cast<unsigned>(GL_R8));
  EXPECT_EQ(
    vtkRayMarchVolumeTexture::ChooseStorage(VTK_CHAR).InternalFormat, static_cast<unsigned>(GL_R8));
  EXPECT_EQ(vtkRayMarchVolumeTexture::ChooseStorage(VTK_SIGNED_CHAR).InternalFormat,
    static_cast<unsigned>(GL_R8));
  EXPECT_EQ(vtkRayMarchVolumeTexture::ChooseStorage(VTK_SHORT).InternalFormat,
    static_cast<unsigned>(GL_R16_SNORM));
  EXPECT_EQ(vtkRayMarchVolumeTexture::ChooseStorage(VTK_UNSIGNED_SHORT).InternalFormat,
    static_cast<unsigned>(GL_R16));
  for (int type : { VTK_INT, VTK_UNSIGNED_INT, VTK_LONG, VTK_LONG_LONG, VTK_FLOAT, VTK_DOUBLE })
  {
    EXPECT_EQ(
      vtkRayMarchVolumeTexture::ChooseStorage(type).InternalFormat, static_cast<unsigned>(GL_R32F))
      << type;
  }
}

// Every type: the values survive storage exactly (or to float precision), and the density
// the shader computes is (value - min) / (max - min); short, stored signed normalized, reads
// its most negative value as the next one (-32768 as -32767: GL's SNORM rule).
class VolumeTextureTypes : public ::testing::TestWithParam<int>
{
};

TEST_P(VolumeTextureTypes, DensityIsTheNormalizedValue)
{
  const int type = GetParam();
  vtkSmartPointer<vtkDataArray> values;
  values.TakeReference(vtkDataArray::CreateDataArray(type));
  std::vector<double> input;
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
      input = { 0, 1, 17, 128, 254, 255 };
      break;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      input = { -128, -1, 0, 5, 127 };
      break;
    case VTK_SHORT:
      input = { -32768, -1024, 0, 40, 3071, 32767 };
      break;
    case VTK_UNSIGNED_SHORT:
      input = { 0, 1, 4095, 65535 };
      break;
    case VTK_INT:
      input = { -1207, -1000, 0, 3382 };
      break;
    default:
      input = { -2.5, 0.0, 0.125, 1e3 };
      break;
  }
  values->SetNumberOfTuples(static_cast<vtkIdType>(input.size()));
  for (size_t i = 0; i < input.size(); ++i)
  {
    values->SetTuple1(static_cast<vtkIdType>(i), input[i]);
  }
  double range[2];
  values->GetFiniteRange(range, 0);
  const auto storage = vtkRayMarchVolumeTexture::ChooseStorage(type);
  std::vector<unsigned char> buffer;
  vtkRayMarchVolumeTexture::Convert(values, storage, range, buffer);
  double scale, bias;
  vtkRayMarchVolumeTexture::DensityScaleBias(storage, range, scale, bias);
  for (size_t i = 0; i < input.size(); ++i)
  {
    const double texel =
      TexelFromStored(StoredValue(buffer, storage.VTKType, i), storage.InternalFormat);
    const bool snorm = storage.InternalFormat == GL_R16_SNORM;
    const double value = snorm && input[i] == -32768.0 ? -32767.0 : input[i];
    const double expected = (value - range[0]) / (range[1] - range[0]);
    EXPECT_NEAR(texel * scale + bias, expected, 1e-6) << "type " << type << " value " << input[i];
  }
}

INSTANTIATE_TEST_SUITE_P(AllTypes,
  VolumeTextureTypes,
  ::testing::Values(VTK_UNSIGNED_CHAR,
    VTK_CHAR,
    VTK_SIGNED_CHAR,
    VTK_SHORT,
    VTK_UNSIGNED_SHORT,
    VTK_INT,
    VTK_FLOAT,
    VTK_DOUBLE),
  [](const ::testing::TestParamInfo<int>& info)
  { return raymarch_test::ScalarTypeTestName(info.param); });

TEST(VolumeTexture, NonFiniteValuesNeverReachTheShader)
{
  vtkNew<vtkDoubleArray> values;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : { 1.0, nan, inf, -inf, 3.0 })
  {
    values->InsertNextValue(v);
  }
  double range[2];
  values->GetFiniteRange(range, 0);
  EXPECT_EQ(range[0], 1.0);
  EXPECT_EQ(range[1], 3.0);
  const auto storage = vtkRayMarchVolumeTexture::ChooseStorage(VTK_DOUBLE);
  std::vector<unsigned char> buffer;
  vtkRayMarchVolumeTexture::Convert(values, storage, range, buffer);
  const float* f = reinterpret_cast<const float*>(buffer.data());
  // Float storage holds the normalized density: 1 -> 0, 3 -> 1.
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_EQ(f[1], 0.0f); // NaN -> the minimum
  EXPECT_EQ(f[2], 1.0f); // +Inf -> the maximum
  EXPECT_EQ(f[3], 0.0f); // -Inf -> the minimum
  EXPECT_EQ(f[4], 1.0f);
}

TEST(VolumeTexture, ConstantVolumeHasNoDivisionByZero)
{
  const double range[2] = { 7.0, 7.0 };
  double scale = -1, bias = -1;
  vtkRayMarchVolumeTexture::DensityScaleBias(
    vtkRayMarchVolumeTexture::ChooseStorage(VTK_SHORT), range, scale, bias);
  EXPECT_EQ(scale, 0.0);
  EXPECT_EQ(bias, 0.0);
}

TEST(VolumeTexture, ExtremeAndNarrowRangesKeepTheirPrecision)
{
  // Near the limits of double the width would overflow; far from zero, float values would
  // lose the range: the density is computed in double before it is stored.
  const double huge[2] = { -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  EXPECT_DOUBLE_EQ(vtkRayMarchVolumeTexture::NormalizedDensity(0.0, huge), 0.5);
  EXPECT_DOUBLE_EQ(vtkRayMarchVolumeTexture::NormalizedDensity(huge[1], huge), 1.0);
  const double narrow[2] = { 2e9, 2e9 + 4095 };
  EXPECT_NEAR(vtkRayMarchVolumeTexture::NormalizedDensity(2e9 + 1, narrow), 1.0 / 4095, 1e-15);
  const double constant[2] = { 5, 5 };
  EXPECT_EQ(vtkRayMarchVolumeTexture::NormalizedDensity(5, constant), 0.0);
}

TEST(VolumeTexture, ConversionReportsItsProgressInChunks)
{
  // With a callback: 0 first, then one report per 1/ProgressSteps of the voxels, up to 1, and
  // the very same texels as without one.
  vtkNew<vtkDoubleArray> values;
  for (int i = 0; i < 1001; ++i)
  {
    values->InsertNextValue(0.5 * i - 100.0);
  }
  double range[2];
  values->GetFiniteRange(range, 0);
  const auto storage = vtkRayMarchVolumeTexture::ChooseStorage(VTK_DOUBLE);
  std::vector<unsigned char> plain;
  vtkRayMarchVolumeTexture::Convert(values, storage, range, plain);
  std::vector<unsigned char> reported;
  std::vector<double> fractions;
  std::string what;
  vtkRayMarchVolumeTexture::Convert(values,
    storage,
    range,
    reported,
    [&](double fraction, const std::string& text)
    {
      fractions.push_back(fraction);
      what = text;
    });
  EXPECT_EQ(reported, plain);
  ASSERT_EQ(fractions.size(), static_cast<size_t>(vtkRayMarchVolumeTexture::ProgressSteps) + 1);
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  for (size_t i = 1; i < fractions.size(); ++i)
  {
    EXPECT_GT(fractions[i], fractions[i - 1]);
  }
  EXPECT_NE(what.find("converting 1001 voxels of double"), std::string::npos) << what;
}
