# The parity matrix: three ctests per scene file in Testing/parity, each running
# raymarch-compare (Examples/Compare) on the scene, i.e. the same scene rendered by
# vtkRayMarchVolumeMapper and by vtkGPUVolumeRayCastMapper in the same window, compared pixel
# by pixel:
# - ParityMatrix.<scene>: matched settings (both mappers at one step, no automatic sample
#   distance, no multisampling unless the scene asks for it);
# - ParityMatrix.<scene>.defaults: --defaults on, every mapper setting at its default (ours
#   VTK-compatible, its default), VTK's default multisampled window, an outline beside the
#   volume unless the scene names an actor; held to the scene's thresholds when it has them;
# - ParityMatrix.<scene>.defaults-exact: the same with --vtk-compatible off; never asserted
#   (docs/parity.md reports its figures).
#
# A scene with `expect-error = REGEX` is one ours must refuse: each of its tests passes only
# when raymarch-compare exits 1 (a runtime error) with ours' refusal matching REGEX
# (ExpectExit.cmake), not with an image.
#
# A scene file states its tolerance and why (comments) and its thresholds as `min-psnr` and
# `min-within2`; they are passed again on the command line, so that `ctest -V` shows them.
# Scenes without thresholds (diff-*.scene: a difference that is there on purpose; others:
# figures only reported for now) have tests that only check that both mappers render
# (docs/parity.md lists their figures).
# Scenes on the trunk CT (RAYMARCH_SHARED_DATA_DIR) or the cranium CT (RAYMARCH_CRANIUM_CT)
# are skipped (exit code 77) when the file is absent. Every run leaves both images, the heat
# map and the figures (JSON) under Testing/Temporary/ParityMatrix-<scene>[.defaults[-exact]]-*.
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

# One test of the matrix: raymarch-compare on <scene_file> with <ARGN>, or through
# ExpectExit.cmake when <expected_error> is set.
function (raymarch_add_parity_test test scene_file expected_error)
  string(REGEX REPLACE "^ParityMatrix\\." "ParityMatrix-" prefix "${test}")
  set(command raymarch-compare
    --scene-file "${scene_file}"
    --define "RAYMARCH_SHARED_DATA_DIR=${RAYMARCH_SHARED_DATA_DIR}"
    --define "RAYMARCH_CRANIUM_CT=${RAYMARCH_CRANIUM_CT}"
    ${ARGN}
    --output-prefix "${raymarch_parity_output}/${prefix}")
  if (expected_error)
    list(REMOVE_AT command 0)
    string(REPLACE ";" "$<SEMICOLON>" arguments "${command}") # one -DARGS list
    add_test(NAME ${test}
      COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:raymarch-compare>" "-DARGS=${arguments}"
        -DEXPECTED_EXIT=1
        "-DEXPECTED_OUTPUT=vtkRayMarchVolumeMapper refused to render the scene: .*${expected_error}"
        -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake")
  else ()
    add_test(NAME ${test} COMMAND ${command})
  endif ()
  set_tests_properties(${test} PROPERTIES
    LABELS "render;parity;matrix"
    TIMEOUT 60
    SKIP_RETURN_CODE 77)
  if (test MATCHES "^ParityMatrix\\.(trunk|cranium)-")
    set_property(TEST ${test} APPEND PROPERTY LABELS realdata)
  endif ()
endfunction ()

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
  # The refusal it expects (`expect-error = REGEX`), if any.
  file(STRINGS "${scene_file}" scene_expected REGEX "^[ \t]*expect-error[ \t]*=")
  string(REGEX REPLACE "^[ \t]*expect-error[ \t]*=[ \t]*(.*[^ \t])[ \t]*$" "\\1"
    expected_error "${scene_expected}")
  # .defaults is ours at its default, VTK-compatible, also where the matched run turns it off.
  set(compatible_args)
  file(STRINGS "${scene_file}" scene_exact REGEX "^[ \t]*vtk-compatible[ \t]*=[ \t]*off")
  if (scene_exact)
    set(compatible_args --vtk-compatible on)
  endif ()

  raymarch_add_parity_test(ParityMatrix.${scene} "${scene_file}" "${expected_error}"
    ${threshold_args})
  raymarch_add_parity_test(ParityMatrix.${scene}.defaults "${scene_file}" "${expected_error}"
    --defaults on ${compatible_args} ${threshold_args})
  raymarch_add_parity_test(ParityMatrix.${scene}.defaults-exact "${scene_file}"
    "${expected_error}" --defaults on --vtk-compatible off --min-psnr none --min-within2 none)
  set_property(TEST ParityMatrix.${scene}.defaults ParityMatrix.${scene}.defaults-exact
    APPEND PROPERTY LABELS defaults)
endforeach ()
