# The ParaView plugin "RayMarch": vtkRayMarchVolumeMapper as a volume representation of image
# data, built against Debian's ParaView 5.11 and its own VTK 9.2. A project of its own: one
# build tree cannot hold VTK 9.1 (the project) and ParaView's VTK 9.2. The top-level build
# runs it as an external project when ParaView is found (RAYMARCH_PARAVIEW_PLUGIN).
cmake_minimum_required(VERSION 3.16)

# ParaView's VTK config needs C enabled (MPI::MPI_C), hence C and CXX.
project(RayMarchParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

set(RAYMARCH_PARAVIEW_PYTHON_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../build/ParaView/python3-paraview"
  CACHE PATH "python3-paraview unpacked by setup.sh (apt-get download + dpkg -x)")
if (NOT CMAKE_LIBRARY_ARCHITECTURE)
  set(paraview_config_dir "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11")
else ()
  set(paraview_config_dir "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11")
endif ()

include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/RayMarchParaViewImports.cmake")
raymarch_import_paraview_python_targets("${paraview_config_dir}" "${RAYMARCH_PARAVIEW_PYTHON_DIR}")
# VTK::Python, which ParaView's VTK exports, links Python3::Module.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development)
# RemotingViews only: the Qt components would need Debian's Qt 5 development packages.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
raymarch_point_hierarchies_at_unpacked("${paraview_config_dir}" "${RAYMARCH_PARAVIEW_PYTHON_DIR}")

option(BUILD_SHARED_LIBS "Build the plugin and its modules as shared libraries" ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# The mapper's module is built here too, from ../Mapper, against ParaView's VTK.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  plugins
  ENABLE_BY_DEFAULT ON)

paraview_plugin_build(
  PLUGINS           ${plugins}
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  PLUGINS_FILE_NAME "raymarch.paraview.plugins.xml")
