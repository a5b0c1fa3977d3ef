find_package(GTest REQUIRED)
include(GoogleTest)

add_library(mps_test_support support/TestCase.cpp support/Lattice.cpp)
target_include_directories(mps_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(mps_test_support PUBLIC mps GTest::gtest)
target_compile_definitions(mps_test_support PUBLIC
  MPS_SOLVER_PATH="$<TARGET_FILE:mpsSolver>"
  MPS_TUTORIALS_DIR="${PROJECT_SOURCE_DIR}/tutorials"
  MPS_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/validation/data")

# One test binary per label; each test case is its own CTest test.
function(mps_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE mps_test_support mps_solver_app GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

mps_test(unit_tests unit
  unit/DictionaryTest.cpp
  unit/CaseTest.cpp
  unit/ParticleGeneratorTest.cpp
  unit/TimeControlTest.cpp
  unit/StepVerdictTest.cpp
  unit/TimeWindowMeanTest.cpp
  unit/LatticeReferenceTest.cpp
  unit/NeighbourSearchTest.cpp
  unit/MpsOperatorsTest.cpp
  unit/ShiftingTest.cpp
  unit/WallGuardTest.cpp
  unit/PressureSourceTest.cpp
  unit/PressureEquationTest.cpp
  unit/MultigridTest.cpp
  unit/SurfacePressureTest.cpp
  unit/ConservationTest.cpp
  unit/ArgumentsTest.cpp
  unit/ChoiceTableTest.cpp
  unit/ParticlesTest.cpp)

mps_test(io_tests io
  io/VtuTest.cpp
  io/FunctionObjectsTest.cpp
  io/RunOutputTest.cpp
  io/SolverCommandTest.cpp
  io/KillTest.cpp)
add_dependencies(io_tests mpsSolver)
if(MPS_WITH_VTK)
  target_link_libraries(io_tests PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
endif()

if(MPS_WITH_OPENCL)
  mps_test(opencl_tests opencl opencl/OpenClBackendTest.cpp opencl/DeviceStageTest.cpp)
  target_link_libraries(opencl_tests PRIVATE mps_opencl)
endif()

# A bounded fuzz run of the case readers with a fixed seed (bin/fuzzCaseReaders:
# a clang build of its own, with libFuzzer, ASan and UBSan), where clang is.
find_program(MPS_CLANGXX clang++)
if(MPS_CLANGXX)
  add_test(NAME fuzz.caseReaders COMMAND ${PROJECT_SOURCE_DIR}/bin/fuzzCaseReaders 50000 1)
  set_tests_properties(fuzz.caseReaders PROPERTIES LABELS fuzz TIMEOUT 1200)
endif()

# The layers of the source tree: no include from a lower layer to a higher
# one (cli/IncludeLayers.cmake), and the check finds one in a fixture.
add_test(NAME layers.includesRunDownward
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/IncludeLayers.cmake)
add_test(NAME layers.anUpwardIncludeIsFound
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/cli/layerViolation
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/IncludeLayers.cmake)
set_tests_properties(layers.includesRunDownward layers.anUpwardIncludeIsFound PROPERTIES LABELS unit)
set_tests_properties(layers.anUpwardIncludeIsFound PROPERTIES
                     PASS_REGULAR_EXPRESSION "libmps/io/Writer.hpp includes libmps/mps/Model.hpp: a higher layer")

# Every tutorial, briefly, on the default device (OpenFOAM-style Alltest).
set(damBreak3D_END 0.0002)  # 583k particles: two steps
set(sloshing3D_END 0.0003)  # 764k particles: two steps
set(freeSloshing3D_END 0.0002)  # 764k particles: two steps
foreach(tutorial damBreak2D hydrostaticTank2D damBreak3D sloshing3D freeSloshing3D)
  add_test(NAME tutorial.${tutorial}
           COMMAND ${CMAKE_COMMAND} -DSOLVER=$<TARGET_FILE:mpsSolver> -DEND=${${tutorial}_END}
                   -DSOURCE=${PROJECT_SOURCE_DIR}/tutorials/${tutorial}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tutorials/${tutorial}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RunTutorial.cmake)
  set_tests_properties(tutorial.${tutorial} PROPERTIES LABELS tutorial FIXTURES_SETUP ${tutorial}_output)
endforeach()

# ParaView itself opens the result. Debian's paraview conflicts with
# libvtk9-dev, so this runs only where pvbatch happens to be installed.
find_program(PVBATCH pvbatch)
find_program(XVFB_RUN xvfb-run)
find_path(PARAVIEW_PYTHON paraview/simple.py PATHS /usr/lib/python3/dist-packages)  # python3-paraview
if(PVBATCH AND XVFB_RUN AND PARAVIEW_PYTHON)
  add_test(NAME paraview.opensDamBreak2D
           COMMAND ${XVFB_RUN} -a ${PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/cli/ParaViewOpens.py
                   ${CMAKE_CURRENT_BINARY_DIR}/tutorials/damBreak2D/VTK/damBreak2D.pvd)
  set_tests_properties(paraview.opensDamBreak2D PROPERTIES LABELS io FIXTURES_REQUIRED damBreak2D_output)
endif()

# The errors of a finished run against its case's reference: one
# implementation, used by the validation tests and, through caseMetrics, by
# the run-time-against-error driver (benchmarks/runTimeVsError).
add_library(mps_metrics validation/metrics/Curves.cpp validation/metrics/CaseOutput.cpp
  validation/metrics/DamBreak2DMetrics.cpp validation/metrics/HydrostaticMetrics.cpp
  validation/metrics/SphericTest2Metrics.cpp validation/metrics/LongRunMetrics.cpp
  validation/metrics/FreeSloshingMetrics.cpp validation/metrics/SampleStatistics.cpp
  validation/metrics/CaseMetrics.cpp validation/metrics/PressureHistoryMetrics.cpp)
target_include_directories(mps_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/validation)
target_link_libraries(mps_metrics PUBLIC mps)
target_compile_definitions(mps_metrics PRIVATE MPS_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/validation/data")
add_executable(caseMetrics validation/caseMetrics.cpp)
target_link_libraries(caseMetrics PRIVATE mps_metrics)

# The run-time-against-error driver (benchmarks/runTimeVsError) on its smallest grid.
add_test(NAME driver.runTimeVsErrorSmoke
         COMMAND ${CMAKE_COMMAND} -DDRIVER=${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/runTimeVsError/runTimeVsError
                 -DSOLVER=$<TARGET_FILE:mpsSolver> -DMETRICS=$<TARGET_FILE:caseMetrics>
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/runTimeVsErrorSmoke -DOPENCL=${MPS_WITH_OPENCL}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/RunTimeVsErrorSmoke.cmake)
set_tests_properties(driver.runTimeVsErrorSmoke PROPERTIES LABELS driver)

# Whole tutorials against analytic and measured references (minutes, not seconds).
mps_test(validation_tests validation
  validation/ValidationRun.cpp
  validation/DamBreakValidationTest.cpp
  validation/HydrostaticValidationTest.cpp
  validation/LongRunMetricsTest.cpp
  validation/PressureHistoryMetricsTest.cpp
  validation/SampleStatisticsTest.cpp
  validation/MovingProbeValidationTest.cpp
  validation/FreeSloshingValidationTest.cpp
  validation/ResonantTankValidationTest.cpp)
target_link_libraries(validation_tests PRIVATE mps_metrics)
if(MPS_WITH_OPENCL)
  target_link_libraries(validation_tests PRIVATE mps_opencl)
endif()

# Benchmarks: time per particle-step, never pass/fail (./Alltest leaves them out).
foreach(backend cpu opencl)
  add_test(NAME benchmark.damBreak2D.${backend}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/particleStep.sh $<TARGET_FILE:mpsSolver>
                   ${PROJECT_SOURCE_DIR}/tutorials/damBreak2D ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/damBreak2D-${backend}
                   -backend ${backend})
  # One at a time: they compare the backends on the same machine.
  set_tests_properties(benchmark.damBreak2D.${backend} PROPERTIES LABELS benchmark RUN_SERIAL TRUE)
endforeach()
if(MPS_WITH_OPENCL)
  # The two backends in turns on the 2D column at three sizes, with the ratio per round.
  add_test(NAME benchmark.openClAgainstReference
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/openClAgainstReference.sh $<TARGET_FILE:mpsSolver>
                   ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/openClAgainstReference 3)
  set_tests_properties(benchmark.openClAgainstReference PROPERTIES LABELS benchmark RUN_SERIAL TRUE)
  add_executable(deviceBandwidth benchmarks/deviceBandwidth.cpp)
  target_link_libraries(deviceBandwidth PRIVATE mps_opencl OpenCL::OpenCL)
endif()
