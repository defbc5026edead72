# vtkRayMarch: a VTK module with its own GPU ray-marching volume mapper (RayMarch::Mapper), and
# the module that validates it (RayMarch::Reference).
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
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc CommonSystem
  CommonTransforms FiltersSources IOImage IOXML ImagingCore InteractionStyle InteractionWidgets
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 opengl glew)

# Put every program and library of the build tree in one place.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Step 2: scan our two module descriptions: RayMarch::Mapper (the runtime: the mapper) and
# RayMarch::Reference (validation and demo code: the CPU reference renderer, the phantom,
# the image metrics, the lab's tissue preset).
vtk_module_scan(
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/Mapper/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Reference/vtk.module"
  REQUEST_MODULES   RayMarch::Mapper RayMarch::Reference
  PROVIDES_MODULES  raymarch_modules
  ENABLE_TESTS      OFF)

# Step 3: build them, and export both as targets of the CMake package "RayMarch".
vtk_module_build(
  MODULES             ${raymarch_modules}
  INSTALL_EXPORT      RayMarch
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/RayMarch"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/RayMarch"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "1")

# Step 3b: Python wrappers with VTK's own wrapping, as the package "raymarch" beside Debian's
# vtkmodules (build tree: lib/python3/dist-packages; install: the same under the prefix): one
# compiled module per VTK module, raymarch.vtkRayMarchMapper and raymarch.vtkRayMarchReference.
option(RAYMARCH_WRAP_PYTHON "Wrap the module for VTK's Python (needs python3-vtk9, python3-dev)" ON)
if (RAYMARCH_WRAP_PYTHON)
  if (NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    # Debian's interpreter is the one with Debian's VTK bindings.
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with VTK's bindings")
  endif ()
  find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development)
  set(RAYMARCH_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
  vtk_module_wrap_python(
    MODULES             ${raymarch_modules}
    TARGET              RayMarch::Python
    PYTHON_PACKAGE      raymarch
    MODULE_DESTINATION  "${RAYMARCH_PYTHON_SITE}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/RayMarch"
    INSTALL_EXPORT      RayMarchPython
    INSTALL_HEADERS     OFF
    BUILD_STATIC        OFF)
  # Installed, the compiled modules find the libraries three folders up (lib/).
  foreach (python_module IN ITEMS vtkRayMarchMapperPython vtkRayMarchReferencePython)
    if (TARGET ${python_module} AND NOT APPLE AND NOT WIN32)
      set_target_properties(${python_module} PROPERTIES INSTALL_RPATH "$ORIGIN/../../..")
    endif ()
  endforeach ()
  # The package's __init__.py, in the build tree and installed.
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/raymarch/__init__.py"
    "${CMAKE_BINARY_DIR}/${RAYMARCH_PYTHON_SITE}/raymarch/__init__.py" COPYONLY)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/raymarch/__init__.py"
    DESTINATION "${RAYMARCH_PYTHON_SITE}/raymarch")
endif ()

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

# Step 6: the ParaView plugin, in its own build tree (ParaView 5.11 has its own VTK 9.2).
include(ParaView/RayMarchParaView.cmake)
