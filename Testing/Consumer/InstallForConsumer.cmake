# Run by the Consumer.install test (cmake -P): install the project's build tree into a
# fresh prefix and check that the CMake package is complete.
#
#   -DRAYMARCH_BUILD_DIR=<the project's build tree>
#   -DRAYMARCH_PREFIX=<install prefix; removed first, so no file of an earlier run remains>
#   -DRAYMARCH_LIBRARY=<the built library, $<TARGET_FILE:RayMarch::Mapper>>
#   -DRAYMARCH_LIBRARY_NAME=<its file name, $<TARGET_FILE_NAME:RayMarch::Mapper>>
#   -DRAYMARCH_REFERENCE_LIBRARY_NAME=<$<TARGET_FILE_NAME:RayMarch::Reference>>
#   -DRAYMARCH_LIBDIR=<CMAKE_INSTALL_LIBDIR>  -DRAYMARCH_INCLUDEDIR=<CMAKE_INSTALL_INCLUDEDIR>
#   -DRAYMARCH_CONFIG=<$<CONFIG>, may be empty>
cmake_minimum_required(VERSION 3.16)

foreach (var IN ITEMS RAYMARCH_BUILD_DIR RAYMARCH_PREFIX RAYMARCH_LIBRARY RAYMARCH_LIBRARY_NAME
    RAYMARCH_REFERENCE_LIBRARY_NAME RAYMARCH_LIBDIR RAYMARCH_INCLUDEDIR)
  if (NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "InstallForConsumer.cmake: ${var} is not set")
  endif ()
endforeach ()

# `cmake --install` copies what was built; it builds nothing. The tests run after a full
# build of the project, so the library must be there.
if (NOT EXISTS "${RAYMARCH_LIBRARY}")
  message(FATAL_ERROR
    "The project's library ${RAYMARCH_LIBRARY} does not exist: build the project "
    "(cmake --build ${RAYMARCH_BUILD_DIR}) before running the Consumer tests.")
endif ()

file(REMOVE_RECURSE "${RAYMARCH_PREFIX}")

set(install_command "${CMAKE_COMMAND}" --install "${RAYMARCH_BUILD_DIR}"
  --prefix "${RAYMARCH_PREFIX}")
if (NOT "${RAYMARCH_CONFIG}" STREQUAL "")
  list(APPEND install_command --config "${RAYMARCH_CONFIG}")
endif ()
string(REPLACE ";" " " install_command_text "${install_command}")
message(STATUS "Running: ${install_command_text}")
execute_process(COMMAND ${install_command} RESULT_VARIABLE install_result)
if (NOT install_result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${install_result})")
endif ()

# What an outside project needs from the package.
set(cmake_dir "${RAYMARCH_PREFIX}/${RAYMARCH_LIBDIR}/cmake/RayMarch")
set(include_dir "${RAYMARCH_PREFIX}/${RAYMARCH_INCLUDEDIR}/RayMarch")
set(expected
  "${cmake_dir}/RayMarchConfig.cmake"
  "${cmake_dir}/RayMarchConfigVersion.cmake"
  "${cmake_dir}/RayMarch-targets.cmake"
  "${cmake_dir}/RayMarch-vtk-module-properties.cmake"
  "${RAYMARCH_PREFIX}/${RAYMARCH_LIBDIR}/${RAYMARCH_LIBRARY_NAME}"
  "${RAYMARCH_PREFIX}/${RAYMARCH_LIBDIR}/${RAYMARCH_REFERENCE_LIBRARY_NAME}")
# The headers, exactly: RayMarch::Mapper's public one and RayMarch::Reference's. The classes
# the mapper is made of (vtkRayMarchRaySetup, vtkRayMarchVolumeTexture, ...) are private.
set(expected_headers
  vtkRayMarchImageMetrics.h
  vtkRayMarchMapperModule.h
  vtkRayMarchPhantomSource.h
  vtkRayMarchReferenceModule.h
  vtkRayMarchReferenceRenderer.h
  vtkRayMarchTissuePreset.h
  vtkRayMarchVolumeMapper.h)
foreach (header IN LISTS expected_headers)
  list(APPEND expected "${include_dir}/${header}")
endforeach ()
set(missing)
foreach (file IN LISTS expected)
  if (EXISTS "${file}")
    message(STATUS "Installed: ${file}")
  else ()
    list(APPEND missing "${file}")
  endif ()
endforeach ()
if (missing)
  string(REPLACE ";" "\n  " missing "${missing}")
  message(FATAL_ERROR "The install tree lacks:\n  ${missing}")
endif ()
file(GLOB_RECURSE installed_headers RELATIVE "${include_dir}" "${include_dir}/*")
list(REMOVE_ITEM installed_headers ${expected_headers})
if (installed_headers)
  string(REPLACE ";" "\n  " installed_headers "${installed_headers}")
  message(FATAL_ERROR "Headers a mapper user does not need are installed in ${include_dir}:\n  "
    "${installed_headers}")
endif ()

message(STATUS "RayMarch package installed in ${RAYMARCH_PREFIX}")
