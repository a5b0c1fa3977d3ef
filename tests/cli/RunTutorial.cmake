# Copies a tutorial to WORK, runs SOLVER on it to END (default 0.002 s) and checks
# that the time series was written.
file(REMOVE_RECURSE "${WORK}")
file(COPY "${SOURCE}/" DESTINATION "${WORK}")
if(NOT END)
  set(END 0.002)
endif()
execute_process(COMMAND "${SOLVER}" -case "${WORK}" -endTime ${END}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "mpsSolver failed (${status}):\n${out}\n${err}")
endif()
get_filename_component(name "${WORK}" NAME)
if(NOT EXISTS "${WORK}/VTK/${name}.pvd")
  message(FATAL_ERROR "no VTK/${name}.pvd written:\n${out}")
endif()
if(NOT out MATCHES "End\n")
  message(FATAL_ERROR "the log does not end with End:\n${out}")
endif()
