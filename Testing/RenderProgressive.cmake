# cmake -DPROGRAM=... -DINPUT=volume -DOUT=folder -P RenderProgressive.cmake
# raymarch-render --progressive: renders INPUT with one jittered frame (--jitter), with
# --progressive 1 and with --progressive 4; fails unless each succeeds and writes its PNG,
# the one-frame mean is byte for byte the jittered frame (the first rotation is 0, and the
# mean of one frame is that frame) and the four-frame mean is not (its other three frames are
# rotated). Prints "SKIP:" (the test's skip expression) when INPUT is not there.
if (NOT EXISTS "${INPUT}")
  message("SKIP: ${INPUT} is not there")
  return()
endif ()
file(MAKE_DIRECTORY "${OUT}")
foreach (run IN ITEMS jitter progressive-1 progressive-4)
  set(extra --jitter)
  if (run MATCHES "^progressive-([0-9]+)$")
    set(extra --progressive ${CMAKE_MATCH_1})
  endif ()
  file(REMOVE "${OUT}/${run}.png")
  execute_process(COMMAND "${PROGRAM}" --input "${INPUT}" --output "${OUT}/${run}.png"
      --size 96 --step 3 ${extra}
    RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${run}: exit ${exit_code}\n${out}${err}")
  if (NOT exit_code EQUAL 0)
    message(FATAL_ERROR "raymarch-render ${extra} failed with status ${exit_code}")
  endif ()
  if (NOT EXISTS "${OUT}/${run}.png")
    message(FATAL_ERROR "raymarch-render ${extra} wrote no ${OUT}/${run}.png")
  endif ()
  if (run MATCHES "^progressive-([0-9]+)$" AND
      NOT out MATCHES "progressive ${CMAKE_MATCH_1} frames.*output: ")
    message(FATAL_ERROR "raymarch-render ${extra} did not say it renders ${CMAKE_MATCH_1} frames")
  endif ()
  file(SHA256 "${OUT}/${run}.png" hash_${run})
endforeach ()
if (NOT hash_progressive-1 STREQUAL hash_jitter)
  message(FATAL_ERROR "--progressive 1 is not the jittered frame (${OUT}/progressive-1.png vs "
    "${OUT}/jitter.png)")
endif ()
if (hash_progressive-4 STREQUAL hash_jitter)
  message(FATAL_ERROR "--progressive 4 wrote the first frame alone (${OUT}/progressive-4.png)")
endif ()
message(STATUS "--progressive: 1 frame is the jittered frame, 4 frames are their mean")
