#pragma once
// The plain serial CPU path, in double precision: the reference every OpenCL
// kernel is tested against. One step (Koshizuka & Oka's semi-implicit
// scheme, as in the seed paper's Fig. 1):
//   neighbour search -> viscosity + gravity, prediction r*, u* (walls move)
//   -> collision -> neighbour search at r* -> n* and free surface
//   -> pressure source and CSR assembly -> linear solve (negative p to 0)
//   -> pressure-gradient correction of u and r.
// Every array is kept between steps, so a settled run allocates nothing in
// its loops.

#include <array>
#include <optional>

#include "mps/Backend.hpp"
#include "mps/CellList.hpp"
#include "mps/NeighbourList.hpp"
#include "mps/PressureEquation.hpp"
#include "mps/PressureSolver.hpp"

namespace mps {

class ReferenceBackend : public Backend {
public:
    explicit ReferenceBackend(const StepConstants& constants);

    std::string description() const override { return "cpu reference, double"; }
    void setState(const Particles& particles) override;
    void getState(Particles& particles) override;
    StepReport advance(double dt, const std::vector<MotionState>& motions) override;
    void keepGoodState() override;
    void restoreGoodState() override;
    std::vector<std::vector<ParticleSample>> gather(const SampleQuery& query) override {
        return gatherFrom(state_, query);
    }
    const PhaseTimers* stepPhases() const override { return &phases_; }

    PressureSystem lastPressureSystem() override { return system_; }

private:
    void findNeighbours();
    void updateNumberDensity();
    std::array<std::vector<double>*, 8> changingArrays();  // x y z u v w p n: what a step changes

    StepConstants constants_;
    Particles state_;
    std::array<std::vector<double>, 8> good_;
    std::vector<std::int32_t> goodSurface_;

    CellList cells_;
    NeighbourList neighbours_;
    std::vector<double> scratch_[3];
    std::vector<double> numberDensity_, source_;
    PressureSystem system_;
    std::optional<PressureSolver> solver_;
    PhaseTimers phases_;
};

}  // namespace mps
