# A tiny outside project that uses an *installed* vtkRayMarch, the way a user would:
#   find_package(VTK ...) then find_package(RayMarch REQUIRED), link RayMarch::Mapper (only),
#   vtk_module_autoinit. Configured, built and run by the Consumer.* ctest tests
#   (Testing/Consumer/ConsumerTest.cmake) against a fresh `cmake --install` of the project.
cmake_minimum_required(VERSION 3.16)

# Debian's VTK config needs C enabled (MPI::MPI_C), hence C and CXX.
project(RayMarchConsumer C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingVolume)
find_package(RayMarch REQUIRED)

message(STATUS "RayMarch ${RayMarch_VERSION} from ${RayMarch_DIR}")
get_target_property(raymarch_location RayMarch::Mapper LOCATION)
message(STATUS "RayMarch::Mapper library: ${raymarch_location}")

# For the Consumer.* tests: make sure the package and library come from the install tree
# under test, not from another RayMarch found on the system or from the build tree.
set(RAYMARCH_CONSUMER_EXPECTED_PREFIX "" CACHE PATH
  "If set, fail unless RayMarch::Mapper is found under this install prefix")
if (RAYMARCH_CONSUMER_EXPECTED_PREFIX)
  get_filename_component(expected_prefix "${RAYMARCH_CONSUMER_EXPECTED_PREFIX}" REALPATH)
  foreach (found IN ITEMS "${RayMarch_DIR}" "${raymarch_location}")
    get_filename_component(found_real "${found}" REALPATH)
    string(FIND "${found_real}/" "${expected_prefix}/" position)
    if (NOT position EQUAL 0)
      message(FATAL_ERROR
        "${found} is not under the expected install prefix ${expected_prefix}")
    endif ()
  endforeach ()
endif ()

# The package gives both modules' targets; the mapper's include path has its public header
# and none of the private ones (the classes the mapper is made of are not installed).
if (NOT TARGET RayMarch::Reference)
  message(FATAL_ERROR "find_package(RayMarch) did not give the target RayMarch::Reference")
endif ()
get_target_property(raymarch_include_dirs RayMarch::Mapper INTERFACE_INCLUDE_DIRECTORIES)
foreach (header IN ITEMS vtkRayMarchVolumeMapper.h vtkRayMarchRaySetup.h)
  unset(raymarch_header CACHE)
  find_file(raymarch_header NAMES ${header} PATHS ${raymarch_include_dirs} NO_DEFAULT_PATH)
  if (header STREQUAL "vtkRayMarchVolumeMapper.h" AND NOT raymarch_header)
    message(FATAL_ERROR "${header} is not in RayMarch::Mapper's include path")
  elseif (NOT header STREQUAL "vtkRayMarchVolumeMapper.h" AND raymarch_header)
    message(FATAL_ERROR "the private header ${header} is installed: ${raymarch_header}")
  endif ()
  unset(raymarch_header CACHE)
endforeach ()

add_executable(raymarch-consumer consumer.cxx)
# One place for the program with every generator (the genex keeps multi-config generators
# from adding a per-configuration folder), so that the Consumer.render test finds it.
set_target_properties(raymarch-consumer PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "$<1:${CMAKE_BINARY_DIR}/bin>")
target_link_libraries(raymarch-consumer PRIVATE
  RayMarch::Mapper
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume)
# The object factories: vtkRenderWindow::New() etc. must give the OpenGL2 classes.
vtk_module_autoinit(TARGETS raymarch-consumer MODULES RayMarch::Mapper VTK::RenderingOpenGL2)
# RayMarch::Mapper is an imported target with an absolute IMPORTED_LOCATION, so CMake puts
# its folder in the executable's build RPATH: the program runs from the build tree as is.
