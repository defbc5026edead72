# cmake -DPROGRAM=... -DINPUT=volume -DOUT=folder -DFLAG=--no-skip-empty-space
#       [-DCOMPARE=raymarch-image-compare -DMIN_DB=60] [-DEXPECT=regex] -P RenderSame.cmake
# Renders INPUT with raymarch-render twice, without and with FLAG (a list: "--opt;value"), and
# fails unless both succeed, the flagged run prints EXPECT (when given), and the two PNGs are
# byte-identical, or, with COMPARE, agree to MIN_DB (PSNR, the project's metrics). Prints
# "SKIP:" (the test's skip expression) when INPUT is not there (it comes from ./setup.sh).
if (NOT EXISTS "${INPUT}")
  message("SKIP: ${INPUT} is not there (./setup.sh converts it)")
  return()
endif ()
file(MAKE_DIRECTORY "${OUT}")
foreach (run IN ITEMS plain flagged)
  set(extra "")
  if (run STREQUAL "flagged")
    set(extra ${FLAG})
  endif ()
  execute_process(COMMAND "${PROGRAM}" --input "${INPUT}" --output "${OUT}/${run}.png"
      --size 128 ${extra}
    RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${run}: exit ${exit_code}\n${out}${err}")
  if (NOT exit_code EQUAL 0)
    message(FATAL_ERROR "raymarch-render ${extra} failed with status ${exit_code}")
  endif ()
  if (run STREQUAL "flagged" AND DEFINED EXPECT AND NOT out MATCHES "${EXPECT}")
    message(FATAL_ERROR "raymarch-render ${extra} did not print '${EXPECT}'")
  endif ()
  file(SHA256 "${OUT}/${run}.png" hash_${run})
endforeach ()
if (DEFINED COMPARE)
  execute_process(COMMAND "${COMPARE}" "${OUT}/flagged.png" "${OUT}/plain.png" "${MIN_DB}" 0.1
    RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}${err}")
  if (NOT exit_code EQUAL 0)
    message(FATAL_ERROR "${FLAG}: the image is not within ${MIN_DB} dB of the plain one")
  endif ()
elseif (NOT hash_plain STREQUAL hash_flagged)
  message(FATAL_ERROR "${FLAG} changed the image (${OUT}/plain.png vs ${OUT}/flagged.png)")
else ()
  message(STATUS "${FLAG}: the same image")
endif ()
