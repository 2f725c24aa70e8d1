// SPDX-License-Identifier: Apache-2.0
// The one place the OpenCL C++ bindings are included, with the version and error settings the
// runtime relies on: OpenCL 1.2 everywhere, and failures as cl::Error exceptions.
#pragma once

#define CL_HPP_TARGET_OPENCL_VERSION 120
#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#define CL_HPP_ENABLE_EXCEPTIONS
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#include <CL/opencl.hpp>
#pragma GCC diagnostic pop

#include <string>
#include <utility>

#include "noisefarm/error.h"

namespace noisefarm::cl_util {

// Runs `body`, turning a cl::Error into a ClError that names the call and `context` (what the
// runtime was doing: "building the program for 0:0", "rendering frame 12 on 0:0").
template <class Body>
decltype(auto) checked(const std::string& context, Body&& body) {
  try {
    return std::forward<Body>(body)();
  } catch (const cl::Error& error) {
    throw ClError(error.err(), error.what(), context);
  }
}

}  // namespace noisefarm::cl_util
