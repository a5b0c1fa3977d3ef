// The OpenCL backend: the particle state lives on the device in
// structure-of-arrays buffers of REAL (float or double); a step is one kernel
// launch and one small read-back (the per-work-group maxima).

#include <algorithm>
#include <chrono>
#include <climits>
#include <sstream>
#include <stdexcept>

#include "OpenCl.hpp"
#include "OpenClDevices.hpp"

namespace mps {

namespace {

template <class Real>
class OpenClBackend : public Backend {
public:
    OpenClBackend(const DeviceChoice& choice, const StepConstants& constants, const KernelFeatures& features,
                  std::ostream& log)
        : device_(choice.device), constants_(constants), features_(features) {
        context_ = cl::Context(device_);
        queue_ = cl::CommandQueue(context_, device_);
        workGroup_ = std::min<std::size_t>(256, device_.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>());
        // Only structure goes into defines; case numbers are kernel arguments.
        std::ostringstream options;
        options << "-cl-std=CL1.2 -DREAL=" << (isDouble ? "double" : "float") << " -DDIM=" << constants.dimensions
                << " -DWORK_GROUP=" << workGroup_;
        if (features.motion) options << " -DHAS_MOTION";
        std::vector<std::string> sources;
        if (isDouble) sources.push_back("kernels/fp64.cl");
        sources.insert(sources.end(), {"mps_common.h", "kernels/advance.cl", "kernels/gather.cl"});
        auto start = std::chrono::steady_clock::now();
        program_ = buildProgram(context_, device_, "clMPS step", sources, options.str());
        advance_ = cl::Kernel(program_, "advanceParticles");
        gather_ = cl::Kernel(program_, "gatherNear");
        buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        log << "Kernel build: " << buildSeconds_ << " s (" << options.str() << ")\n";
        description_ = "OpenCL: " + deviceName(device_) + " (" +
                       choice.platform.getInfo<CL_PLATFORM_NAME>().c_str() + "), " +
                       (isDouble ? "double" : "single");
    }

    std::string description() const override { return description_; }

    void setState(const Particles& particles) override {
        count_ = particles.size();
        types_ = particles.type;
        auto upload = [&](const std::vector<double>& values) {
            std::vector<Real> converted(values.begin(), values.end());
            return cl::Buffer(context_, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR,
                              std::max<std::size_t>(1, converted.size()) * sizeof(Real),
                              converted.empty() ? nullptr : converted.data());
        };
        auto uploadInts = [&](const std::vector<std::int32_t>& values) {
            std::vector<cl_int> copy(values.begin(), values.end());
            copy.resize(std::max<std::size_t>(1, copy.size()));
            return cl::Buffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, copy.size() * sizeof(cl_int),
                              copy.data());
        };
        const std::vector<double>* fields[6] = {&particles.x, &particles.y, &particles.z,
                                                &particles.u, &particles.v, &particles.w};
        for (int k = 0; k < 6; ++k) {
            state_[k] = upload(*fields[k]);
            good_[k] = upload(*fields[k]);
        }
        pressure_ = upload(particles.p);
        goodPressure_ = upload(particles.p);
        type_ = uploadInts(particles.type);
        if (features_.motion) {
            motion_ = uploadInts(particles.motion);
            home_[0] = upload(particles.homeX);
            home_[1] = upload(particles.homeY);
            home_[2] = upload(particles.homeZ);
        }
        groups_ = std::max<std::size_t>(1, (count_ + workGroup_ - 1) / workGroup_);
        groupSpeed_ = cl::Buffer(context_, CL_MEM_WRITE_ONLY, groups_ * sizeof(Real));
        groupBad_ = cl::Buffer(context_, CL_MEM_WRITE_ONLY, groups_ * sizeof(cl_int));
    }

    void getState(Particles& particles) override {
        std::vector<double>* fields[6] = {&particles.x, &particles.y, &particles.z,
                                          &particles.u, &particles.v, &particles.w};
        std::vector<Real> buffer(count_);
        for (int k = 0; k < 6; ++k) {
            if (count_ > 0) queue_.enqueueReadBuffer(state_[k], CL_TRUE, 0, count_ * sizeof(Real), buffer.data());
            fields[k]->assign(buffer.begin(), buffer.end());
        }
        if (count_ > 0) queue_.enqueueReadBuffer(pressure_, CL_TRUE, 0, count_ * sizeof(Real), buffer.data());
        particles.p.assign(buffer.begin(), buffer.end());
        particles.n.assign(count_, 0.0);  // number density and surface come with the MPS kernels
        particles.surface.assign(count_, 0);
    }

    std::vector<std::vector<ParticleSample>> gather(const SampleQuery& query) override {
        const std::size_t points = query.points.size();
        std::vector<std::vector<ParticleSample>> found(points);
        if (count_ == 0 || points == 0) return found;
        std::vector<Real> xyz;
        for (const auto& point : query.points)
            for (double v : point) xyz.push_back(static_cast<Real>(v));
        cl::Buffer pointBuffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, xyz.size() * sizeof(Real),
                               xyz.data());
        std::vector<cl_int> counts(points);
        for (;;) {
            if (slotIndex_.get() == nullptr || slotPoints_ < points) {
                slotPoints_ = points;
                slotCount_ = cl::Buffer(context_, CL_MEM_READ_WRITE, points * sizeof(cl_int));
                slotIndex_ = cl::Buffer(context_, CL_MEM_READ_WRITE, points * slotCapacity_ * sizeof(cl_int));
                slotData_ = cl::Buffer(context_, CL_MEM_READ_WRITE, 4 * points * slotCapacity_ * sizeof(Real));
            }
            queue_.enqueueFillBuffer(slotCount_, cl_int(0), 0, points * sizeof(cl_int));
            cl_uint a = 0;
            gather_.setArg(a++, static_cast<cl_int>(count_));
            for (int k = 0; k < 3; ++k) gather_.setArg(a++, state_[k]);
            gather_.setArg(a++, pressure_);
            gather_.setArg(a++, static_cast<cl_int>(points));
            gather_.setArg(a++, pointBuffer);
            gather_.setArg(a++, static_cast<Real>(query.radius * query.radius));
            gather_.setArg(a++, static_cast<cl_int>(query.horizontal ? 1 : 0));
            gather_.setArg(a++, static_cast<cl_int>(slotCapacity_));
            gather_.setArg(a++, slotCount_);
            gather_.setArg(a++, slotIndex_);
            gather_.setArg(a++, slotData_);
            queue_.enqueueNDRangeKernel(gather_, cl::NullRange, cl::NDRange(groups_ * workGroup_),
                                        cl::NDRange(workGroup_));
            queue_.enqueueReadBuffer(slotCount_, CL_TRUE, 0, points * sizeof(cl_int), counts.data());
            const std::size_t most = static_cast<std::size_t>(*std::max_element(counts.begin(), counts.end()));
            if (most <= slotCapacity_) break;
            slotCapacity_ = 2 * most;  // too many for the slots: grow them and gather again
            slotIndex_ = cl::Buffer();
        }
        std::vector<cl_int> indices(points * slotCapacity_);
        std::vector<Real> data(4 * points * slotCapacity_);
        queue_.enqueueReadBuffer(slotIndex_, CL_FALSE, 0, indices.size() * sizeof(cl_int), indices.data());
        queue_.enqueueReadBuffer(slotData_, CL_TRUE, 0, data.size() * sizeof(Real), data.data());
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

    StepReport advance(double dt, const std::vector<MotionState>& motions) override {
        StepReport report;
        if (count_ == 0) return report;
        if (features_.motion) {
            motionHost_.clear();
            for (const auto& m : motions)
                for (double value : {m.offset[0], m.offset[1], m.offset[2], m.velocity[0], m.velocity[1],
                                     m.velocity[2]})
                    motionHost_.push_back(static_cast<Real>(value));
            if (motionState_.get() == nullptr)
                motionState_ = cl::Buffer(context_, CL_MEM_READ_ONLY, motionHost_.size() * sizeof(Real));
            queue_.enqueueWriteBuffer(motionState_, CL_FALSE, 0, motionHost_.size() * sizeof(Real),
                                      motionHost_.data());
        }
        cl_uint a = 0;
        advance_.setArg(a++, static_cast<cl_int>(count_));
        for (auto& b : state_) advance_.setArg(a++, b);
        advance_.setArg(a++, type_);
        if (features_.motion) {
            advance_.setArg(a++, motion_);
            for (auto& b : home_) advance_.setArg(a++, b);
            advance_.setArg(a++, motionState_);
        }
        advance_.setArg(a++, static_cast<Real>(dt));
        for (int k = 0; k < 3; ++k) advance_.setArg(a++, static_cast<Real>(constants_.gravity[k]));
        for (int k = 0; k < 3; ++k) advance_.setArg(a++, static_cast<Real>(constants_.domainMin[k]));
        for (int k = 0; k < 3; ++k) advance_.setArg(a++, static_cast<Real>(constants_.domainMax[k]));
        advance_.setArg(a++, groupSpeed_);
        advance_.setArg(a++, groupBad_);
        queue_.enqueueNDRangeKernel(advance_, cl::NullRange, cl::NDRange(groups_ * workGroup_),
                                    cl::NDRange(workGroup_));

        std::vector<Real> speeds(groups_);
        std::vector<cl_int> bads(groups_);
        queue_.enqueueReadBuffer(groupSpeed_, CL_FALSE, 0, groups_ * sizeof(Real), speeds.data());
        queue_.enqueueReadBuffer(groupBad_, CL_TRUE, 0, groups_ * sizeof(cl_int), bads.data());
        report.maxFluidSpeed = *std::max_element(speeds.begin(), speeds.end());
        const cl_int bad = *std::min_element(bads.begin(), bads.end());
        report.badParticle = bad == INT_MAX ? -1 : bad;
        return report;
    }

    void keepGoodState() override { copyAll(state_, pressure_, good_, goodPressure_); }
    void restoreGoodState() override { copyAll(good_, goodPressure_, state_, pressure_); }

private:
    static constexpr bool isDouble = sizeof(Real) == sizeof(double);

    void copyAll(cl::Buffer (&from)[6], cl::Buffer& fromP, cl::Buffer (&to)[6], cl::Buffer& toP) {
        if (count_ == 0) return;
        for (int k = 0; k < 6; ++k) queue_.enqueueCopyBuffer(from[k], to[k], 0, 0, count_ * sizeof(Real));
        queue_.enqueueCopyBuffer(fromP, toP, 0, 0, count_ * sizeof(Real));
        queue_.finish();
    }

    cl::Device device_;
    StepConstants constants_;
    KernelFeatures features_;
    cl::Context context_;
    cl::CommandQueue queue_;
    cl::Program program_;
    cl::Kernel advance_, gather_;
    std::size_t workGroup_ = 256, count_ = 0, groups_ = 1;
    double buildSeconds_ = 0;
    std::string description_;
    std::vector<std::int32_t> types_;  // fixed for the run: gather() reports them from here
    cl::Buffer state_[6], good_[6];   // x y z u v w
    cl::Buffer pressure_, goodPressure_, home_[3], type_, motion_, motionState_, groupSpeed_, groupBad_;
    cl::Buffer slotCount_, slotIndex_, slotData_;  // gather(): per point, how many found, which, and their x y z p
    std::size_t slotPoints_ = 0, slotCapacity_ = 1024;
    std::vector<Real> motionHost_;
};

}  // namespace

std::unique_ptr<Backend> makeOpenClBackend(const BackendSettings& settings, const StepConstants& constants,
                                           const KernelFeatures& features, std::ostream& log) {
    try {
        DeviceChoice choice = chooseDevice(settings);
        if (settings.precision == "double") {
            if (!supportsDouble(choice.device))
                throw std::runtime_error("OpenCL device '" + deviceName(choice.device) +
                                         "' has no double precision (cl_khr_fp64); use -precision single");
            return std::make_unique<OpenClBackend<double>>(choice, constants, features, log);
        }
        return std::make_unique<OpenClBackend<float>>(choice, constants, features, log);
    } catch (const cl::Error& e) {
        throw std::runtime_error(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) +
                                 ")");
    }
}

}  // namespace mps
