set(KERNEL_SOURCES mps_common.h kernels/fp64.cl kernels/grid.cl kernels/cells.cl kernels/scan.cl kernels/mps.cl
  kernels/ppe.cl kernels/linalg.cl kernels/check.cl kernels/gather.cl)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/KernelSources.cpp)
string(REPLACE ";" "|" kernel_list "${KERNEL_SOURCES}")
list(TRANSFORM KERNEL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE kernel_paths)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} -DBASE=${CMAKE_CURRENT_SOURCE_DIR}
          -DSOURCES=${kernel_list} -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedKernels.cmake
  DEPENDS ${kernel_paths} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedKernels.cmake
  COMMENT "Embedding OpenCL kernel sources" VERBATIM)

add_library(mps_opencl OpenClDevices.cpp DeviceProgram.cpp DeviceScan.cpp KernelOptions.cpp KernelProfile.cpp
  OpenClBackend.cpp
  DeviceStages.cpp ${embedded})
target_include_directories(mps_opencl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mps_opencl PUBLIC mps PRIVATE OpenCL::OpenCL)
target_compile_definitions(mps_opencl PUBLIC MPS_WITH_OPENCL)
