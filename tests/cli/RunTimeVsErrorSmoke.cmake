# The run-time-against-error driver on its smallest grid: two points of a few
# hundred steps of hydrostaticTank2D on the cpu reference, made afresh. It
# must write the CSV and a plot per error metric, and every error must be a
# number within the case's smokeBounds (cases.py), so a broken metric fails.
# With -DOPENCL=ON also sloshing3DCoarse's smoke grid on PoCL: single and
# double, 20 steps, each compared with its double reference run.
#   cmake -DDRIVER=... -DSOLVER=... -DMETRICS=... -DOUT=... [-DOPENCL=ON] -P RunTimeVsErrorSmoke.cmake

# A case's smoke grid on `device`: the driver's bounds check, then each of the files, and the CSV's header
# and 2 runs.
function(smoke_case case device)
  execute_process(COMMAND ${DRIVER} ${case} --grid smoke --devices ${device} --solver ${SOLVER}
                          --metrics ${METRICS} --out ${OUT} --work ${OUT}/work --check-bounds
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "runTimeVsError ${case} failed (${status})")
  endif()
  foreach(file ${case}.csv ${ARGN})
    if(NOT EXISTS ${OUT}/${file})
      message(FATAL_ERROR "runTimeVsError wrote no ${file}")
    endif()
  endforeach()
  file(STRINGS ${OUT}/${case}.csv rows)
  list(LENGTH rows count)
  if(NOT count EQUAL 3)
    message(FATAL_ERROR "${case}.csv has ${count} lines, not a header and 2 runs")
  endif()
endfunction()

file(REMOVE_RECURSE ${OUT})
smoke_case(hydrostaticTank2D cpu hydrostaticTank2D-pressureError.png hydrostaticTank2D-pressureNoise.png
           hydrostaticTank2D-spuriousSpeedRatio.png)
if(OPENCL)
  smoke_case(sloshing3DCoarse pocl sloshing3DCoarse-pressureHistoryRMS.png sloshing3DCoarse-pressurePeakError.png)
endif()
