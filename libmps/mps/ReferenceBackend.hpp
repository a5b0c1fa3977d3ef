#pragma once
// The plain serial CPU path, in double precision: the reference every OpenCL
// kernel is tested against.

#include <array>

#include "mps/Backend.hpp"

namespace mps {

class ReferenceBackend : public Backend {
public:
    explicit ReferenceBackend(const StepConstants& constants) : constants_(constants) {}

    std::string description() const override { return "cpu reference, double"; }
    void setState(const Particles& particles) override { state_ = particles; }
    void getState(Particles& particles) override;
    StepReport advance(double dt, const std::vector<MotionState>& motions) override;
    void keepGoodState() override;
    void restoreGoodState() override;
    std::vector<std::vector<ParticleSample>> gather(const SampleQuery& query) override {
        return gatherFrom(state_, query);
    }

private:
    std::array<std::vector<double>*, 7> changingArrays();  // x y z u v w p: what a step changes

    StepConstants constants_;
    Particles state_;
    std::array<std::vector<double>, 7> good_;
};

}  // namespace mps
