# Copies a tutorial to WORK, runs SOLVER on it for a few steps and checks
# that the time series was written.
file(REMOVE_RECURSE "${WORK}")
file(COPY "${SOURCE}/" DESTINATION "${WORK}")
execute_process(COMMAND "${SOLVER}" -case "${WORK}" -endTime 0.002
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
