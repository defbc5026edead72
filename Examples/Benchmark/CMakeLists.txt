# raymarch-benchmark: speed versus accuracy. Sweeps sample distance, jitter, compositing model
# and gradient step for vtkRayMarchVolumeMapper and vtkGPUVolumeRayCastMapper in one window,
# measures every image against vtkRayMarchReferenceRenderer, writes CSV, JSON and PNG plots.
# A program, not a test: a full run takes minutes (--quick: under two).

# The plots use VTK's charts, drawn off screen; without these modules the program still runs
# and writes CSV and JSON.
find_package(VTK QUIET COMPONENTS ChartsCore ViewsContext2D RenderingContext2D
  RenderingContextOpenGL2)

# raymarch-benchmark.cxx holds main() and lists which file holds what.
add_executable(raymarch-benchmark
  raymarch-benchmark.cxx
  BenchmarkBench.cxx
  BenchmarkBench.h
  BenchmarkBricks.cxx
  BenchmarkCeiling.cxx
  BenchmarkCommon.h
  BenchmarkFeatures.cxx
  BenchmarkFixedPoint.cxx
  BenchmarkOptions.cxx
  BenchmarkPlots.cxx
  BenchmarkRecords.cxx
  BenchmarkRefinement.cxx
  BenchmarkScenes.cxx
  BenchmarkScenes.h
  BenchmarkSkipping.cxx
  BenchmarkSummary.cxx
  BenchmarkSweeps.cxx)
target_link_libraries(raymarch-benchmark
  PRIVATE
    raymarch_examples_common
    RayMarch::Mapper
    RayMarch::Reference
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::IOImage
    VTK::InteractionStyle
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2
    VTK::glew
    VTK::opengl)
set(raymarch_benchmark_modules VTK::InteractionStyle VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
if (TARGET VTK::ChartsCore AND TARGET VTK::ViewsContext2D AND TARGET VTK::RenderingContext2D
    AND TARGET VTK::RenderingContextOpenGL2)
  target_link_libraries(raymarch-benchmark PRIVATE VTK::ChartsCore VTK::ViewsContext2D
    VTK::RenderingContext2D VTK::RenderingContextOpenGL2)
  target_compile_definitions(raymarch-benchmark PRIVATE RAYMARCH_BENCHMARK_PLOTS=1)
  list(APPEND raymarch_benchmark_modules VTK::RenderingContextOpenGL2)
else ()
  message(STATUS "raymarch-benchmark: VTK's chart modules not found, no PNG plots")
endif ()
# The trunk CT beside the project's root, when present (--ct overrides it).
# The head CT of the setup's conversion (RAYMARCH_CRANIUM_CT, else where setup.sh puts it;
# --head-ct overrides it).
set(raymarch_benchmark_head_ct "${RAYMARCH_CRANIUM_CT}")
if (NOT raymarch_benchmark_head_ct)
  set(raymarch_benchmark_head_ct "${PROJECT_SOURCE_DIR}/build/Data/cranium/cranium.mhd")
endif ()
target_compile_definitions(raymarch-benchmark PRIVATE
  RAYMARCH_BENCHMARK_DEFAULT_CT="${PROJECT_SOURCE_DIR}/Data/ct-trunk-totalsegmentator.nii.gz"
  RAYMARCH_BENCHMARK_DEFAULT_HEAD_CT="${raymarch_benchmark_head_ct}")
vtk_module_autoinit(TARGETS raymarch-benchmark MODULES ${raymarch_benchmark_modules})

# raymarch-first-frame: time to the first frame of a large volume (512^3, 1 GiB) and the next
# frames' median, both mappers in one window, taking turns. A program, not a test.
add_executable(raymarch-first-frame raymarch-first-frame.cxx)
target_link_libraries(raymarch-first-frame
  PRIVATE
    raymarch_examples_common
    RayMarch::Mapper
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2
    VTK::glew
    VTK::opengl)
vtk_module_autoinit(TARGETS raymarch-first-frame MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
