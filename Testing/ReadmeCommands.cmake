# cmake -DREADME=README.md -DCI_RUN=.ci/run -P ReadmeCommands.cmake
# The README's commands as the guide wants them: the first one builds only what the render
# needs (--target raymarch-render); every image a command writes lies under build/ (none in
# the repository's root); .ci/run runs (its last line) exactly the README's test command, the
# first line of the sh block after "`.ci/run` runs exactly this".
file(READ "${README}" readme)
string(REGEX MATCHALL "```sh\n[^`]*```" blocks "${readme}")
list(LENGTH blocks count)
if (count EQUAL 0)
  message(FATAL_ERROR "${README} has no sh block")
endif ()
set(failures "")

list(GET blocks 0 first)
if (NOT first MATCHES "--target raymarch-render")
  string(APPEND failures "the first command does not build only --target raymarch-render\n")
endif ()

foreach (block IN LISTS blocks)
  string(REGEX MATCHALL "[^ \n]+\\.png" images "${block}")
  foreach (image IN LISTS images)
    if (NOT image MATCHES "^build/")
      string(APPEND failures "a command writes ${image}, outside build/\n")
    endif ()
  endforeach ()
endforeach ()

string(FIND "${readme}" "`.ci/run` runs exactly this" at)
if (at LESS 0)
  string(APPEND failures "the README no longer says which command .ci/run runs\n")
else ()
  string(SUBSTRING "${readme}" ${at} -1 rest)
  string(REGEX MATCH "```sh\n([^\n]+)\n" block "${rest}")
  set(readme_command "${CMAKE_MATCH_1}")
  file(STRINGS "${CI_RUN}" lines)
  list(GET lines -1 ci_command)
  message(STATUS "README: ${readme_command}\n.ci/run: ${ci_command}")
  if (NOT readme_command STREQUAL ci_command)
    string(APPEND failures ".ci/run does not run the README's test command\n")
  endif ()
endif ()

if (failures)
  message(FATAL_ERROR "${failures}")
endif ()
message(STATUS "the README's commands: first builds only raymarch-render, images under build/, .ci/run the same")
