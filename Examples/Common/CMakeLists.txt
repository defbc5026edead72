# raymarch_examples_common: what the example programs share.
#   raymarchVolumeIO.h  ReadVolume(path, error): .nii/.nii.gz, .mha/.mhd, .vti, .nrrd/.nhdr,
#                       .dcm or a DICOM folder -> a 1-component vtkImageData.
#   raymarchNiftiHeader.h CheckNiftiHeader(path): a NIfTI header's fields, before VTK reads it.
#   raymarchPresets.h   transfer-function presets (ct-bone-skin, grayscale-ramp) and camera
#                       presets (front, side, top, oblique, inside).
#   raymarchCommandLine.h what raymarch-render and raymarch-compare share: exit codes,
#                       UsageError/RuntimeError, value parsing, the X display check, the
#                       VTK error collector, image read-back and PNG writing.
#   raymarchJson.h      JSON strings and numbers (NaN: null, infinity: 1e999), for
#                       raymarch-compare and raymarch-benchmark.
#   raymarchStatistics.h Median, for the benchmarks' and the viewer's frame times.
add_library(raymarch_examples_common STATIC
  raymarchCommandLine.cxx
  raymarchCommandLine.h
  raymarchJson.cxx
  raymarchJson.h
  raymarchNiftiHeader.cxx
  raymarchNiftiHeader.h
  raymarchPresets.cxx
  raymarchPresets.h
  raymarchStatistics.h
  raymarchVolumeIO.cxx
  raymarchVolumeIO.h)
target_include_directories(raymarch_examples_common
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(raymarch_examples_common PUBLIC cxx_std_17)
set_target_properties(raymarch_examples_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(raymarch_examples_common
  PUBLIC
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::RenderingCore
  PRIVATE
    VTK::CommonExecutionModel
    VTK::CommonMath
    VTK::IOImage
    VTK::IOXML
    VTK::zlib)
