# raymarch-benchmark from the outside: --help, usage errors (status 2), a results.csv it
# cannot read (status 1), a tiny run end to end (phantom 24^3, 48^2, one step, one frame:
# a second, under a display) that must exit 0 and print its tables, among them
# pre-integration against its exact integral, and a replot of the results.csv it wrote.
# Timings are not tested here (they live in the benchmark's own output). Included from
# Testing/CMakeLists.txt.
if (NOT TARGET raymarch-benchmark)
  return() # RAYMARCH_BUILD_EXAMPLES=OFF
endif ()
set(raymarch_benchmark_out "${CMAKE_CURRENT_BINARY_DIR}/Temporary/benchmark-command")
raymarch_add_exit_tests(BenchmarkCommand raymarch-benchmark benchmark-command 60
    "help|0|--help|Usage: raymarch-benchmark"
    "unknown-option|2|--bogus|unknown option '--bogus'"
    "bad-number|2|--steps,abc|--steps: not a number: 'abc'"
    "missing-results|1|--replot,no-such-results.csv,--output,${raymarch_benchmark_out}/none|cannot read no-such-results.csv"
    "tiny-run|0|--scenes,phantom,--phantom,24,--image,48,--steps,4,--frames,1,--output,${raymarch_benchmark_out}/tiny|Pre-integration against its exact integral.*results: ")
set_tests_properties(BenchmarkCommand.tiny-run PROPERTIES FIXTURES_SETUP benchmark_tiny_run)

# The plots need VTK's chart modules (as in Examples/Benchmark/CMakeLists.txt).
if (TARGET VTK::ChartsCore AND TARGET VTK::ViewsContext2D AND TARGET VTK::RenderingContext2D
    AND TARGET VTK::RenderingContextOpenGL2)
  set(raymarch_replot_expected "plot [^\n]*pre-integration-phantom.png")
else ()
  set(raymarch_replot_expected "no plots: built without VTK's chart modules")
endif ()
add_test(NAME BenchmarkCommand.replot
  COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:raymarch-benchmark>"
    "-DARGS=--replot$<SEMICOLON>${raymarch_benchmark_out}/tiny/results.csv$<SEMICOLON>--output$<SEMICOLON>${raymarch_benchmark_out}/replot"
    -DEXPECTED_EXIT=0 "-DEXPECTED_OUTPUT=${raymarch_replot_expected}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake")
set_tests_properties(BenchmarkCommand.replot PROPERTIES
  LABELS "benchmark-command" TIMEOUT 60 FIXTURES_REQUIRED benchmark_tiny_run)
