# raymarch-viewer's tests (Examples/Viewer): scripted sessions under Xvfb. Included from
# Testing/CMakeLists.txt; nothing is added when the viewer is not built (no Dear ImGui).
#
# Each session starts the viewer on the analytic phantom in a 640 x 480 window, sends it
# synthetic interactor events (clicks on the panel's widgets, drags in the view, keys) and
# checks the state and the images (Testing/Viewer/*.txt; the commands: ViewerScript.h).
if (NOT TARGET raymarch-viewer)
  return()
endif ()

set(raymarch_viewer_scripts "${CMAKE_CURRENT_SOURCE_DIR}/Viewer")
set(raymarch_viewer_output "${CMAKE_CURRENT_BINARY_DIR}/Temporary/viewer")
file(MAKE_DIRECTORY "${raymarch_viewer_output}")

# name, phantom size, then what the session does.
foreach (session IN ITEMS
    "panel 48"         # jitter, noise, threshold (both models), clipping, TF, step, transform
    "mappers 48"       # ours, VTK's, side by side, the difference heat map
    "planes 48"        # plane entities: drag in the view, panel fields, enable, wedge
    "camera 48"        # projection, FOV, near/far; mouse and keys: style vs panel
    "file 40"          # the file field: errors in the panel, a .vti with progress
    "x11 48"           # clicks, drags, keys through the X server and VTK's X interactor
    "beyond 48"        # skipping (same image), pre-integration, hit refinement
    "blend-crop 48"    # blend modes, cropping box, the lab's sample cap, no automatic step
    "baseline 48")     # the window against Testing/Viewer/Baselines/viewer-panel.png
  separate_arguments(session)
  list(GET session 0 name)
  list(GET session 1 phantom)
  add_test(NAME Viewer.${name}
    COMMAND raymarch-viewer --phantom ${phantom} --size 640x480
      --script "${raymarch_viewer_scripts}/${name}.txt")
  set_tests_properties(Viewer.${name} PROPERTIES
    LABELS "render;viewer" TIMEOUT 120
    ENVIRONMENT "VIEWER_OUT=${raymarch_viewer_output}")
endforeach ()

# No file and no default CT: the panel says what to do (./setup.sh), the session goes on.
# The frame-time dial (in the camera's inspector, below the presets: a taller window).
add_test(NAME Viewer.dial
  COMMAND raymarch-viewer --phantom 48 --size 640x640 --script "${raymarch_viewer_scripts}/dial.txt")
set_tests_properties(Viewer.dial PROPERTIES
  LABELS "render;viewer" TIMEOUT 120 ENVIRONMENT "VIEWER_OUT=${raymarch_viewer_output}")

add_test(NAME Viewer.default-missing
  COMMAND raymarch-viewer --size 640x480
    --script "${raymarch_viewer_scripts}/default-missing.txt")
set_tests_properties(Viewer.default-missing PROPERTIES
  LABELS "render;viewer" TIMEOUT 60
  ENVIRONMENT "RAYMARCH_VIEWER_DEFAULT_VOLUME=${raymarch_viewer_output}/no-such-ct.mhd")

# The command line: --screenshot writes a PNG; bad options are usage errors (status 2).
add_test(NAME Viewer.screenshot
  COMMAND raymarch-viewer --phantom 32 --size 400x320
    --screenshot "${raymarch_viewer_output}/screenshot.png")
set_tests_properties(Viewer.screenshot PROPERTIES
  LABELS "render;viewer" TIMEOUT 60 PASS_REGULAR_EXPRESSION "screenshot: .*screenshot.png")
add_test(NAME Viewer.help COMMAND raymarch-viewer --help)
set_tests_properties(Viewer.help PROPERTIES
  LABELS "viewer" TIMEOUT 30 PASS_REGULAR_EXPRESSION "Usage: raymarch-viewer")
foreach (usage IN ITEMS
    "phantom-size|--phantom,3|--phantom: '3' is not an integer in 8..512"
    "unknown-option|--bogus|unknown option '--bogus'"
    "two-sources|--phantom,32,a.nii|--phantom and a FILE"
    "bad-size|--size,10x10|--size: '10x10' is not WxH"
    "bad-screenshot|--screenshot,out.jpg|must end with .png")
  string(REPLACE "|" ";" usage "${usage}")
  list(GET usage 0 name)
  list(GET usage 1 arguments)
  list(GET usage 2 expected)
  string(REPLACE "," "$<SEMICOLON>" arguments "${arguments}") # one -DARGS list
  add_test(NAME Viewer.usage-${name}
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:raymarch-viewer>"
      "-DARGS=${arguments}" -DEXPECTED_EXIT=2 "-DEXPECTED_OUTPUT=${expected}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake")
  set_tests_properties(Viewer.usage-${name} PROPERTIES LABELS "viewer" TIMEOUT 30)
endforeach ()

# A NIfTI header VTK's reader would trust (datatype 9999): the viewer's own progress reader
# checks it first, as raymarch-render does (status 1 and the header's fault, no crash).
if (TEST RenderCommand.write-bad-volumes)
  add_test(NAME Viewer.bad-nifti-header
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:raymarch-viewer>"
      "-DARGS=${raymarch_render_out}/bad-volumes/nifti-datatype.nii$<SEMICOLON>--screenshot$<SEMICOLON>${raymarch_viewer_output}/bad-nifti.png"
      -DEXPECTED_EXIT=1 "-DEXPECTED_OUTPUT=NIfTI header: datatype = 9999 is not a data type"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake")
  set_tests_properties(Viewer.bad-nifti-header PROPERTIES
    LABELS "render;viewer" TIMEOUT 60 FIXTURES_REQUIRED raymarch_bad_volumes)
  # A gzipped NIfTI header claiming 30000^3 int16 voxels (no file size to check it against):
  # refused with the size asked for before VTK's reader allocates it (it was std::bad_alloc).
  add_test(NAME Viewer.huge-header
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:raymarch-viewer>"
      "-DARGS=${raymarch_render_out}/bad-volumes/nifti-huge.nii.gz$<SEMICOLON>--screenshot$<SEMICOLON>${raymarch_viewer_output}/huge-header.png"
      -DEXPECTED_EXIT=1 "-DEXPECTED_OUTPUT=the header asks for 30000 x 30000 x 30000 voxels of short \\(2 bytes, 1 component\\) = 54000000000000 bytes \\(49.1 TiB\\), more than this machine's memory"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake")
  set_tests_properties(Viewer.huge-header PROPERTIES
    LABELS "render;viewer" TIMEOUT 60 FIXTURES_REQUIRED raymarch_bad_volumes)
endif ()
