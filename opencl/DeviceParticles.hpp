#pragma once
// The particle state on the device: structure-of-arrays buffers in the
// sorted order of the last neighbour search, a second set that stages write
// into (swapped in after), and a third that keeps the last good state. The
// host copy is taken only at write times (download), by host index.

#include <utility>
#include <vector>

#include "DeviceCellList.hpp"
#include "DeviceProgram.hpp"
#include "particles/Particles.hpp"

namespace mps {

// Per-particle arrays. INDEX is the particle's index in the host's Particles
// (its generation id until a lost particle is taken out): it keeps the order
// within a cell and says where a download puts each value.
enum RealArray { X, Y, Z, U, V, W, P, N_STAR, HOME_X, HOME_Y, HOME_Z, REAL_ARRAYS };
enum IntArray { TYPE, INDEX, MOTION, SURFACE, INT_ARRAYS };

template <class Real>
class DeviceParticles {
  public:
    // Uploads `s`; `motion`: the case moves walls, so the home positions and motion indices are kept sorted
    // too.
    DeviceParticles(DeviceProgram& program, const Particles& s, bool motion)
        : count(s.size()), typeByIndex(s.type), program_(program), motion_(motion) {
        const std::vector<double>* reals[REAL_ARRAYS] = {&s.x, &s.y,    &s.z,     &s.u,     &s.v,    &s.w,
                                                         &s.p, nullptr, &s.homeX, &s.homeY, &s.homeZ};
        for (int a = 0; a < REAL_ARRAYS; ++a) {
            real[a] = program.buffer<Real>(count);
            next[a] = program.buffer<Real>(count);
            good_[a] = program.buffer<Real>(count);
            if (reals[a]) program.write(real[a], std::vector<Real>(reals[a]->begin(), reals[a]->end()));
        }
        const std::vector<std::int32_t> zeros(count, 0);
        std::vector<std::int32_t> index(count);
        for (std::size_t i = 0; i < count; ++i) index[i] = static_cast<std::int32_t>(i);
        const std::vector<std::int32_t>* ints[INT_ARRAYS] = {&s.type, &index, &s.motion, &zeros};
        for (int a = 0; a < INT_ARRAYS; ++a) {
            integer[a] = program.buffer<cl_int>(count);
            nextInt_[a] = program.buffer<cl_int>(count);
            goodInt_[a] = program.buffer<cl_int>(count);
            program.write(integer[a], std::vector<cl_int>(ints[a]->begin(), ints[a]->end()));
        }
    }

    // Position, velocity, pressure, n (as n* / n0) and surface, by host index.
    void download(Particles& s, double n0) {
        const std::vector<cl_int> index = program_.read<cl_int>(integer[INDEX], count);
        std::vector<double>* fields[] = {&s.x, &s.y, &s.z, &s.u, &s.v, &s.w, &s.p, &s.n};
        for (int a = X; a <= N_STAR; ++a) {
            const std::vector<Real> values = program_.read<Real>(real[a], count);
            fields[a]->assign(count, 0.0);
            for (std::size_t i = 0; i < count; ++i)
                (*fields[a])[index[i]] = a == N_STAR ? values[i] / n0 : values[i];
        }
        const std::vector<cl_int> surface = program_.read<cl_int>(integer[SURFACE], count);
        s.surface.assign(count, 0);
        for (std::size_t i = 0; i < count; ++i) s.surface[index[i]] = surface[i];
    }

    // Sorts by cell at the current positions and reorders the arrays in one launch (cells.cl's gatherParticles).
    void sortByCell(DeviceCellList<Real>& cells) {
        cells.sort(real[X], real[Y], real[Z], integer[INDEX]);
        gather(cells.order, count);
    }

    // The particles taken out that are not the first `kept` of `order` (lost.cl's keptOrder): those are the
    // state now, in that order; `types` is the host's types by host index after it (their INDEX renumbered so,
    // DeviceLostParticles). The buffers keep their size.
    void keepOnly(const cl::Buffer& order, std::size_t kept, std::vector<std::int32_t> types) {
        gather(order, kept);
        count = kept;
        typeByIndex = std::move(types);
    }

    // Takes the positions and velocities a stage wrote to `next`.
    void takeNextMotion() {
        for (int a = X; a <= W; ++a) std::swap(real[a], next[a]);
    }

    void keep() { copy(real, integer, good_, goodInt_); }
    void restore() { copy(good_, goodInt_, real, integer); }

    std::size_t count;                     // fewer than the buffers hold once particles are taken out (keepOnly)
    std::vector<std::int32_t> typeByIndex;  // by host index, fixed until a particle is taken out
    cl::Buffer real[REAL_ARRAYS], next[REAL_ARRAYS], integer[INT_ARRAYS];

  private:
    // The first `kept` places take the particles order[0..kept) (all the arrays but N_STAR and SURFACE, which
    // a step makes after its last sort and reads only after).
    void gather(const cl::Buffer& order, std::size_t kept) {
        const cl_int n = static_cast<cl_int>(kept);
        if (motion_)
            program_.run("gatherParticles", kept, n, order, real[X], real[Y], real[Z], real[U], real[V],
                         real[W], real[P], integer[TYPE], integer[INDEX], real[HOME_X], real[HOME_Y],
                         real[HOME_Z], integer[MOTION], next[X], next[Y], next[Z], next[U], next[V], next[W],
                         next[P], nextInt_[TYPE], nextInt_[INDEX], next[HOME_X], next[HOME_Y], next[HOME_Z],
                         nextInt_[MOTION]);
        else
            program_.run("gatherParticles", kept, n, order, real[X], real[Y], real[Z], real[U], real[V],
                         real[W], real[P], integer[TYPE], integer[INDEX], next[X], next[Y], next[Z], next[U],
                         next[V], next[W], next[P], nextInt_[TYPE], nextInt_[INDEX]);
        for (int a = 0; a < REAL_ARRAYS; ++a)
            if (a != N_STAR && (a < HOME_X || motion_)) std::swap(real[a], next[a]);
        for (int a = 0; a < INT_ARRAYS; ++a)
            if (a != SURFACE && (a != MOTION || motion_)) std::swap(integer[a], nextInt_[a]);
    }

    void copy(cl::Buffer (&fromReal)[REAL_ARRAYS], cl::Buffer (&fromInt)[INT_ARRAYS],
              cl::Buffer (&toReal)[REAL_ARRAYS], cl::Buffer (&toInt)[INT_ARRAYS]) {
        if (count == 0) return;
        for (int a = 0; a < REAL_ARRAYS; ++a)
            program_.queue.enqueueCopyBuffer(fromReal[a], toReal[a], 0, 0, count * sizeof(Real));
        for (int a = 0; a < INT_ARRAYS; ++a)
            program_.queue.enqueueCopyBuffer(fromInt[a], toInt[a], 0, 0, count * sizeof(cl_int));
    }

    DeviceProgram& program_;
    bool motion_;
    cl::Buffer good_[REAL_ARRAYS], nextInt_[INT_ARRAYS], goodInt_[INT_ARRAYS];
};

}  // namespace mps
