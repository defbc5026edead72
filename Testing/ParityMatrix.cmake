# The parity matrix: one ctest per scene file in Testing/parity, each running raymarch-compare
# (Examples/Compare) on the scene, i.e. the same scene rendered by vtkRayMarchVolumeMapper and
# by vtkGPUVolumeRayCastMapper in the same window, compared pixel by pixel.
#
# A scene file states its tolerance and why (comments) and its thresholds as `min-psnr` and
# `min-within2`; they are passed again on the command line, so that `ctest -V` shows them.
# Scenes without thresholds (diff-*.scene) show a difference that is there on purpose; their
# test only checks that both mappers render (docs/parity.md lists their figures).
# Scenes on the trunk CT (RAYMARCH_SHARED_DATA_DIR) or the cranium CT (RAYMARCH_CRANIUM_CT)
# are skipped (exit code 77) when the file is absent. Every run leaves both images, the heat
# map and the figures (JSON) under Testing/Temporary/ParityMatrix-<scene>-*.
#
# Included from Testing/CMakeLists.txt; needs the raymarch-compare target
# (RAYMARCH_BUILD_EXAMPLES=ON).
if (NOT TARGET raymarch-compare)
  message(STATUS "ParityMatrix: raymarch-compare is not built (RAYMARCH_BUILD_EXAMPLES=OFF): "
    "no ParityMatrix tests")
  return()
endif ()

# The default CT as setup.sh converts it (Data/convert-invesalius.sh writes <repo>/build/Data);
# a build tree's own Data/cranium is used when it has one.
set(raymarch_cranium_default "${PROJECT_SOURCE_DIR}/build/Data/cranium/cranium.mhd")
if (EXISTS "${CMAKE_BINARY_DIR}/Data/cranium/cranium.mhd")
  set(raymarch_cranium_default "${CMAKE_BINARY_DIR}/Data/cranium/cranium.mhd")
endif ()
set(RAYMARCH_CRANIUM_CT "${raymarch_cranium_default}" CACHE FILEPATH
  "The converted cranium CT (cranium.mhd); parity scenes needing it skip without it")

set(raymarch_parity_dir "${CMAKE_CURRENT_SOURCE_DIR}/parity")
set(raymarch_parity_output "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(GLOB raymarch_parity_scenes CONFIGURE_DEPENDS "${raymarch_parity_dir}/*.scene")
list(SORT raymarch_parity_scenes)

foreach (scene_file IN LISTS raymarch_parity_scenes)
  get_filename_component(scene "${scene_file}" NAME_WLE)
  # The thresholds, from the scene file's own `min-psnr = X` and `min-within2 = Y` lines.
  file(STRINGS "${scene_file}" scene_thresholds REGEX "^[ \t]*min-(psnr|within2)[ \t]*=")
  set(threshold_args)
  foreach (line IN LISTS scene_thresholds)
    string(REGEX REPLACE "^[ \t]*(min-[a-z0-9]+)[ \t]*=[ \t]*([^ \t#]+).*$" "--\\1;\\2"
      pair "${line}")
    list(APPEND threshold_args ${pair})
  endforeach ()
  add_test(NAME ParityMatrix.${scene}
    COMMAND raymarch-compare
      --scene-file "${scene_file}"
      --define "RAYMARCH_SHARED_DATA_DIR=${RAYMARCH_SHARED_DATA_DIR}"
      --define "RAYMARCH_CRANIUM_CT=${RAYMARCH_CRANIUM_CT}"
      ${threshold_args}
      --output-prefix "${raymarch_parity_output}/ParityMatrix-${scene}")
  set_tests_properties(ParityMatrix.${scene} PROPERTIES
    LABELS "render;parity;matrix"
    TIMEOUT 60
    SKIP_RETURN_CODE 77)
  if (scene MATCHES "^(trunk|cranium)-")
    set_property(TEST ParityMatrix.${scene} APPEND PROPERTY LABELS realdata)
  endif ()
endforeach ()
