# raymarch-render, the README's first command, from the outside: --help, usage errors
# (status 2), files it cannot read or render (status 1), and the options beyond VTK 9.1 on
# the cranium CT: --no-skip-empty-space writes exactly the image of the default (skipping),
# --pre-integration
# renders; and setup.sh waiting for apt's lock. Included from Testing/CMakeLists.txt after
# ParityMatrix.cmake (for RAYMARCH_CRANIUM_CT).
if (NOT TARGET raymarch-render)
  return() # RAYMARCH_BUILD_EXAMPLES=OFF
endif ()
if (NOT RAYMARCH_CRANIUM_CT)
  set(RAYMARCH_CRANIUM_CT "${PROJECT_SOURCE_DIR}/build/Data/cranium/cranium.mhd")
endif ()
add_test(NAME RenderCommand.help COMMAND raymarch-render --help)
set_tests_properties(RenderCommand.help PROPERTIES
  LABELS "render-command" TIMEOUT 30 PASS_REGULAR_EXPRESSION "Usage: raymarch-render")

set(raymarch_render_out "${CMAKE_CURRENT_BINARY_DIR}/Temporary/render-command")
raymarch_add_exit_tests(RenderCommand raymarch-render render-command 30
    "no-input|2|--output,a.png|--input is required"
    "unknown-option|2|--bogus|unknown option '--bogus'"
    "bad-size|2|--input,a.mhd,--output,a.png,--size,10x10|--size: 10 is out of range"
    "flag-with-value|2|--input,a.mhd,--output,a.png,--skip-empty-space=1|--skip-empty-space takes no value"
    "skip-with-vtk|2|--input,a.mhd,--output,a.png,--mapper,vtk,--skip-empty-space|--skip-empty-space needs --mapper raymarch"
    "no-skip-with-vtk|2|--input,a.mhd,--output,a.png,--mapper,vtk,--no-skip-empty-space|--no-skip-empty-space needs --mapper raymarch"
    "skip-both-ways|2|--input,a.mhd,--output,a.png,--skip-empty-space,--no-skip-empty-space|contradict each other"
    "pre-integration-with-vtk|2|--input,a.mhd,--output,a.png,--mapper,vtk,--pre-integration|--pre-integration needs --mapper raymarch"
    "progressive-zero|2|--input,a.mhd,--output,a.png,--progressive,0|--progressive: 0 is out of range \\(1..4096 frames\\)"
    "progressive-negative|2|--input,a.mhd,--output,a.png,--progressive,-3|--progressive: -3 is out of range"
    "progressive-not-a-number|2|--input,a.mhd,--output,a.png,--progressive,four|--progressive: 'four' is not a whole number"
    "progressive-fraction|2|--input,a.mhd,--output,a.png,--progressive,2.5|--progressive: '2.5' is not a whole number"
    "progressive-with-vtk|2|--input,a.mhd,--output,a.png,--mapper,vtk,--progressive,4|--progressive needs --mapper raymarch"
    "bricks-negative|2|--input,a.mhd,--output,a.png,--max-brick-size,-1|--max-brick-size: -1 is out of range"
    "bricks-not-a-number|2|--input,a.mhd,--output,a.png,--max-brick-size,big|--max-brick-size: 'big' is not a whole number"
    "bricks-with-vtk|2|--input,a.mhd,--output,a.png,--mapper,vtk,--max-brick-size,64|--max-brick-size needs --mapper raymarch"
    "missing-file|1|--input,no-such-volume.mhd,--output,a.png|cannot read volume 'no-such-volume.mhd'")

# Bad volumes (Testing/write-bad-volumes.py writes them, as a fixture): each gets status 1
# and a message naming the file and what is wrong, never a crash, an allocation of what a
# header claims, or a black image (a volume thinner than 2 points along an axis); good NIfTI
# files in both byte orders, NIfTI-2 and gzip, and a 2 x 2 x 2 volume render.
if (NOT Python3_EXECUTABLE)
  find_package(Python3 COMPONENTS Interpreter)
endif ()
if (Python3_EXECUTABLE)
  set(bad "${raymarch_render_out}/bad-volumes")
  add_test(NAME RenderCommand.write-bad-volumes
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/write-bad-volumes.py" "${bad}")
  set_tests_properties(RenderCommand.write-bad-volumes PROPERTIES
    LABELS "render-command" TIMEOUT 30 FIXTURES_SETUP raymarch_bad_volumes)
  set(out "--output,${raymarch_render_out}/bad.png,--size,64")
  set(bad_volume_tests
    "nifti-datatype|1|--input,${bad}/nifti-datatype.nii,${out}|nifti-datatype.nii': NIfTI header: datatype = 9999 is not a data type"
    "nifti-bitpix|1|--input,${bad}/nifti-bitpix.nii,${out}|nifti-bitpix.nii': NIfTI header: bitpix = 8 does not match datatype 4 \\(int16: bitpix 16\\)"
    "nifti-dim|1|--input,${bad}/nifti-dim.nii,${out}|nifti-dim.nii': NIfTI header: dim\\[2\\] = 0"
    "nifti-vox-offset|1|--input,${bad}/nifti-vox-offset.nii,${out}|nifti-vox-offset.nii': NIfTI header: vox_offset = 100 lies inside the header"
    "nifti-vox-offset-past-end|1|--input,${bad}/nifti-vox-offset-past-end.nii,${out}|NIfTI header: vox_offset = 1e\\+12 lies past the end of the file"
    "nifti-gzip-cut|1|--input,${bad}/nifti-gzip-cut.nii.gz,${out}|nifti-gzip-cut.nii.gz': NIfTI header: the header is cut short: .*gzip stream is damaged"
    "nifti-huge|1|--input,${bad}/nifti-huge.nii,${out}|nifti-huge.nii': NIfTI header: dim 30000 x 30000 x 30000 of int16 asks for 54000000000000 bytes \\(49.1 TiB\\) of voxels after vox_offset 352, the file holds 0 bytes"
    "meta-garbage|1|--input,${bad}/meta-garbage.mhd,${out}|meta-garbage.mhd': not a valid MetaImage file"
    "meta-missing-raw|1|--input,${bad}/meta-missing-raw.mhd,${out}|meta-missing-raw.mhd': MetaImage cannot read data"
    "meta-short|1|--input,${bad}/meta-short.mhd,${out}|meta-short.mhd' is short: 100 bytes, 512 expected"
    "nifti-huge-gzip|1|--input,${bad}/nifti-huge.nii.gz,${out}|nifti-huge.nii.gz': the header asks for 30000 x 30000 x 30000 voxels of short \\(2 bytes, 1 component\\) = 54000000000000 bytes \\(49.1 TiB\\), more than this machine's memory"
    "meta-huge|1|--input,${bad}/meta-huge.mhd,${out}|meta-huge.mhd': the header asks for 100000 x 100000 x 100000 voxels of short \\(2 bytes, 1 component\\) = 2000000000000000 bytes \\(1.8 PiB\\), more than this machine's memory"
    "single-voxel|1|--input,${bad}/single-voxel.mhd,${out}|single-voxel.mhd': the volume is 1 x 1 x 1 points: rendering needs at least 2 along each axis"
    "single-slice|1|--input,${bad}/single-slice.mhd,${out}|single-slice.mhd': the volume is 8 x 8 x 1 points"
    "nifti-big-endian|0|--input,${bad}/nifti-big-endian.nii,${out}|input: .*8x8x8.*range -256..255.*output: "
    "nifti2|0|--input,${bad}/nifti2.nii,${out}|input: .*8x8x8.*range 0..63.*output: "
    "nifti-gzip|0|--input,${bad}/nifti-gzip.nii.gz,${out}|input: .*8x8x8.*range 0..63.*output: "
    "two-cubed|0|--input,${bad}/two-cubed.mhd,${out}|output: ")
  raymarch_add_exit_tests(RenderCommand.bad-volume raymarch-render render-command 30
    ${bad_volume_tests})
  foreach (spec IN LISTS bad_volume_tests)
    string(REGEX MATCH "^[^|]+" name "${spec}")
    set_tests_properties(RenderCommand.bad-volume.${name} PROPERTIES
      FIXTURES_REQUIRED raymarch_bad_volumes)
  endforeach ()
else ()
  message(STATUS "RenderCommand: no Python 3 interpreter, the bad-volume tests are not added")
endif ()

# The README's commands: the first builds only the render, images go under build/, .ci/run
# runs exactly the test command.
add_test(NAME Readme.commands
  COMMAND "${CMAKE_COMMAND}" "-DREADME=${PROJECT_SOURCE_DIR}/README.md"
    "-DCI_RUN=${PROJECT_SOURCE_DIR}/.ci/run" -P "${CMAKE_CURRENT_SOURCE_DIR}/ReadmeCommands.cmake")
set_tests_properties(Readme.commands PROPERTIES LABELS "style" TIMEOUT 30)

# setup.sh, the README's commands' first step, while another process holds apt's lock
# (stand-ins for apt-get, dpkg-query and sudo: no package is installed, no root needed).
add_test(NAME Setup.waits-for-apt-lock
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/test-setup-apt-lock.sh" "${PROJECT_SOURCE_DIR}/setup.sh"
    "${raymarch_render_out}/setup")
set_tests_properties(Setup.waits-for-apt-lock PROPERTIES
  LABELS "setup" TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIP:")

foreach (flag IN ITEMS no-skip-empty-space)
  add_test(NAME RenderCommand.${flag}-same-image
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:raymarch-render>"
      "-DINPUT=${RAYMARCH_CRANIUM_CT}" "-DOUT=${raymarch_render_out}/${flag}"
      "-DFLAG=--${flag}" -P "${CMAKE_CURRENT_SOURCE_DIR}/RenderSame.cmake")
  set_tests_properties(RenderCommand.${flag}-same-image PROPERTIES
    LABELS "render;render-command" TIMEOUT 60 SKIP_REGULAR_EXPRESSION "SKIP:")
endforeach ()
# A volume drawn in bricks (--max-brick-size 96: the cranium's 256 x 256 x 108 in 18 bricks)
# renders as one texture does, to the issue's 60 dB (raymarch-image-compare: defined in
# ParaView/RayMarchParaView.cmake, with or without ParaView).
add_test(NAME RenderCommand.max-brick-size-close-image
  COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:raymarch-render>"
    "-DCOMPARE=$<TARGET_FILE:raymarch-image-compare>" "-DINPUT=${RAYMARCH_CRANIUM_CT}"
    "-DOUT=${raymarch_render_out}/max-brick-size" "-DFLAG=--max-brick-size;96" -DMIN_DB=60
    "-DEXPECT=bricks: 18" -P "${CMAKE_CURRENT_SOURCE_DIR}/RenderSame.cmake")
set_tests_properties(RenderCommand.max-brick-size-close-image PROPERTIES
  LABELS "render;render-command" TIMEOUT 60 SKIP_REGULAR_EXPRESSION "SKIP:")
# The default preset is the shaded bone one; the flat one is a flag away. On the trunk CT,
# which is in Data/.
set(raymarch_trunk_ct "${RAYMARCH_SHARED_DATA_DIR}/ct-trunk-totalsegmentator.nii.gz")
add_test(NAME RenderCommand.default-preset-shaded
  COMMAND raymarch-render --input "${raymarch_trunk_ct}"
    --output "${raymarch_render_out}/default-preset.png" --size 64)
set_tests_properties(RenderCommand.default-preset-shaded PROPERTIES
  LABELS "render;render-command" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "preset ct-bone-shaded \\(shade on\\).*output: "
  SKIP_REGULAR_EXPRESSION "cannot read volume")
add_test(NAME RenderCommand.preset-flat
  COMMAND raymarch-render --input "${raymarch_trunk_ct}"
    --output "${raymarch_render_out}/flat-preset.png" --size 64 --preset ct-bone-skin)
set_tests_properties(RenderCommand.preset-flat PROPERTIES
  LABELS "render;render-command" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "preset ct-bone-skin \\(shade off\\).*output: "
  SKIP_REGULAR_EXPRESSION "cannot read volume")
add_test(NAME RenderCommand.pre-integration
  COMMAND raymarch-render --input "${RAYMARCH_CRANIUM_CT}"
    --output "${raymarch_render_out}/pre-integration.png" --size 128 --pre-integration)
set_tests_properties(RenderCommand.pre-integration PROPERTIES
  LABELS "render;render-command" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "pre-integration on.*output: "
  SKIP_REGULAR_EXPRESSION "cannot read volume")
# --progressive N writes the mean of N frames (RenderProgressive.cmake), on the trunk CT.
add_test(NAME RenderCommand.progressive
  COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:raymarch-render>"
    "-DINPUT=${raymarch_trunk_ct}" "-DOUT=${raymarch_render_out}/progressive"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RenderProgressive.cmake")
set_tests_properties(RenderCommand.progressive PROPERTIES
  LABELS "render;render-command" TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIP:")
file(MAKE_DIRECTORY "${raymarch_render_out}")
