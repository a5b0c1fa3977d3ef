add_library(mps_solver_app Arguments.cpp BackendFactory.cpp)
target_include_directories(mps_solver_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mps_solver_app PUBLIC mps)
if(MPS_WITH_OPENCL)
  target_link_libraries(mps_solver_app PUBLIC mps_opencl)
endif()

add_executable(mpsSolver mpsSolver.cpp)
target_link_libraries(mpsSolver PRIVATE mps_solver_app)
