# raymarch-render, the README's first command, from the outside: --help, usage errors
# (status 2), a file it cannot read (status 1), and the options beyond VTK 9.1 on the
# cranium CT: --skip-empty-space writes exactly the image without it, --pre-integration
# renders. Included from Testing/CMakeLists.txt after ParityMatrix.cmake (for
# RAYMARCH_CRANIUM_CT).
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
    "pre-integration-with-vtk|2|--input,a.mhd,--output,a.png,--mapper,vtk,--pre-integration|--pre-integration needs --mapper raymarch"
    "missing-file|1|--input,no-such-volume.mhd,--output,a.png|cannot read volume 'no-such-volume.mhd'")

foreach (flag IN ITEMS skip-empty-space)
  add_test(NAME RenderCommand.${flag}-same-image
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:raymarch-render>"
      "-DINPUT=${RAYMARCH_CRANIUM_CT}" "-DOUT=${raymarch_render_out}/${flag}"
      "-DFLAG=--${flag}" -P "${CMAKE_CURRENT_SOURCE_DIR}/RenderSame.cmake")
  set_tests_properties(RenderCommand.${flag}-same-image PROPERTIES
    LABELS "render;render-command" TIMEOUT 60 SKIP_REGULAR_EXPRESSION "SKIP:")
endforeach ()
add_test(NAME RenderCommand.pre-integration
  COMMAND raymarch-render --input "${RAYMARCH_CRANIUM_CT}"
    --output "${raymarch_render_out}/pre-integration.png" --size 128 --pre-integration)
set_tests_properties(RenderCommand.pre-integration PROPERTIES
  LABELS "render;render-command" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "pre-integration on.*output: "
  SKIP_REGULAR_EXPRESSION "cannot read volume")
file(MAKE_DIRECTORY "${raymarch_render_out}")
