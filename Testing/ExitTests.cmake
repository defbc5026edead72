# raymarch_add_exit_tests(<prefix> <target> <label> <timeout> <spec>...): one test per spec,
# named <prefix>.<name>, that runs <target> through ExpectExit.cmake. A spec is
# "name|exit status|arguments separated by commas|regular expression the output must match".
# Used by RenderCommand.cmake and BenchmarkCommand.cmake, included from Testing/, where
# ExpectExit.cmake is.
function (raymarch_add_exit_tests prefix target label timeout)
  foreach (spec IN LISTS ARGN)
    string(REPLACE "|" ";" spec "${spec}")
    list(GET spec 0 name)
    list(GET spec 1 status)
    list(GET spec 2 arguments)
    list(GET spec 3 expected)
    string(REPLACE "," "$<SEMICOLON>" arguments "${arguments}") # one -DARGS list
    add_test(NAME ${prefix}.${name}
      COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:${target}>"
        "-DARGS=${arguments}" -DEXPECTED_EXIT=${status} "-DEXPECTED_OUTPUT=${expected}"
        -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake")
    set_tests_properties(${prefix}.${name} PROPERTIES LABELS "${label}" TIMEOUT ${timeout})
  endforeach ()
endfunction ()
