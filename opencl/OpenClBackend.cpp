// The OpenCL backend: the whole MPS step on the device, stage by stage as
// Backend.cpp orders them, each a launch of the programs of mps.cl (the
// models, which call the formulas of libmps/formulas) or of the parts in
// their own files: the particle buffers and their sort (DeviceParticles),
// the pressure equation (DevicePressureEquation), its solver
// (DevicePressureSolver) and the probes' gathering (DeviceSampler). The host
// uploads the wall motion and reads back one small block a step (fastest
// speed, first bad particle, the size of the pressure matrix) plus the
// residual once per solver iteration (without waiting for it). The whole
// state comes back only at write times, probes only near their points.

#include "OpenClBackend.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "DeviceCellList.hpp"
#include "DeviceLostParticles.hpp"
#include "DeviceParticles.hpp"
#include "DevicePressureEquation.hpp"
#include "DevicePressureSolver.hpp"
#include "DeviceProgram.hpp"
#include "DeviceSampler.hpp"
#include "OpenClDevices.hpp"
#include "ProgramOptions.hpp"
#include "formulas/Collision.h"
#include "formulas/PressureGradient.h"
#include "formulas/SurfaceDetection.h"
#include "formulas/Viscosity.h"
#include "mps/WallGuard.hpp"

namespace mps {

namespace {

template <class Real, class Acc>
class OpenClBackend : public Backend {
  public:
    OpenClBackend(const DeviceChoice& choice, const StepConstants& constants, const ProgramFeatures& features,
                  std::ostream& log)
        : Backend(constants),
          features_(features),
          rowLanes_(rowLanesFor(choice.device, constants.dimensions)),
          program_(choice.device, programFiles(isAccDouble),
                   buildOptions(constants, features, isDouble, isAccDouble, workGroupFor(choice.device),
                                rowLanes_, oneGroupFor(choice.device)),
                   workGroupFor(choice.device)),
          sampler_(program_),
          lost_(program_) {
        if (constants.model.spacing <= 0) throw std::logic_error("the OpenCL backend needs an MPS model");
        if (constants.model.solver.preconditioner == "multigrid") multigridCells(constants);  // fits, or stops here
        log << "Program build: " << program_.buildSeconds << " s (" << program_.options << ")\n";
        description_ = "OpenCL: " + deviceName(choice.device) + " (" +
                       choice.platform.getInfo<CL_PLATFORM_NAME>().c_str() + "), " +
                       (isDouble      ? "double"
                        : isAccDouble ? "single (sums in double)"
                                      : "single");
    }

    std::string description() const override { return description_; }

    void setState(const Particles& s) override {
        const StepConstants& k = constants();
        count_ = s.size();
        forgetMotion();  // unknown until a step is checked
        lost_.forget();
        particles_.emplace(program_, s, features_.motion);
        cells_.emplace(program_, count_, k.domainMin, k.domainMax, k.model.largestRadius(),
                       cellReachFor(rowLanes_), k.dimensions);
        for (cl::Buffer& b : du_) b = program_.buffer<Real>(count_);
        isolated_ = program_.buffer<cl_int>(count_);
        equation_.emplace(program_, count_);
        groups_ = program_.partialsFor(count_);  // checkStep's results (check.cl)
        groupSpeed_ = program_.buffer<Real>(groups_);
        groupCoupledSpeed_ = program_.buffer<Real>(groups_);
        groupBad_ = program_.buffer<cl_int>(groups_);
        groupLost_ = program_.buffer<cl_int>(groups_);
        solver_.emplace(program_, k.model.solver, count_);
        if (count_ == 0) return;
        findNeighbours();
        numberDensityAndSurface();
        program_.queue.finish();
    }

    // As setState(without) would leave the state, but the device's own values kept and its buffers too.
    std::vector<LeavingParticle> findLeaving(Particles&) override { return lost_.find(*particles_, constants()); }
    void takeOutLeaving(const Particles& without) override {
        lost_.takeOut(*particles_, without.type);
        count_ = particles_->count;
        groups_ = program_.partialsFor(count_);  // checkStep's results (check.cl)
        cells_->shrinkTo(count_);
        equation_->shrinkTo(count_);
        solver_->shrinkTo(count_);
        forgetMotion();  // as setState
        if (count_ == 0) return;
        findNeighbours();
        numberDensityAndSurface();
        program_.queue.finish();
    }

    void getState(Particles& s) override { particles_->download(s, constants().model.n0NumberDensity); }
    void resume(const std::vector<MotionState>& motions, double largestSpeed) override {
        lastMotions_ = motions;
        largestSpeed_ = std::isfinite(largestSpeed) ? largestSpeed : std::numeric_limits<double>::infinity();
    }
    void keepGoodState() override { particles_->keep(); }
    void restoreGoodState() override {
        particles_->restore();
        forgetMotion();  // the last check's speed was of the state taken back
    }
    std::vector<std::vector<ParticleSample>> gather(const SampleQuery& query) override {
        return sampler_.gather(*particles_, query);
    }
    PressureSystem lastPressureSystem() override { return equation_->download(*particles_); }

    void findNeighbours() override {
        if (count_ > 0) particles_->sortByCell(*cells_);
    }
    void predict(double dt, const std::vector<MotionState>& motions) override;
    void collide(double dt) override;
    void shift() override;
    void numberDensityAndSurface() override;
    void pressureSource(double dt) override {
        if (count_ > 0) equation_->source(constants(), *particles_, cells_->grid, dt);
    }
    void assemblePressureEquation() override {
        if (count_ > 0) equation_->assemble(constants(), *particles_, cells_->grid);
    }
    PressureSolveReport solvePressure() override {
        if (count_ == 0) return {};
        // The guess is the last pressure; on the Dirichlet rows their value where surfacePressure extrapolates
        // (DevicePressureEquation::assemble), else the last pressure there too.
        PressureSolveReport report = solver_->solve(
            equation_->pressureOperator(constants(), *particles_, cells_->grid), equation_->rhs, particles_->real[P]);
        report.matrixEntries = equation_->entries;
        return report;
    }
    void clampNegativePressure() override {
        if (count_ > 0) program_.run("clampNegative", count_, n(), particles_->real[P]);
    }
    void correctByPressure(double dt) override;
    void keepOutOfWalls(const std::vector<MotionState>& motions) override;
    StepReport checkParticles() override;

  protected:
    void finishStage() override { program_.queue.finish(); }

  private:
    static constexpr bool isDouble = sizeof(Real) == sizeof(double);
    static constexpr bool isAccDouble = sizeof(Acc) == sizeof(double);

    static Real real(double v) { return static_cast<Real>(v); }
    cl_int n() const { return static_cast<cl_int>(count_); }

    ProgramFeatures features_;
    std::size_t rowLanes_;
    DeviceProgram program_;
    std::string description_;
    std::size_t count_ = 0, groups_ = 1;
    std::optional<DeviceParticles<Real>> particles_;
    std::optional<DeviceCellList<Real>> cells_;
    std::optional<DevicePressureEquation<Real>> equation_;
    std::optional<DevicePressureSolver<Real, Acc>> solver_;
    DeviceSampler<Real> sampler_;
    DeviceLostParticles<Real> lost_;
    cl::Buffer du_[3], motionState_, groupSpeed_, groupCoupledSpeed_, groupBad_, groupLost_;
    cl::Buffer isolated_;  // numberDensity's: no other particle within the largest radius
    std::vector<Real> motionHost_, solidsHost_;
    cl::Buffer solids_;
    std::vector<Real> speeds_, coupledSpeeds_;  // checkStep's results, read back every step
    std::vector<cl_int> bads_, losts_;
    // What bounds the explicit step's displacements (collide): the fluid's largest speed at the last check, the
    // walls' offsets at the last step, and the bound itself; infinite (the collision sorts) when not known.
    double largestSpeed_ = std::numeric_limits<double>::infinity();
    std::vector<MotionState> lastMotions_;
    double moved_ = std::numeric_limits<double>::infinity();
    void forgetMotion() {
        largestSpeed_ = moved_ = std::numeric_limits<double>::infinity();
        lastMotions_.clear();
    }
};

template <class Real, class Acc>
void OpenClBackend<Real, Acc>::predict(double dt, const std::vector<MotionState>& motions) {
    if (count_ == 0) return;
    const StepConstants& k = constants();
    const MpsModel& m = k.model;
    DeviceParticles<Real>& s = *particles_;
    const Real viscosity = real(mps_viscosity_coefficient(m.nu, k.dimensions, m.n0Laplacian, m.lambda));
    if (features_.motion) {
        motionHost_.clear();
        for (const auto& ms : motions)
            for (double value :
                 {ms.offset[0], ms.offset[1], ms.offset[2], ms.velocity[0], ms.velocity[1], ms.velocity[2]})
                motionHost_.push_back(real(value));
        if (motionState_.get() == nullptr) motionState_ = program_.buffer<Real>(motionHost_.size());
        program_.queue.enqueueWriteBuffer(motionState_, CL_FALSE, 0, motionHost_.size() * sizeof(Real),
                                          motionHost_.data());
        program_.run("explicitStep", count_, n(), s.real[X], s.real[Y], s.real[Z], s.real[U], s.real[V],
                     s.real[W], s.integer[TYPE], s.integer[MOTION], s.real[HOME_X], s.real[HOME_Y],
                     s.real[HOME_Z], motionState_, cells_->grid, real(dt), real(k.gravity[0]),
                     real(k.gravity[1]), real(k.gravity[2]), viscosity, real(m.reLaplacian), s.next[X],
                     s.next[Y], s.next[Z], s.next[U], s.next[V], s.next[W]);
    } else {
        program_.run("explicitStep", count_, n(), s.real[X], s.real[Y], s.real[Z], s.real[U], s.real[V],
                     s.real[W], s.integer[TYPE], cells_->grid, real(dt), real(k.gravity[0]),
                     real(k.gravity[1]), real(k.gravity[2]), viscosity, real(m.reLaplacian), s.next[X],
                     s.next[Y], s.next[Z], s.next[U], s.next[V], s.next[W]);
    }
    s.takeNextMotion();
    // How far the explicit step moved a particle at most: the fluid by dt |u + dt (g + viscosity)|, which the
    // last step's largest speed and gravity bound (twice, for the viscous term and rounding); a wall by the
    // change of its motion's offset since the last step (unknown at the first: then infinite).
    moved_ = 2 * dt * (largestSpeed_ + dt * std::hypot(k.gravity[0], k.gravity[1], k.gravity[2]));
    for (std::size_t m = 0; m < motions.size(); ++m) {
        const Vector3& now = motions[m].offset;
        const double wall = m < lastMotions_.size()
                                ? std::hypot(now[0] - lastMotions_[m].offset[0], now[1] - lastMotions_[m].offset[1],
                                             now[2] - lastMotions_[m].offset[2])
                                : std::numeric_limits<double>::infinity();
        moved_ = std::max(moved_, 2 * wall);
    }
    lastMotions_ = motions;
}

// The collision walks the cells that can hold a particle within its distance of each particle, plus how far the
// particles moved since the cells were sorted (mps.cl). The walk keeps within the cells' reach; that reach holds
// every pair closer than the distance at the new positions while no particle has moved farther than the cells'
// slack, reach x cellSize - distance, since the step's sort (at a Courant number of 0.2, a fifth of a spacing
// against 1.25 spacings on CPU devices and 3 on GPUs): then the sort before it is left out, else it is made.
template <class Real, class Acc>
void OpenClBackend<Real, Acc>::collide(double dt) {
    if (count_ == 0) return;
    const MpsModel& m = constants().model;
    DeviceParticles<Real>& s = *particles_;
    // The cells each way that hold every pair within the distance when nothing has moved (rounded down a little,
    // so that a distance of whole cells does not take one more).
    const double cellSize = cells_->grid.cellSize;
    const int reach = std::clamp(static_cast<int>(std::ceil(m.collisionDistance / cellSize * (1 - 1e-5))), 1,
                                 cellReachFor(rowLanes_));
    // Without the sort the walk's cells hold every particle within the distance: the cells' positions are at most
    // moved_ away. moved_ is a bound by estimate (the viscous term's share in it is a factor of 2), so the walk
    // takes twice it, at most the reach that the sort's test allowed.
    const double unsortedRadius = std::min(reach * cellSize, m.collisionDistance + 2 * moved_);
    // With the cells' particles in the column's order (GPUs, grid.cl's COLUMN_ORDER) the walk searches each
    // column's run for the part within the cells' width of its particle, by positions that may have left the
    // order by up to moved_ each: the search keeps every particle within that width less twice that.
    const bool sorted = !(m.collisionDistance + moved_ <= reach * cellSize) ||
                        (program_.columnOrder && !(unsortedRadius + 2 * moved_ <= cellSize));
    if (sorted) s.sortByCell(*cells_);
    const double walkRadius = sorted ? m.collisionDistance : unsortedRadius;
    program_.run("collide", count_, n(), s.real[X], s.real[Y], s.real[Z], s.real[U], s.real[V], s.real[W],
                 s.integer[TYPE], cells_->grid, real(m.collisionDistance),
                 real(mps_collision_mass_share(m.collisionCoefficient)), real(dt), real(walkRadius), du_[0], du_[1],
                 du_[2]);
    program_.run("applyVelocityChange", count_, n(), real(dt), du_[0], du_[1], du_[2], s.real[X], s.real[Y],
                 s.real[Z], s.real[U], s.real[V], s.real[W]);
}

template <class Real, class Acc>
void OpenClBackend<Real, Acc>::shift() {
    if (count_ == 0) return;
    const StepConstants& k = constants();
    const MpsModel& m = k.model;
    DeviceParticles<Real>& s = *particles_;
    s.sortByCell(*cells_);
    program_.run("shiftParticles", count_, n(), s.real[X], s.real[Y], s.real[Z], s.real[U], s.real[V],
                 s.real[W], s.integer[TYPE], cells_->grid, real(m.reNumberDensity), real(m.n0NumberDensity),
                 real(mps_gradient_scale(k.dimensions, m.n0NumberDensity)), real(m.shiftingBeta),
                 real(m.shiftingStrength), real(m.maxShift), s.next[X], s.next[Y], s.next[Z], s.next[U],
                 s.next[V], s.next[W]);
    s.takeNextMotion();
}

template <class Real, class Acc>
void OpenClBackend<Real, Acc>::numberDensityAndSurface() {
    if (count_ == 0) return;
    const MpsModel& m = constants().model;
    DeviceParticles<Real>& s = *particles_;
    program_.run("numberDensity", count_, n(), s.real[X], s.real[Y], s.real[Z], s.integer[TYPE], cells_->grid,
                 real(m.reNumberDensity), real(m.n0NumberDensity), real(m.beta),
                 real(mps_asymmetry_threshold(m.alpha, m.F0)), real(m.largestRadius()),
                 static_cast<cl_int>(cells_->listNear), s.real[N_STAR], s.integer[SURFACE], isolated_);
}

template <class Real, class Acc>
void OpenClBackend<Real, Acc>::correctByPressure(double dt) {
    if (count_ == 0) return;
    const StepConstants& k = constants();
    const MpsModel& m = k.model;
    DeviceParticles<Real>& s = *particles_;
    program_.run("correctByPressure", count_, n(), s.real[X], s.real[Y], s.real[Z], s.real[U], s.real[V],
                 s.real[W], s.real[P], s.integer[TYPE], s.integer[SURFACE], cells_->grid, real(m.reGradient),
                 real(mps_gradient_scale(k.dimensions, m.n0Gradient)), real(m.rho), real(dt), s.next[X],
                 s.next[Y], s.next[Z], s.next[U], s.next[V], s.next[W]);
    s.takeNextMotion();
}

template <class Real, class Acc>
void OpenClBackend<Real, Acc>::keepOutOfWalls(const std::vector<MotionState>& motions) {
    if (count_ == 0) return;
    const StepConstants& k = constants();
    // Placed on the host each step (a handful of numbers), as the reference places them.
    solidsHost_.clear();
    for (const WallSolid& solid : k.solids) {
        const PlacedSolid placed = placeSolid(solid, motions);
        solidsHost_.push_back(real(solid.kind));
        solidsHost_.push_back(real(solid.thickness));
        for (const double* a : {placed.lo, placed.hi, placed.velocity})
            for (int c = 0; c < 3; ++c) solidsHost_.push_back(real(a[c]));
    }
    if (solids_.get() == nullptr) solids_ = program_.buffer<Real>(solidsHost_.size());
    program_.queue.enqueueWriteBuffer(solids_, CL_FALSE, 0, solidsHost_.size() * sizeof(Real), solidsHost_.data());
    DeviceParticles<Real>& s = *particles_;
    // `next` holds the positions correctByPressure started from (it swapped them out).
    program_.run("keepOutOfWalls", count_, n(), s.real[X], s.real[Y], s.real[Z], s.real[U], s.real[V], s.real[W],
                 s.integer[TYPE], s.next[X], s.next[Y], s.next[Z], static_cast<cl_int>(k.solids.size()), solids_);
}

template <class Real, class Acc>
StepReport OpenClBackend<Real, Acc>::checkParticles() {
    StepReport report;
    if (count_ == 0) return report;
    const StepConstants& k = constants();
    DeviceParticles<Real>& s = *particles_;
    program_.run("checkStep", count_, n(), s.real[X], s.real[Y], s.real[Z], s.real[U], s.real[V], s.real[W],
                 isolated_, s.integer[TYPE], s.integer[INDEX], real(k.domainMin[0]), real(k.domainMin[1]),
                 real(k.domainMin[2]), real(k.domainMax[0]), real(k.domainMax[1]), real(k.domainMax[2]),
                 groupSpeed_, groupCoupledSpeed_, groupBad_, groupLost_);
    speeds_.resize(groups_);
    coupledSpeeds_.resize(groups_);
    bads_.resize(groups_);
    losts_.resize(groups_);
    program_.queue.enqueueReadBuffer(groupSpeed_, CL_FALSE, 0, groups_ * sizeof(Real), speeds_.data());
    program_.queue.enqueueReadBuffer(groupCoupledSpeed_, CL_FALSE, 0, groups_ * sizeof(Real),
                                     coupledSpeeds_.data());
    program_.queue.enqueueReadBuffer(groupBad_, CL_FALSE, 0, groups_ * sizeof(cl_int), bads_.data());
    program_.queue.enqueueReadBuffer(groupLost_, CL_FALSE, 0, groups_ * sizeof(cl_int), losts_.data());
    program_.queue.finish();  // one wait for all four
    report.maxFluidSpeed = *std::max_element(speeds_.begin(), speeds_.end());
    report.maxCoupledSpeed = *std::max_element(coupledSpeeds_.begin(), coupledSpeeds_.end());
    largestSpeed_ =
        std::isfinite(report.maxFluidSpeed) ? report.maxFluidSpeed : std::numeric_limits<double>::infinity();
    const cl_int bad = *std::min_element(bads_.begin(), bads_.end());
    const cl_int lost = *std::min_element(losts_.begin(), losts_.end());
    report.badParticle = bad == INT_MAX ? -1 : bad;
    report.lostParticle = lost == INT_MAX ? -1 : lost;
    return report;
}

}  // namespace

std::unique_ptr<Backend> makeOpenClBackend(const BackendSettings& settings, const StepConstants& constants,
                                           const ProgramFeatures& features, std::ostream& log) {
    try {
        DeviceChoice choice = chooseDevice(settings);
        const bool fp64 = supportsDouble(choice.device);
        if (settings.precision == "double") {
            if (!fp64)
                throw std::runtime_error("OpenCL device '" + deviceName(choice.device) +
                                         "' has no double precision (cl_khr_fp64); use -precision single");
            return std::make_unique<OpenClBackend<double, double>>(choice, constants, features, log);
        }
        if (fp64) return std::make_unique<OpenClBackend<float, double>>(choice, constants, features, log);
        return std::make_unique<OpenClBackend<float, float>>(choice, constants, features, log);
    } catch (const cl::Error& e) {
        throw std::runtime_error(std::string("OpenCL error in ") + e.what() + " (code " +
                                 std::to_string(e.err()) + ")");
    }
}

}  // namespace mps
