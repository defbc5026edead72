# raymarch-viewer: the lab's control panel (Dear ImGui) drawn inside a VTK render window, over
# vtkRayMarchVolumeMapper (and VTK's vtkGPUVolumeRayCastMapper, to compare).
#
# Dear ImGui comes from Debian's libimgui-dev: headers in /usr/include/imgui, one static
# library (libimgui.a) that also holds the OpenGL3 backend (imgui_impl_opengl3); its font
# code calls stb_truetype / stb_rect_pack from libstb (libstb-dev, "Requires: stb" in
# imgui.pc). Without them the viewer is skipped with a message; the rest builds as before.
find_path(RAYMARCH_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui
  DOC "Folder holding imgui.h (Debian: /usr/include/imgui)")
find_path(RAYMARCH_IMGUI_BACKEND_INCLUDE_DIR imgui_impl_opengl3.h
  HINTS "${RAYMARCH_IMGUI_INCLUDE_DIR}/backends" PATH_SUFFIXES imgui/backends
  DOC "Folder holding imgui_impl_opengl3.h (Debian: /usr/include/imgui/backends)")
find_library(RAYMARCH_IMGUI_LIBRARY NAMES imgui DOC "Dear ImGui with its OpenGL3 backend")
find_library(RAYMARCH_STB_LIBRARY NAMES stb
  DOC "stb (Debian's imgui takes stb_truetype and stb_rect_pack from it); may be empty")
set(raymarch_imgui_libraries "${RAYMARCH_IMGUI_LIBRARY}")
if (RAYMARCH_STB_LIBRARY)
  list(APPEND raymarch_imgui_libraries "${RAYMARCH_STB_LIBRARY}")
endif ()
list(APPEND raymarch_imgui_libraries ${CMAKE_DL_LIBS})
if (NOT RAYMARCH_IMGUI_INCLUDE_DIR OR NOT RAYMARCH_IMGUI_BACKEND_INCLUDE_DIR
    OR NOT RAYMARCH_IMGUI_LIBRARY)
  message(STATUS "raymarch-viewer: Dear ImGui not found (Debian: apt-get install libimgui-dev); "
    "the viewer is not built")
  return()
endif ()

# The library must hold the OpenGL3 backend (Debian's does; a plain imgui build may not).
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)
cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_INCLUDES
  "${RAYMARCH_IMGUI_INCLUDE_DIR}" "${RAYMARCH_IMGUI_BACKEND_INCLUDE_DIR}")
set(CMAKE_REQUIRED_LIBRARIES ${raymarch_imgui_libraries})
check_cxx_source_compiles([=[
#include <imgui.h>
#include <imgui_impl_opengl3.h>
int main() { ImGui::CreateContext(); return ImGui_ImplOpenGL3_Init("#version 150") ? 0 : 1; }
]=] RAYMARCH_IMGUI_HAS_OPENGL3_BACKEND)
cmake_pop_check_state()
if (NOT RAYMARCH_IMGUI_HAS_OPENGL3_BACKEND)
  message(STATUS "raymarch-viewer: ${raymarch_imgui_libraries} do not link a program calling "
    "ImGui_ImplOpenGL3_Init (Debian: libimgui-dev and libstb-dev); the viewer is not built")
  return()
endif ()

add_library(raymarch_imgui INTERFACE)
target_include_directories(raymarch_imgui SYSTEM INTERFACE
  "${RAYMARCH_IMGUI_INCLUDE_DIR}" "${RAYMARCH_IMGUI_BACKEND_INCLUDE_DIR}")
target_link_libraries(raymarch_imgui INTERFACE ${raymarch_imgui_libraries})

add_executable(raymarch-viewer
  raymarch-viewer.cxx
  ViewerApp.cxx
  ViewerApp.h
  ViewerFrameCache.cxx
  ViewerFrameCache.h
  ViewerFrames.cxx
  ViewerImGui.cxx
  ViewerImGui.h
  ViewerLoader.cxx
  ViewerLoader.h
  ViewerPanel.cxx
  ViewerPanel.h
  ViewerScene.cxx
  ViewerScene.h
  ViewerScript.cxx
  ViewerScript.h
  ViewerScriptChecks.cxx
  ViewerScriptImages.cxx
  ViewerScriptImages.h
  ViewerScriptInput.cxx
  ViewerScriptX11.cxx
  ViewerSettings.h
  ViewerState.h
  ViewerStateTable.cxx
  ViewerStateTable.h
  ViewerVolumeWriter.cxx
  ViewerVolumeWriter.h)
target_link_libraries(raymarch-viewer
  PRIVATE
    raymarch_examples_common
    raymarch_imgui
    RayMarch::Mapper
    RayMarch::Reference
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonTransforms
    VTK::IOImage
    VTK::IOXML
    VTK::InteractionStyle
    VTK::InteractionWidgets
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2
    VTK::glew
    VTK::opengl)
# Scripted sessions may send their events through the X server (ViewerScript's "x11 on").
find_package(X11 QUIET)
if (TARGET X11::X11)
  target_link_libraries(raymarch-viewer PRIVATE X11::X11)
  target_compile_definitions(raymarch-viewer PRIVATE RAYMARCH_VIEWER_HAS_X11)
endif ()
# Where the default CT is looked for when no file is given: beside the build tree's bin/
# (found at run time from the executable's path), then these two (this build tree, and the
# folder ./setup.sh converts to by default).
target_compile_definitions(raymarch-viewer PRIVATE
  RAYMARCH_VIEWER_BUILD_DEFAULT="${CMAKE_BINARY_DIR}/Data/cranium/cranium.mhd"
  RAYMARCH_VIEWER_SETUP_DEFAULT="${PROJECT_SOURCE_DIR}/build/Data/cranium/cranium.mhd"
  RAYMARCH_VIEWER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vtk_module_autoinit(
  TARGETS raymarch-viewer
  MODULES
    VTK::InteractionStyle
    VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2)
install(TARGETS raymarch-viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
