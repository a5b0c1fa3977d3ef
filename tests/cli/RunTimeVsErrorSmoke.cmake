# The run-time-against-error driver on its smallest grid: two points of a few
# hundred steps of hydrostaticTank2D on the cpu reference, made afresh. It
# must write the CSV and a plot per error metric, and every error must be a
# number within the case's smokeBounds (cases.py), so a broken metric fails.
# With -DOPENCL=ON also sloshing3DCoarse's smoke grid on PoCL: single and
# double, 20 steps, each compared with its double reference run.
#   cmake -DDRIVER=... -DSOLVER=... -DMETRICS=... -DOUT=... [-DOPENCL=ON] -P RunTimeVsErrorSmoke.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${DRIVER} hydrostaticTank2D --grid smoke --devices cpu --solver ${SOLVER}
                        --metrics ${METRICS} --out ${OUT} --work ${OUT}/work --check-bounds
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "runTimeVsError failed (${status})")
endif()
foreach(file hydrostaticTank2D.csv hydrostaticTank2D-pressureError.png hydrostaticTank2D-pressureNoise.png
             hydrostaticTank2D-spuriousSpeedRatio.png)
  if(NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "runTimeVsError wrote no ${file}")
  endif()
endforeach()
file(STRINGS ${OUT}/hydrostaticTank2D.csv rows)
list(LENGTH rows count)
if(NOT count EQUAL 3)
  message(FATAL_ERROR "hydrostaticTank2D.csv has ${count} lines, not a header and 2 runs")
endif()

if(OPENCL)
  execute_process(COMMAND ${DRIVER} sloshing3DCoarse --grid smoke --devices pocl --solver ${SOLVER}
                          --metrics ${METRICS} --out ${OUT} --work ${OUT}/work --check-bounds
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "runTimeVsError sloshing3DCoarse failed (${status})")
  endif()
  file(STRINGS ${OUT}/sloshing3DCoarse.csv rows)
  list(LENGTH rows count)
  if(NOT count EQUAL 3)
    message(FATAL_ERROR "sloshing3DCoarse.csv has ${count} lines, not a header and 2 runs")
  endif()
endif()
