# The example programs: raymarch-render (and, as they arrive, the compare tool and the viewer).
# All of them share raymarch_examples_common (volume reader, transfer-function and camera
# presets). Programs land in ${CMAKE_BINARY_DIR}/bin.
add_subdirectory(Common)

# Each program lives in its own folder; a folder is built once it has its CMakeLists.txt.
foreach (program_dir IN ITEMS Render Compare Viewer Benchmark)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${program_dir}/CMakeLists.txt")
    add_subdirectory(${program_dir})
  endif ()
endforeach ()
