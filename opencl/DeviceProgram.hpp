#pragma once
// An OpenCL queue and program for a device, with the program's functions by
// name and a launch helper: run("name", items, args...) sets the arguments in
// order and launches max(1, ceil(items / workGroup)) work-groups, so an empty
// state still makes a valid launch (inside opencl/ only). The
// context and the built program are shared by every DeviceProgram of the
// process with the same device, sources and options.

#include <algorithm>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ClBindings.hpp"
#include "LaunchProfile.hpp"

namespace mps {

// The arguments GRID_PARAMS of grid.cl, passed to run() as one.
template <class Real>
struct GridArgs {
    Real x, y, z, cellSize;
    cl_int nx, ny, nz;
    cl::Buffer cellStart;
    cl::Buffer nearCount, nearList;  // numberDensity's lists on CPU devices (NEAR_CAPACITY of grid.cl)
};

class DeviceProgram {
  public:
    DeviceProgram(const cl::Device& device, const std::vector<std::string>& sources,
                  const std::string& options, std::size_t workGroup);
    ~DeviceProgram();  // prints the launch profile, where one was asked for
    DeviceProgram(const DeviceProgram&) = delete;
    DeviceProgram& operator=(const DeviceProgram&) = delete;

    template <class... Args>
    void run(const char* function, std::size_t items, const Args&... args) {
        runInGroupsOf(workGroup, function, items, args...);
    }
    // The same in work-groups of `group` work-items (a function built for that size, as fillRows for FILL_GROUP).
    template <class... Args>
    void runInGroupsOf(std::size_t group, const char* function, std::size_t items, const Args&... args) {
        cl::Kernel& k = functionNamed(function);
        setArgs(k, 0, args...);
        const std::size_t groups = std::max<std::size_t>(1, (items + group - 1) / group);
        if (!profile_) {
            queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(groups * group), cl::NDRange(group));
            return;
        }
        cl::Event launch;
        queue.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(groups * group), cl::NDRange(group), nullptr,
                                   &launch);
        profile_->add(function, launch, queue);
    }

    // A device buffer of `count` elements of T (at least one, so it is never null).
    template <class T>
    cl::Buffer buffer(std::size_t count) const {
        return cl::Buffer(context, CL_MEM_READ_WRITE, std::max<std::size_t>(1, count) * sizeof(T));
    }
    template <class T>
    void write(cl::Buffer& to, const std::vector<T>& values) {
        if (!values.empty())
            queue.enqueueWriteBuffer(to, CL_TRUE, 0, values.size() * sizeof(T), values.data());
    }
    template <class T>
    std::vector<T> read(const cl::Buffer& from, std::size_t count) {
        std::vector<T> values(count);
        if (count > 0) queue.enqueueReadBuffer(from, CL_TRUE, 0, count * sizeof(T), values.data());
        return values;
    }
    template <class T>
    void fill(cl::Buffer& b, T value, std::size_t count) {
        if (count > 0) queue.enqueueFillBuffer(b, value, 0, count * sizeof(T));
    }

    std::size_t groupsFor(std::size_t items) const {
        return std::max<std::size_t>(1, (items + workGroup - 1) / workGroup);
    }
    // The partial results of a reduction over `items`: one per work-group, or one per work-item on CPU devices
    // (PARTIAL_PER_ITEM), where the host or one work-item adds them.
    std::size_t partialsFor(std::size_t items) const {
        return partialPerItem ? groupsFor(items) * workGroup : groupsFor(items);
    }

    cl::Device device;
    cl::Context context;
    cl::CommandQueue queue;
    cl::Program program;
    std::string options;      // the build options it was compiled with
    std::size_t workGroup;
    bool partialPerItem;      // built with PARTIAL_PER_ITEM, the layout for CPU devices (ProgramOptions.cpp)
    std::size_t rowLanes;     // work-items to a matrix row (ROW_LANES of the build options)
    std::size_t fillGroup;    // fillRows's work-group (FILL_GROUP of the build options; workGroup without it)
    std::size_t oneGroup;     // the one-work-group launches' (ONE_GROUP; workGroup without it)
    std::size_t cellBlock;    // GPUs: the work-items of a level-1 cell in multigridFirstStencils (CELL_BLOCK)
    bool columnOrder;         // COLUMN_ORDER: the cells' particles by the column's axis (grid.cl)
    std::size_t nearCapacity; // NEAR_CAPACITY of the build options: 0, no lists of near particles
    std::size_t nearBlock;    // NEAR_BLOCK: the lists lie in blocks of this many particles
    double buildSeconds = 0;  // 0 where the program was already built in this process

  private:
    cl::Kernel& functionNamed(const char* name);
    template <class T>
    static cl_uint setArg(cl::Kernel& k, cl_uint index, const T& value) {
        k.setArg(index, value);
        return index + 1;
    }
    template <class Real>
    static cl_uint setArg(cl::Kernel& k, cl_uint index, const GridArgs<Real>& g) {
        for (Real v : {g.x, g.y, g.z, g.cellSize}) k.setArg(index++, v);
        for (cl_int v : {g.nx, g.ny, g.nz}) k.setArg(index++, v);
        k.setArg(index++, g.cellStart);
        k.setArg(index++, g.nearCount);
        k.setArg(index++, g.nearList);
        return index;
    }
    static void setArgs(cl::Kernel&, cl_uint) {}
    template <class First, class... Rest>
    static void setArgs(cl::Kernel& k, cl_uint index, const First& first, const Rest&... rest) {
        setArgs(k, setArg(k, index, first), rest...);
    }

    std::map<std::string, cl::Kernel> functions_;
    std::unique_ptr<LaunchProfile> profile_;  // LaunchProfile::requested() only
};

}  // namespace mps
