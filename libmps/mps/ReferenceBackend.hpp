#pragma once
// The plain serial CPU path, in double precision: the reference every OpenCL
// program is tested against. Its stages are the model files of this folder
// (ExplicitStep, Collision, SurfaceDetection, PressureSource,
// PressureEquation, PressureSolver, PressureGradient), each a loop over
// neighbours that calls the formulas of libmps/formulas; Backend.cpp puts
// them in order. Every array is kept between steps, so a settled run
// allocates nothing in its loops.

#include <array>
#include <optional>

#include "mps/Backend.hpp"
#include "mps/CellList.hpp"
#include "mps/NeighbourList.hpp"
#include "mps/PressureSolver.hpp"

namespace mps {

class ReferenceBackend : public Backend {
  public:
    explicit ReferenceBackend(const StepConstants& constants);

    std::string description() const override { return "cpu reference, double"; }
    void setState(const Particles& particles) override;
    void getState(Particles& particles) override;
    void keepGoodState() override;
    void restoreGoodState() override;
    std::vector<std::vector<ParticleSample>> gather(const SampleQuery& query) override {
        return gatherFrom(state_, query);
    }
    PressureSystem lastPressureSystem() override { return system_; }

    void findNeighbours() override;
    void predict(double dt, const std::vector<MotionState>& motions) override;
    void collide(double dt) override;
    void shift() override;
    void numberDensityAndSurface() override;
    void pressureSource(double dt) override;
    void assemblePressureEquation() override;
    PressureSolveReport solvePressure() override;
    void clampNegativePressure() override;
    void correctByPressure(double dt) override;
    void keepOutOfWalls(const std::vector<MotionState>& motions) override;
    StepReport checkParticles() override;

  protected:
    // The state itself, for a test's backend that disturbs a stage (a kick, a bad solve).
    Particles& state() { return state_; }

  private:
    std::array<std::vector<double>*, 8> changingArrays();  // x y z u v w p n: what a step changes

    Particles state_;
    std::array<std::vector<double>, 8> good_;
    std::vector<std::int32_t> goodSurface_;

    CellList cells_;
    NeighbourList neighbours_;
    std::vector<double> scratch_[3];
    std::array<std::vector<double>, 3> corrected_;  // positions before the last pressure correction
    std::vector<double> numberDensity_, source_, surfacePressure_;
    PressureSystem system_;
    CellAggregates aggregates_;  // for the multigrid preconditioner
    std::optional<PressureSolver> solver_;
};

}  // namespace mps
