// The OpenCL backend: the whole MPS step on the device. The particle arrays
// live there in structure-of-arrays buffers, sorted by cell every time the
// cpu reference rebuilds its cell list; the host uploads the wall motion
// and reads back one small block a step (fastest speed, first bad particle,
// the size of the pressure matrix) plus the residual once per solver
// iteration (without waiting for it). The whole state comes back only at
// write times, probes only near their points.

#include <algorithm>
#include <climits>
#include <optional>
#include <stdexcept>

#include "DeviceCellList.hpp"
#include "DevicePressureSolver.hpp"
#include "DeviceProgram.hpp"
#include "KernelOptions.hpp"
#include "OpenCl.hpp"
#include "OpenClDevices.hpp"
#include "mps/SurfaceDetection.hpp"

namespace mps {

namespace {

// Per-particle arrays, in the sorted order of the last neighbour search.
enum RealArray { X, Y, Z, U, V, W, P, N_STAR, HOME_X, HOME_Y, HOME_Z, REAL_ARRAYS };
enum IntArray { TYPE, ID, MOTION, SURFACE, INT_ARRAYS };

template <class Real, class Acc>
class OpenClBackend : public Backend {
public:
    OpenClBackend(const DeviceChoice& choice, const StepConstants& constants, const KernelFeatures& features,
                  std::ostream& log)
        : k_(constants),
          features_(features),
          rowLanes_(rowLanesFor(choice.device, constants.dimensions)),
          program_(choice.device, kernelFiles(isAccDouble),
                   buildOptions(constants, features, isDouble, isAccDouble, workGroupFor(choice.device), rowLanes_),
                   workGroupFor(choice.device)) {
        if (constants.model.spacing <= 0) throw std::logic_error("the OpenCL backend needs an MPS model");
        log << "Kernel build: " << program_.buildSeconds << " s ("
            << buildOptions(constants, features, isDouble, isAccDouble, program_.workGroup, rowLanes_) << ")\n";
        description_ = "OpenCL: " + deviceName(choice.device) + " (" +
                       choice.platform.getInfo<CL_PLATFORM_NAME>().c_str() + "), " +
                       (isDouble ? "double" : isAccDouble ? "single (sums in double)" : "single");
    }

    std::string description() const override { return description_; }

    void setState(const Particles& s) override {
        count_ = s.size();
        types_ = s.type;
        const std::vector<double>* reals[REAL_ARRAYS] = {&s.x, &s.y, &s.z, &s.u, &s.v, &s.w, &s.p, nullptr,
                                                         &s.homeX, &s.homeY, &s.homeZ};
        for (int a = 0; a < REAL_ARRAYS; ++a) {
            real_[a] = program_.buffer<Real>(count_);
            next_[a] = program_.buffer<Real>(count_);
            good_[a] = program_.buffer<Real>(count_);
            if (reals[a]) program_.write(real_[a], std::vector<Real>(reals[a]->begin(), reals[a]->end()));
        }
        const std::vector<std::int32_t> zeros(count_, 0);
        const std::vector<std::int32_t>* ints[INT_ARRAYS] = {&s.type, &s.id, &s.motion, &zeros};
        for (int a = 0; a < INT_ARRAYS; ++a) {
            int_[a] = program_.buffer<cl_int>(count_);
            nextInt_[a] = program_.buffer<cl_int>(count_);
            goodInt_[a] = program_.buffer<cl_int>(count_);
            program_.write(int_[a], std::vector<cl_int>(ints[a]->begin(), ints[a]->end()));
        }
        cells_.emplace(program_, count_, k_.domainMin, k_.domainMax, k_.model.largestRadius(), cellReachFor(rowLanes_),
                       k_.dimensions);
        for (cl::Buffer* b : {&du_[0], &du_[1], &du_[2], &source_, &rhs_}) *b = program_.buffer<Real>(count_);
        for (cl::Buffer* b : {&diagonalAt_, &equationRow_, &reached_}) *b = program_.buffer<cl_int>(count_);
        rowCount_ = program_.buffer<cl_int>(count_ + 1);
        program_.fill(rowCount_, cl_int(0), count_ + 1);
        csr_.rowStart = program_.buffer<cl_int>(count_ + 1);
        csr_.diagonalAt = diagonalAt_;
        flag_ = program_.buffer<cl_int>(1);
        // checkStep's results: one per work-group, or one per work-item on CPU devices (check.cl).
        groups_ = program_.partialPerItem ? program_.groupsFor(count_) * program_.workGroup : program_.groupsFor(count_);
        groupSpeed_ = program_.buffer<Real>(groups_);
        groupBad_ = program_.buffer<cl_int>(groups_);
        solver_.emplace(program_, k_.model.solver, count_);
        if (count_ == 0) return;
        sortByCell();
        numberDensity();
        program_.queue.finish();
    }

    void getState(Particles& s) override {
        const std::vector<cl_int> id = program_.read<cl_int>(int_[ID], count_);
        std::vector<double>* fields[] = {&s.x, &s.y, &s.z, &s.u, &s.v, &s.w, &s.p, &s.n};
        for (int a = X; a <= N_STAR; ++a) {
            const std::vector<Real> values = program_.read<Real>(real_[a], count_);
            fields[a]->assign(count_, 0.0);
            const double scale = a == N_STAR ? 1 / k_.model.n0NumberDensity : 1;
            for (std::size_t i = 0; i < count_; ++i) (*fields[a])[id[i]] = values[i] * scale;
        }
        const std::vector<cl_int> surface = program_.read<cl_int>(int_[SURFACE], count_);
        s.surface.assign(count_, 0);
        for (std::size_t i = 0; i < count_; ++i) s.surface[id[i]] = surface[i];
    }

    std::vector<std::vector<ParticleSample>> gather(const SampleQuery& query) override;

    StepReport advance(double dt, const std::vector<MotionState>& motions) override;

    void keepGoodState() override { copyArrays(real_, int_, good_, goodInt_); }
    void restoreGoodState() override { copyArrays(good_, goodInt_, real_, int_); }

    const PhaseTimers* stepPhases() const override { return &phases_; }

    PressureSystem lastPressureSystem() override;

private:
    static constexpr bool isDouble = sizeof(Real) == sizeof(double);
    static constexpr bool isAccDouble = sizeof(Acc) == sizeof(double);

    Real real(double v) const { return static_cast<Real>(v); }
    cl_int n() const { return static_cast<cl_int>(count_); }

    // Sorts by cell at the current positions and reorders every array.
    void sortByCell() {
        cells_->sort(real_[X], real_[Y], real_[Z], int_[ID]);
        for (int a = 0; a < REAL_ARRAYS; ++a) {
            if (a >= HOME_X && !features_.motion) continue;
            program_.run("gatherReal", count_, n(), cells_->order, real_[a], next_[a]);
            std::swap(real_[a], next_[a]);
        }
        for (int a = 0; a < INT_ARRAYS; ++a) {
            if (a == MOTION && !features_.motion) continue;
            program_.run("gatherInt", count_, n(), cells_->order, int_[a], nextInt_[a]);
            std::swap(int_[a], nextInt_[a]);
        }
    }

    void swapMotionArrays() {
        for (int a = X; a <= W; ++a) std::swap(real_[a], next_[a]);
    }

    void numberDensity() {
        const MpsModel& m = k_.model;
        program_.run("numberDensity", count_, n(), real_[X], real_[Y], real_[Z], int_[TYPE], cells_->grid,
                     real(m.reNumberDensity), real(m.n0NumberDensity), real(m.beta), real(sparseNumberDensity),
                     real(m.alpha * m.F0), real_[N_STAR], int_[SURFACE]);
    }

    void assemblePressureEquation(double dt);
    void copyArrays(cl::Buffer (&fromReal)[REAL_ARRAYS], cl::Buffer (&fromInt)[INT_ARRAYS],
                    cl::Buffer (&toReal)[REAL_ARRAYS], cl::Buffer (&toInt)[INT_ARRAYS]) {
        if (count_ == 0) return;
        for (int a = 0; a < REAL_ARRAYS; ++a)
            program_.queue.enqueueCopyBuffer(fromReal[a], toReal[a], 0, 0, count_ * sizeof(Real));
        for (int a = 0; a < INT_ARRAYS; ++a)
            program_.queue.enqueueCopyBuffer(fromInt[a], toInt[a], 0, 0, count_ * sizeof(cl_int));
    }

    StepConstants k_;
    KernelFeatures features_;
    std::size_t rowLanes_;
    DeviceProgram program_;
    std::string description_;
    std::size_t count_ = 0, groups_ = 1, capacity_ = 0, entries_ = 0;
    std::vector<std::int32_t> types_;  // by id, fixed for the run
    cl::Buffer real_[REAL_ARRAYS], next_[REAL_ARRAYS], good_[REAL_ARRAYS];
    cl::Buffer int_[INT_ARRAYS], nextInt_[INT_ARRAYS], goodInt_[INT_ARRAYS];
    std::optional<DeviceCellList<Real>> cells_;
    cl::Buffer du_[3], source_, rhs_, rowCount_, diagonalAt_, equationRow_, reached_, flag_;
    DeviceCsr csr_;
    DeviceScan rowScan_;
    std::optional<DevicePressureSolver<Real, Acc>> solver_;
    cl::Buffer motionState_, groupSpeed_, groupBad_;
    std::vector<Real> speeds_;   // checkStep's results, read back every step
    std::vector<cl_int> bads_;
    std::vector<Real> motionHost_;
    // gather(): the points, and per point how many were found, which, and their x y z p
    cl::Buffer slotPoint_, slotCount_, slotIndex_, slotData_;
    std::size_t slotPoints_ = 0, slotCapacity_ = 1024;
    PhaseTimers phases_;
};

template <class Real, class Acc>
StepReport OpenClBackend<Real, Acc>::advance(double dt, const std::vector<MotionState>& motions) {
    StepReport report;
    if (count_ == 0) return report;
    const MpsModel& m = k_.model;
    if (features_.motion) {
        motionHost_.clear();
        for (const auto& ms : motions)
            for (double value : {ms.offset[0], ms.offset[1], ms.offset[2], ms.velocity[0], ms.velocity[1],
                                 ms.velocity[2]})
                motionHost_.push_back(real(value));
        if (motionState_.get() == nullptr) motionState_ = program_.buffer<Real>(motionHost_.size());
        program_.queue.enqueueWriteBuffer(motionState_, CL_FALSE, 0, motionHost_.size() * sizeof(Real),
                                          motionHost_.data());
    }
    {
        PhaseTimers::Scope scope(phases_, "neighbour search");
        sortByCell();
    }
    {
        PhaseTimers::Scope scope(phases_, "explicit step");
        const double viscosity = m.nu * 2 * k_.dimensions / (m.n0Laplacian * m.lambda);
        if (features_.motion)
            program_.run("explicitStep", count_, n(), real_[X], real_[Y], real_[Z], real_[U], real_[V], real_[W],
                         int_[TYPE], int_[MOTION], real_[HOME_X], real_[HOME_Y], real_[HOME_Z], motionState_,
                         cells_->grid, real(dt), real(k_.gravity[0]), real(k_.gravity[1]), real(k_.gravity[2]),
                         real(viscosity), real(m.reLaplacian), next_[X], next_[Y], next_[Z], next_[U], next_[V],
                         next_[W]);
        else
            program_.run("explicitStep", count_, n(), real_[X], real_[Y], real_[Z], real_[U], real_[V], real_[W],
                         int_[TYPE], cells_->grid, real(dt), real(k_.gravity[0]), real(k_.gravity[1]),
                         real(k_.gravity[2]), real(viscosity), real(m.reLaplacian), next_[X], next_[Y], next_[Z],
                         next_[U], next_[V], next_[W]);
        swapMotionArrays();
        program_.queue.finish();
    }
    if (m.collision) {
        PhaseTimers::Scope scope(phases_, "collision");
        sortByCell();
        program_.run("collide", count_, n(), real_[X], real_[Y], real_[Z], real_[U], real_[V], real_[W], int_[TYPE],
                     cells_->grid, real(m.collisionDistance), real((1 + m.collisionCoefficient) * 0.5), du_[0],
                     du_[1], du_[2]);
        program_.run("applyVelocityChange", count_, n(), real(dt), du_[0], du_[1], du_[2], real_[X], real_[Y],
                     real_[Z], real_[U], real_[V], real_[W]);
        program_.queue.finish();
    }
    {
        PhaseTimers::Scope scope(phases_, "neighbour search");
        sortByCell();
        program_.queue.finish();
    }
    {
        PhaseTimers::Scope scope(phases_, "number density, surface");
        numberDensity();
        program_.queue.finish();
    }
    {
        PhaseTimers::Scope scope(phases_, "PPE assembly");
        assemblePressureEquation(dt);
        program_.queue.finish();
    }
    {
        PhaseTimers::Scope scope(phases_, "PPE solve");
        // The guess is the last pressure, zero on p = 0 rows (as on the cpu).
        report.pressure = solver_->solve(csr_, rhs_, real_[P]);
        report.pressure.matrixEntries = entries_;
        if (m.clampNegativePressure) program_.run("clampNegative", count_, n(), real_[P]);
        program_.queue.finish();
    }
    PhaseTimers::Scope scope(phases_, "correction");
    program_.run("correctByPressure", count_, n(), real_[X], real_[Y], real_[Z], real_[U], real_[V], real_[W],
                 real_[P], int_[TYPE], cells_->grid, real(m.reGradient),
                 real(-dt / m.rho * k_.dimensions / m.n0Gradient), real(dt), next_[X], next_[Y], next_[Z], next_[U],
                 next_[V], next_[W]);
    swapMotionArrays();
    program_.run("checkStep", count_, n(), real_[X], real_[Y], real_[Z], real_[U], real_[V], real_[W], int_[TYPE],
                 int_[ID], real(k_.domainMin[0]), real(k_.domainMin[1]), real(k_.domainMin[2]),
                 real(k_.domainMax[0]), real(k_.domainMax[1]), real(k_.domainMax[2]), groupSpeed_, groupBad_);
    speeds_.resize(groups_);
    bads_.resize(groups_);
    program_.queue.enqueueReadBuffer(groupSpeed_, CL_FALSE, 0, groups_ * sizeof(Real), speeds_.data());
    program_.queue.enqueueReadBuffer(groupBad_, CL_FALSE, 0, groups_ * sizeof(cl_int), bads_.data());
    program_.queue.finish();  // one wait for both
    report.maxFluidSpeed = *std::max_element(speeds_.begin(), speeds_.end());
    const cl_int bad = *std::min_element(bads_.begin(), bads_.end());
    report.badParticle = bad == INT_MAX ? -1 : bad;
    return report;
}

template <class Real, class Acc>
void OpenClBackend<Real, Acc>::assemblePressureEquation(double dt) {
    const MpsModel& m = k_.model;
    program_.run("pressureSource", count_, n(), real_[X], real_[Y], real_[Z], real_[U], real_[V], real_[W],
                 int_[TYPE], cells_->grid, real_[N_STAR], real(m.n0NumberDensity), real(-m.rho / (dt * dt)),
                 real((1 - m.gamma) * m.rho / dt * k_.dimensions / m.n0Gradient), real(m.gamma), real(m.reGradient),
                 source_);
    program_.run("rowCounts", count_, n(), real_[X], real_[Y], real_[Z], int_[TYPE], int_[SURFACE], cells_->grid,
                 real(m.reLaplacian), rowCount_);
    rowScan_.exclusive(program_, rowCount_, csr_.rowStart, count_ + 1);
    cl_int entries = 0;
    program_.queue.enqueueReadBuffer(csr_.rowStart, CL_TRUE, count_ * sizeof(cl_int), sizeof(cl_int), &entries);
    entries_ = static_cast<std::size_t>(entries);
    if (static_cast<std::size_t>(entries) > capacity_) {  // grows by a quarter, so it settles quickly
        capacity_ = static_cast<std::size_t>(entries) + static_cast<std::size_t>(entries) / 4;
        csr_.column = program_.buffer<cl_int>(capacity_);
        csr_.value = program_.buffer<Real>(capacity_);
    }
    program_.run("fillRows", count_, n(), real_[X], real_[Y], real_[Z], int_[TYPE], int_[SURFACE], cells_->grid,
                 real(m.reLaplacian), real(2.0 * k_.dimensions / (m.n0Laplacian * m.lambda)), source_,
                 csr_.rowStart, csr_.column, csr_.value, diagonalAt_, rhs_, equationRow_);
    // Rows cut off from the surface: spread the reach until it stops growing (checked every 4 sweeps).
    program_.run("seedReached", count_, n(), csr_.rowStart, csr_.value, diagonalAt_, equationRow_, reached_);
    for (cl_int changed = 1; changed;) {
        program_.fill(flag_, cl_int(0), 1);
        for (int sweep = 0; sweep < 4; ++sweep)
            program_.run("spreadReached", count_, n(), csr_.rowStart, csr_.column, reached_, flag_);
        changed = program_.read<cl_int>(flag_, 1)[0];
    }
    program_.fill(flag_, cl_int(0), 1);
    program_.run("doubleUnreached", count_, n(), reached_, diagonalAt_, csr_.value, flag_);
}

template <class Real, class Acc>
PressureSystem OpenClBackend<Real, Acc>::lastPressureSystem() {
    PressureSystem sys;
    const std::vector<cl_int> id = program_.read<cl_int>(int_[ID], count_);
    const std::vector<cl_int> rowStart = program_.read<cl_int>(csr_.rowStart, count_ + 1);
    const std::vector<cl_int> column = program_.read<cl_int>(csr_.column, rowStart.back());
    const std::vector<Real> value = program_.read<Real>(csr_.value, rowStart.back());
    const std::vector<Real> rhs = program_.read<Real>(rhs_, count_);
    const std::vector<cl_int> equation = program_.read<cl_int>(equationRow_, count_);
    // Rows and columns by id, columns ascending, as the cpu reference has them.
    std::vector<std::size_t> rowOf(count_);
    for (std::size_t i = 0; i < count_; ++i) rowOf[id[i]] = i;
    sys.rowStart.push_back(0);
    sys.rhs.resize(count_);
    sys.inEquation.resize(count_);
    std::vector<std::pair<int, double>> row;
    for (std::size_t r = 0; r < count_; ++r) {
        const std::size_t i = rowOf[r];
        row.clear();
        for (int e = rowStart[i]; e < rowStart[i + 1]; ++e) row.emplace_back(id[column[e]], value[e]);
        std::sort(row.begin(), row.end());
        for (const auto& [j, a] : row) {
            sys.column.push_back(j);
            sys.value.push_back(a);
        }
        sys.rowStart.push_back(static_cast<int>(sys.column.size()));
        sys.rhs[r] = rhs[i];
        sys.inEquation[r] = equation[i];
    }
    return sys;
}

template <class Real, class Acc>
std::vector<std::vector<ParticleSample>> OpenClBackend<Real, Acc>::gather(const SampleQuery& query) {
    const std::size_t points = query.points.size();
    std::vector<std::vector<ParticleSample>> found(points);
    if (count_ == 0 || points == 0) return found;
    std::vector<Real> xyz;
    for (const auto& point : query.points)
        for (double v : point) xyz.push_back(real(v));
    if (slotPoints_ < points) {  // kept from call to call, made again only for more points
        slotPoints_ = points;
        slotPoint_ = program_.buffer<Real>(3 * points);
        slotIndex_ = cl::Buffer();
    }
    program_.write(slotPoint_, xyz);
    std::vector<cl_int> counts;
    for (;;) {
        if (slotIndex_.get() == nullptr) {
            slotCount_ = program_.buffer<cl_int>(slotPoints_);
            slotIndex_ = program_.buffer<cl_int>(slotPoints_ * slotCapacity_);
            slotData_ = program_.buffer<Real>(4 * slotPoints_ * slotCapacity_);
        }
        program_.fill(slotCount_, cl_int(0), points);
        program_.run("gatherNear", count_, n(), real_[X], real_[Y], real_[Z], real_[P], int_[ID],
                     static_cast<cl_int>(points), slotPoint_, real(query.radius * query.radius),
                     static_cast<cl_int>(query.horizontal ? 1 : 0), static_cast<cl_int>(slotCapacity_), slotCount_,
                     slotIndex_, slotData_);
        counts = program_.read<cl_int>(slotCount_, points);
        const std::size_t most = static_cast<std::size_t>(*std::max_element(counts.begin(), counts.end()));
        if (most <= slotCapacity_) break;
        slotCapacity_ = 2 * most;  // too many for the slots: grow them and gather again
        slotIndex_ = cl::Buffer();
    }
    const std::vector<cl_int> indices = program_.read<cl_int>(slotIndex_, points * slotCapacity_);
    const std::vector<Real> data = program_.read<Real>(slotData_, 4 * points * slotCapacity_);
    for (std::size_t q = 0; q < points; ++q) {
        for (int s = 0; s < counts[q]; ++s) {
            const std::size_t k = q * slotCapacity_ + static_cast<std::size_t>(s);
            const cl_int i = indices[k];
            found[q].push_back({i, types_[static_cast<std::size_t>(i)], data[4 * k], data[4 * k + 1],
                                data[4 * k + 2], data[4 * k + 3]});
        }
        // Atomics left them in any order.
        std::sort(found[q].begin(), found[q].end(),
                  [](const ParticleSample& a, const ParticleSample& b) { return a.index < b.index; });
    }
    return found;
}

}  // namespace

std::unique_ptr<Backend> makeOpenClBackend(const BackendSettings& settings, const StepConstants& constants,
                                           const KernelFeatures& features, std::ostream& log) {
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
        throw std::runtime_error(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) +
                                 ")");
    }
}

}  // namespace mps
