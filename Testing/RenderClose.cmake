# cmake -DPROGRAM=... -DCOMPARE=raymarch-image-compare -DINPUT=volume -DOUT=folder
#       -DFLAGS="--max-brick-size;96" -DMIN_DB=60 -DEXPECT=regex -P RenderClose.cmake
# Renders INPUT with raymarch-render twice, without and with FLAGS, and fails unless both
# succeed, the flagged run prints EXPECT, and the two PNGs agree to MIN_DB (PSNR, the
# project's metrics). Prints "SKIP:" (the test's skip expression) when INPUT is not there.
if (NOT EXISTS "${INPUT}")
  message("SKIP: ${INPUT} is not there (./setup.sh converts it)")
  return()
endif ()
file(MAKE_DIRECTORY "${OUT}")
foreach (run IN ITEMS plain flagged)
  set(extra "")
  if (run STREQUAL "flagged")
    set(extra ${FLAGS})
  endif ()
  execute_process(COMMAND "${PROGRAM}" --input "${INPUT}" --output "${OUT}/${run}.png"
      --size 128 ${extra}
    RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${run}: exit ${exit_code}\n${out}${err}")
  if (NOT exit_code EQUAL 0)
    message(FATAL_ERROR "raymarch-render ${extra} failed with status ${exit_code}")
  endif ()
  if (run STREQUAL "flagged" AND NOT out MATCHES "${EXPECT}")
    message(FATAL_ERROR "raymarch-render ${extra} did not print '${EXPECT}'")
  endif ()
endforeach ()
execute_process(COMMAND "${COMPARE}" "${OUT}/flagged.png" "${OUT}/plain.png" "${MIN_DB}" 0.1
  RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if (NOT exit_code EQUAL 0)
  message(FATAL_ERROR "${FLAGS}: the image is not within ${MIN_DB} dB of the plain one")
endif ()
