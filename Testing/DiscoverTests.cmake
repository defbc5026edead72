# raymarch_discover_tests(<target> <labels> [<gtest_discover_tests arguments>...]): one ctest
# per GoogleTest case of <target>, as gtest_discover_tests makes them, each with every label
# of the list <labels> (e.g. "render;lab"). The one way the project labels its GoogleTests:
# gtest_discover_tests cannot take a list in PROPERTIES (it writes each element as its own
# argument, so LABELS "render;lab" becomes LABELS render plus a property named "lab"; CMake
# issue 17812), hence the labels are set by a ctest include file, read after the discovered
# tests, over the TEST_LIST that gtest_discover_tests fills. NO_PRETTY_VALUES: a
# parameterised case is named by its name generator alone (without it, a generated name
# gets " # GetParam() = <the parameter's raw bytes>" appended). Included from
# Testing/CMakeLists.txt (after include(GoogleTest)).
function (raymarch_discover_tests target labels)
  if (NOT labels)
    message(FATAL_ERROR "raymarch_discover_tests(${target}): no labels")
  endif ()
  gtest_discover_tests(${target} NO_PRETTY_VALUES TEST_LIST ${target}_TESTS ${ARGN})
  set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${target}Labels.cmake")
  file(WRITE "${labels_file}"
    "foreach (test IN LISTS ${target}_TESTS)\n"
    "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${labels}\")\n"
    "endforeach ()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
endfunction ()
