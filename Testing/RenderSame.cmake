# cmake -DPROGRAM=... -DINPUT=volume -DOUT=folder -DFLAG=--skip-empty-space -P RenderSame.cmake
# Renders INPUT with raymarch-render twice, without and with FLAG, and fails unless both
# succeed and write byte-identical PNGs. Prints "SKIP:" (the test's skip expression) when
# INPUT is not there (it comes from ./setup.sh).
if (NOT EXISTS "${INPUT}")
  message("SKIP: ${INPUT} is not there (./setup.sh converts it)")
  return()
endif ()
file(MAKE_DIRECTORY "${OUT}")
foreach (run IN ITEMS plain flagged)
  set(extra "")
  if (run STREQUAL "flagged")
    set(extra "${FLAG}")
  endif ()
  execute_process(COMMAND "${PROGRAM}" --input "${INPUT}" --output "${OUT}/${run}.png"
      --size 128 ${extra}
    RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${run}: exit ${exit_code}\n${out}${err}")
  if (NOT exit_code EQUAL 0)
    message(FATAL_ERROR "raymarch-render ${extra} failed with status ${exit_code}")
  endif ()
  file(SHA256 "${OUT}/${run}.png" hash_${run})
endforeach ()
if (NOT hash_plain STREQUAL hash_flagged)
  message(FATAL_ERROR "${FLAG} changed the image (${OUT}/plain.png vs ${OUT}/flagged.png)")
endif ()
message(STATUS "${FLAG}: the same image")
