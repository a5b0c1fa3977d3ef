# The OpenCL programs are embedded in the library as text and compiled at run
# time: the formulas of libmps (shared with the cpu reference) and the
# programs of programs/, by the names ProgramOptions.cpp lists them in.
file(GLOB FORMULAS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/libmps/formulas ${PROJECT_SOURCE_DIR}/libmps/formulas/*.h)
file(GLOB PROGRAMS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/programs ${CMAKE_CURRENT_SOURCE_DIR}/programs/*)
set(embedded_files "")
set(embedded_paths "")
foreach(f IN LISTS FORMULAS)
  list(APPEND embedded_files "formulas/${f}>${PROJECT_SOURCE_DIR}/libmps/formulas/${f}")
  list(APPEND embedded_paths ${PROJECT_SOURCE_DIR}/libmps/formulas/${f})
endforeach()
foreach(f IN LISTS PROGRAMS)
  list(APPEND embedded_files "programs/${f}>${CMAKE_CURRENT_SOURCE_DIR}/programs/${f}")
  list(APPEND embedded_paths ${CMAKE_CURRENT_SOURCE_DIR}/programs/${f})
endforeach()
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/ProgramSources.cpp)
string(REPLACE ";" "|" embedded_list "${embedded_files}")
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} -DFILES=${embedded_list} -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedPrograms.cmake
  DEPENDS ${embedded_paths} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedPrograms.cmake
  COMMENT "Embedding the OpenCL programs and the formulas" VERBATIM)

add_library(mps_opencl OpenClDevices.cpp DeviceProgram.cpp DeviceScan.cpp ProgramOptions.cpp LaunchProfile.cpp
  OpenClBackend.cpp TestEntries.cpp ${embedded})
target_include_directories(mps_opencl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mps_opencl PUBLIC mps PRIVATE OpenCL::OpenCL)
target_compile_definitions(mps_opencl PUBLIC MPS_WITH_OPENCL)
