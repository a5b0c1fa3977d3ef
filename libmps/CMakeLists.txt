add_library(mps
  dictionary/Tokenizer.cpp
  dictionary/Dictionary.cpp
  dictionary/DictionaryParser.cpp
  case/ControlDict.cpp
  case/MpsSchemes.cpp
  case/MpsSolution.cpp
  case/ParticleDict.cpp
  case/MotionDict.cpp
  case/PhysicalProperties.cpp
  case/Case.cpp
  particles/Particles.cpp
  particles/ParticleGenerator.cpp
  mps/CellList.cpp
  mps/NeighbourList.cpp
  mps/LatticeReference.cpp
  mps/MpsModel.cpp
  mps/ExplicitStep.cpp
  mps/Collision.cpp
  mps/Shifting.cpp
  mps/WallGuard.cpp
  mps/SurfaceDetection.cpp
  mps/SurfacePressure.cpp
  mps/PressureSource.cpp
  mps/PressureEquation.cpp
  mps/PressureSolver.cpp
  mps/Multigrid.cpp
  mps/CellAggregates.cpp
  mps/PressureGradient.cpp
  mps/ParticleSampler.cpp
  mps/Backend.cpp
  mps/ReferenceBackend.cpp
  io/VtuWriterBuiltin.cpp
  io/VtuWriter.cpp
  io/PvdWriter.cpp
  io/RestartState.cpp
  io/AtomicFile.cpp
  io/PhaseTimers.cpp
  run/StepVerdict.cpp
  run/LostParticles.cpp
  run/TimeControl.cpp
  run/FunctionObjects.cpp
  run/TimeWindowMean.cpp
  run/StopSignals.cpp
  run/Simulation.cpp
)
target_include_directories(mps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mps PUBLIC Eigen3::Eigen)
if(MPS_WITH_VTK)
  target_sources(mps PRIVATE io/VtuWriterVtk.cpp)
  target_compile_definitions(mps PUBLIC MPS_WITH_VTK)
  target_link_libraries(mps PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
endif()
if(MPS_WITH_SUITESPARSE)
  target_compile_definitions(mps PUBLIC MPS_WITH_SUITESPARSE)
  target_link_libraries(mps PUBLIC SuiteSparse::SuiteSparse)
endif()
