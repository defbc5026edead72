# vtkRayMarch: a VTK module with its own GPU ray-marching volume mapper.
cmake_minimum_required(VERSION 3.16)

# Debian's VTK config needs C enabled (MPI::MPI_C), hence C and CXX.
project(RayMarch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build the module as a shared library" ON)

include(GNUInstallDirs)
# Installed programs find the installed library beside them.
if (NOT APPLE AND NOT WIN32)
  file(RELATIVE_PATH raymarch_bin_to_lib "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
  set(CMAKE_INSTALL_RPATH "$ORIGIN/${raymarch_bin_to_lib}")
endif ()
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
include(CTest)

option(RAYMARCH_BUILD_EXAMPLES "Build the render, compare and viewer programs" ON)

# Step 1: find VTK with every module this project uses (the mapper, the tests, the examples).
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem CommonTransforms
  FiltersSources IOImage IOXML ImagingCore InteractionStyle
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 opengl glew)

# Put every program and library of the build tree in one place.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Step 2: scan our module description (Mapper/vtk.module).
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Mapper/vtk.module"
  REQUEST_MODULES   RayMarch::Mapper
  PROVIDES_MODULES  raymarch_modules
  ENABLE_TESTS      OFF)

# Step 3: build it, and export it as the CMake package "RayMarch".
vtk_module_build(
  MODULES             ${raymarch_modules}
  INSTALL_EXPORT      RayMarch
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/RayMarch"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/RayMarch"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "1")

# Step 4: the package's config file, so that find_package(RayMarch) works after install.
include(CMakePackageConfigHelpers)
configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/CMake/RayMarchConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/RayMarchConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/RayMarch")
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/RayMarchConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/RayMarchConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/RayMarchConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/RayMarch")

# Step 5: programs and tests.
if (RAYMARCH_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
