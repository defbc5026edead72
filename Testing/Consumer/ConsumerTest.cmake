# The Consumer.* tests: `cmake --install` this build into a fresh prefix, configure and build
# the small outside project Testing/Consumer against that install tree only
# (find_package(VTK), find_package(RayMarch), RayMarch::Mapper, vtk_module_autoinit), and
# run it: it renders one frame with the installed vtkRayMarchVolumeMapper and checks it.
# Chained with ctest fixtures, so `ctest -R Consumer.render` runs the whole chain.
# Included from Testing/CMakeLists.txt (inside if (BUILD_TESTING)); the project must have
# been built before ctest runs (the install step copies the build, it does not build).

set(raymarch_consumer_source "${CMAKE_CURRENT_LIST_DIR}")
set(raymarch_consumer_prefix "${CMAKE_CURRENT_BINARY_DIR}/consumer-install")
set(raymarch_consumer_build "${CMAKE_CURRENT_BINARY_DIR}/consumer-build")

# (a) Install the project's build tree (fresh prefix each run) and check the package files.
add_test(NAME Consumer.install
  COMMAND "${CMAKE_COMMAND}"
    "-DRAYMARCH_BUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DRAYMARCH_PREFIX=${raymarch_consumer_prefix}"
    "-DRAYMARCH_LIBRARY=$<TARGET_FILE:RayMarch::Mapper>"
    "-DRAYMARCH_LIBRARY_NAME=$<TARGET_FILE_NAME:RayMarch::Mapper>"
    "-DRAYMARCH_REFERENCE_LIBRARY_NAME=$<TARGET_FILE_NAME:RayMarch::Reference>"
    "-DRAYMARCH_LIBDIR=${CMAKE_INSTALL_LIBDIR}"
    "-DRAYMARCH_INCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}"
    "-DRAYMARCH_CONFIG=$<CONFIG>"
    -P "${raymarch_consumer_source}/InstallForConsumer.cmake")
set_tests_properties(Consumer.install PROPERTIES
  FIXTURES_SETUP consumer
  TIMEOUT 120)

# (b) Configure the outside project against the install tree (an existing build folder is
# re-configured). Same generator and compilers as this project; VTK from the same VTK_DIR.
add_test(NAME Consumer.configure
  COMMAND "${CMAKE_COMMAND}"
    -S "${raymarch_consumer_source}"
    -B "${raymarch_consumer_build}"
    -G "${CMAKE_GENERATOR}"
    "-DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
    "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCMAKE_PREFIX_PATH=${raymarch_consumer_prefix}"
    "-DVTK_DIR=${VTK_DIR}"
    -DCMAKE_BUILD_TYPE=Release
    "-DRAYMARCH_CONSUMER_EXPECTED_PREFIX=${raymarch_consumer_prefix}")
set_tests_properties(Consumer.configure PROPERTIES
  FIXTURES_REQUIRED consumer
  FIXTURES_SETUP consumer-configured
  TIMEOUT 120)

# (c) Build it.
add_test(NAME Consumer.build
  COMMAND "${CMAKE_COMMAND}" --build "${raymarch_consumer_build}" --config Release)
set_tests_properties(Consumer.build PROPERTIES
  FIXTURES_REQUIRED "consumer;consumer-configured"
  FIXTURES_SETUP consumer-built
  TIMEOUT 300)

# (d) Run it: one off-screen frame (needs a display: ctest runs under xvfb-run -a).
add_test(NAME Consumer.render
  COMMAND "${raymarch_consumer_build}/bin/raymarch-consumer")
set_tests_properties(Consumer.render PROPERTIES
  FIXTURES_REQUIRED "consumer;consumer-configured;consumer-built"
  TIMEOUT 120)

set_tests_properties(Consumer.install Consumer.configure Consumer.build Consumer.render
  PROPERTIES LABELS "install;render")
