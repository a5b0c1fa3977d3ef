#pragma once
// Fluid particles that left the domain, found and taken out on the device
// (lost.cl): find() reads back the count and the leaving particles' rows,
// takeOut() gathers the kept ones into the first places of the same buffers
// and renumbers their host indices as the host's Particles::remove renumbers
// its own. A step that loses a particle so costs a few passes over the
// particles, not a state downloaded and set again (0.30 s an event at a
// million particles; RESULTS.md, "taking a lost particle out").

#include <algorithm>
#include <cstdint>
#include <vector>

#include "DeviceParticles.hpp"
#include "DeviceProgram.hpp"
#include "DeviceScan.hpp"
#include "mps/Backend.hpp"
#include "mps/StepConstants.hpp"

namespace mps {

template <class Real>
class DeviceLostParticles {
  public:
    explicit DeviceLostParticles(DeviceProgram& program) : program_(program) {}

    // The fluid particles of `s` outside the domain (in the device's precision, as its step check), by host
    // index.
    std::vector<LeavingParticle> find(const DeviceParticles<Real>& s, const StepConstants& k) {
        const std::size_t n = s.count;
        reserve(n);
        const auto real = [](double v) { return static_cast<Real>(v); };
        program_.run("markLeaving", n + 1, static_cast<cl_int>(n), s.real[X], s.real[Y], s.real[Z], s.real[U],
                     s.real[V], s.real[W], s.integer[TYPE], real(k.domainMin[0]), real(k.domainMin[1]),
                     real(k.domainMin[2]), real(k.domainMax[0]), real(k.domainMax[1]), real(k.domainMax[2]),
                     leaving_);
        scan_.exclusive(program_, leaving_, before_, n + 1);
        leavingCount_ = static_cast<std::size_t>(read(before_, n));
        std::vector<LeavingParticle> rows;
        if (leavingCount_ == 0) return rows;
        if (rowCapacity_ < leavingCount_) {
            rowCapacity_ = leavingCount_;
            rowIndex_ = program_.buffer<cl_int>(rowCapacity_);
            rows_ = program_.buffer<Real>(6 * rowCapacity_);
        }
        program_.run("gatherLeaving", n, static_cast<cl_int>(n), leaving_, before_, s.integer[INDEX], s.real[X],
                     s.real[Y], s.real[Z], s.real[U], s.real[V], s.real[W], rowIndex_, rows_);
        const std::vector<cl_int> index = program_.read<cl_int>(rowIndex_, leavingCount_);
        const std::vector<Real> values = program_.read<Real>(rows_, 6 * leavingCount_);
        for (std::size_t r = 0; r < leavingCount_; ++r) {
            const Real* v = &values[6 * r];
            rows.push_back({static_cast<std::size_t>(index[r]), v[0], v[1], v[2], v[3], v[4], v[5]});
        }
        std::sort(rows.begin(), rows.end(),
                  [](const LeavingParticle& a, const LeavingParticle& b) { return a.index < b.index; });
        return rows;
    }

    // A state set again (setState): what find() marked was of the state before.
    void forget() { leavingCount_ = 0; }

    // Takes those that find() found out of `s`; `types` is the host's types by host index without them.
    void takeOut(DeviceParticles<Real>& s, std::vector<std::int32_t> types) {
        if (leavingCount_ == 0) return;
        const std::size_t n = s.count, kept = n - leavingCount_;
        const cl_int count = static_cast<cl_int>(n);
        program_.run("keptOrder", n, count, leaving_, before_, order_);
        program_.run("leavingByIndex", n + 1, count, leaving_, s.integer[INDEX], byIndex_);
        scan_.exclusive(program_, byIndex_, removedBefore_, n + 1);
        s.keepOnly(order_, kept, std::move(types));
        program_.run("renumberIndex", kept, static_cast<cl_int>(kept), removedBefore_, s.integer[INDEX]);
        leavingCount_ = 0;
    }

  private:
    // Buffers for `n` particles; once made they serve every smaller count (particles are only taken out).
    void reserve(std::size_t n) {
        if (capacity_ >= n && leaving_.get() != nullptr) return;
        capacity_ = n;
        for (cl::Buffer* b : {&leaving_, &before_, &byIndex_, &removedBefore_})
            *b = program_.buffer<cl_int>(n + 1);
        order_ = program_.buffer<cl_int>(n);
    }
    cl_int read(const cl::Buffer& b, std::size_t at) {
        cl_int value = 0;
        program_.queue.enqueueReadBuffer(b, CL_TRUE, at * sizeof(cl_int), sizeof(cl_int), &value);
        return value;
    }

    DeviceProgram& program_;
    DeviceScan scan_;
    std::size_t capacity_ = 0, rowCapacity_ = 0, leavingCount_ = 0;
    cl::Buffer leaving_, before_, byIndex_, removedBefore_, order_, rowIndex_, rows_;
};

}  // namespace mps
