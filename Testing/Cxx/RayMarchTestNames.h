// Readable names for parameterised GoogleTests: INSTANTIATE_TEST_SUITE_P's name generator
// makes each case's name (and so its ctest name, Testing/DiscoverTests.cmake) from its
// parameter instead of an index and the parameter's raw bytes.
#ifndef RayMarchTestNames_h
#define RayMarchTestNames_h

#include "vtkImageData.h" // for vtkImageScalarTypeNameMacro

#include <string>

namespace raymarch_test
{
/// A VTK scalar type as a test name: "unsigned char" -> "unsigned_char".
inline std::string ScalarTypeTestName(int type)
{
  std::string name = vtkImageScalarTypeNameMacro(type);
  for (char& ch : name)
  {
    if (ch == ' ')
    {
      ch = '_';
    }
  }
  return name;
}
}

#endif
