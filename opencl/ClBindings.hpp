#pragma once
// The OpenCL C++ bindings: the one file that includes them (inside opencl/
// only), pinned to OpenCL 1.2 (Debian 12's header fails to compile with
// minimum 120 and target 300). OpenClBackend.hpp is the backend's header
// without OpenCL types.

#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#define CL_HPP_TARGET_OPENCL_VERSION 120
#define CL_HPP_ENABLE_EXCEPTIONS

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
#include <CL/opencl.hpp>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
