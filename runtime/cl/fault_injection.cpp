// SPDX-License-Identifier: Apache-2.0
// $NOISEFARM_FAULT, parsed once, and the failures it injects.
#include "cl/fault_injection.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>

#include "cl/cl.h"

namespace noisefarm::detail {
namespace {

std::map<std::string, Fault> faultsFromEnvironment() {
  std::map<std::string, Fault> faults;
  const char* text = std::getenv("NOISEFARM_FAULT");
  if (text == nullptr) return faults;
  const std::map<std::string, FaultSite> sites = {
      {"build", FaultSite::kBuild},     {"allocate", FaultSite::kAllocate},
      {"enqueue", FaultSite::kEnqueue}, {"map", FaultSite::kMap},
      {"read", FaultSite::kRead},       {"profile", FaultSite::kProfile}};
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    const std::size_t equals = item.find('=');
    const std::size_t colon = item.rfind(':', equals);
    if (equals == std::string::npos || colon == std::string::npos) continue;
    const std::string id = item.substr(0, colon);
    const std::string kind = item.substr(colon + 1, equals - colon - 1);
    const std::string value = item.substr(equals + 1);
    if (kind == "slow") faults[id].slow = std::max(1.0, std::atof(value.c_str()));
    if (kind == "fail-after") faults[id].fail_after = std::atoll(value.c_str());
    if (kind == "fail-at" && sites.contains(value)) faults[id].fail_at = sites.at(value);
  }
  return faults;
}

}  // namespace

const Fault& faultFor(const std::string& id) {
  static const std::map<std::string, Fault> faults = faultsFromEnvironment();
  static const Fault none;
  const auto it = faults.find(id);
  return it == faults.end() ? none : it->second;
}

void injectFault(const std::string& id, FaultSite site) {
  if (faultFor(id).fail_at != site) return;
  switch (site) {
    case FaultSite::kBuild:
      return;  // Device::Impl::program fails the build itself, with a build log
    case FaultSite::kAllocate:
      throw cl::Error(CL_MEM_OBJECT_ALLOCATION_FAILURE, "clCreateBuffer (injected)");
    case FaultSite::kEnqueue:
      throw cl::Error(CL_OUT_OF_RESOURCES, "clEnqueueNDRangeKernel (injected)");
    case FaultSite::kMap:
      throw cl::Error(CL_MAP_FAILURE, "clEnqueueMapBuffer (injected)");
    case FaultSite::kRead:
      throw cl::Error(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST, "clWaitForEvents (injected)");
    case FaultSite::kProfile:
      throw cl::Error(CL_PROFILING_INFO_NOT_AVAILABLE, "clGetEventProfilingInfo (injected)");
  }
}

}  // namespace noisefarm::detail
