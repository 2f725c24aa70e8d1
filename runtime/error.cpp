// Messages of the runtime's exceptions and the names of OpenCL status codes.
#include "noisefarm/error.h"

#include <fmt/format.h>

#include "cl/cl.h"

namespace noisefarm {

ClError::ClError(int status, const std::string& call, const std::string& context)
    : Error(fmt::format("{}: {} failed with {} ({})", context, call, clStatusName(status), status),
            ExitCode::kRenderFailure),
      status_(status) {}

BuildError::BuildError(const std::string& device, const std::string& options,
                       const std::string& log)
    : Error(fmt::format("the OpenCL program did not build on device {} (options: \"{}\"):\n{}",
                        device, options, log),
            ExitCode::kRenderFailure) {}

JobError::JobError(const std::string& where, const std::string& key, const std::string& message)
    : Error(where.empty() ? fmt::format("{}: {}", key, message)
                          : fmt::format("{}: {}: {}", where, key, message),
            ExitCode::kBadInput),
      where_(where),
      key_(key),
      message_(message) {}

IoError::IoError(const std::string& path, const std::string& what)
    : Error(fmt::format("cannot write '{}': {}", path, what), ExitCode::kOutputFailure) {}

const char* clStatusName(int status) {
  switch (status) {
#define NF_STATUS(name) \
  case name:            \
    return #name;
    NF_STATUS(CL_SUCCESS)
    NF_STATUS(CL_DEVICE_NOT_FOUND)
    NF_STATUS(CL_DEVICE_NOT_AVAILABLE)
    NF_STATUS(CL_COMPILER_NOT_AVAILABLE)
    NF_STATUS(CL_MEM_OBJECT_ALLOCATION_FAILURE)
    NF_STATUS(CL_OUT_OF_RESOURCES)
    NF_STATUS(CL_OUT_OF_HOST_MEMORY)
    NF_STATUS(CL_PROFILING_INFO_NOT_AVAILABLE)
    NF_STATUS(CL_MEM_COPY_OVERLAP)
    NF_STATUS(CL_IMAGE_FORMAT_MISMATCH)
    NF_STATUS(CL_IMAGE_FORMAT_NOT_SUPPORTED)
    NF_STATUS(CL_BUILD_PROGRAM_FAILURE)
    NF_STATUS(CL_MAP_FAILURE)
    NF_STATUS(CL_MISALIGNED_SUB_BUFFER_OFFSET)
    NF_STATUS(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST)
    NF_STATUS(CL_COMPILE_PROGRAM_FAILURE)
    NF_STATUS(CL_LINKER_NOT_AVAILABLE)
    NF_STATUS(CL_LINK_PROGRAM_FAILURE)
    NF_STATUS(CL_DEVICE_PARTITION_FAILED)
    NF_STATUS(CL_KERNEL_ARG_INFO_NOT_AVAILABLE)
    NF_STATUS(CL_INVALID_VALUE)
    NF_STATUS(CL_INVALID_DEVICE_TYPE)
    NF_STATUS(CL_INVALID_PLATFORM)
    NF_STATUS(CL_INVALID_DEVICE)
    NF_STATUS(CL_INVALID_CONTEXT)
    NF_STATUS(CL_INVALID_QUEUE_PROPERTIES)
    NF_STATUS(CL_INVALID_COMMAND_QUEUE)
    NF_STATUS(CL_INVALID_HOST_PTR)
    NF_STATUS(CL_INVALID_MEM_OBJECT)
    NF_STATUS(CL_INVALID_IMAGE_FORMAT_DESCRIPTOR)
    NF_STATUS(CL_INVALID_IMAGE_SIZE)
    NF_STATUS(CL_INVALID_SAMPLER)
    NF_STATUS(CL_INVALID_BINARY)
    NF_STATUS(CL_INVALID_BUILD_OPTIONS)
    NF_STATUS(CL_INVALID_PROGRAM)
    NF_STATUS(CL_INVALID_PROGRAM_EXECUTABLE)
    NF_STATUS(CL_INVALID_KERNEL_NAME)
    NF_STATUS(CL_INVALID_KERNEL_DEFINITION)
    NF_STATUS(CL_INVALID_KERNEL)
    NF_STATUS(CL_INVALID_ARG_INDEX)
    NF_STATUS(CL_INVALID_ARG_VALUE)
    NF_STATUS(CL_INVALID_ARG_SIZE)
    NF_STATUS(CL_INVALID_KERNEL_ARGS)
    NF_STATUS(CL_INVALID_WORK_DIMENSION)
    NF_STATUS(CL_INVALID_WORK_GROUP_SIZE)
    NF_STATUS(CL_INVALID_WORK_ITEM_SIZE)
    NF_STATUS(CL_INVALID_GLOBAL_OFFSET)
    NF_STATUS(CL_INVALID_EVENT_WAIT_LIST)
    NF_STATUS(CL_INVALID_EVENT)
    NF_STATUS(CL_INVALID_OPERATION)
    NF_STATUS(CL_INVALID_GL_OBJECT)
    NF_STATUS(CL_INVALID_BUFFER_SIZE)
    NF_STATUS(CL_INVALID_MIP_LEVEL)
    NF_STATUS(CL_INVALID_GLOBAL_WORK_SIZE)
    NF_STATUS(CL_INVALID_PROPERTY)
    NF_STATUS(CL_INVALID_IMAGE_DESCRIPTOR)
    NF_STATUS(CL_INVALID_COMPILER_OPTIONS)
    NF_STATUS(CL_INVALID_LINKER_OPTIONS)
    NF_STATUS(CL_INVALID_DEVICE_PARTITION_COUNT)
    NF_STATUS(CL_PLATFORM_NOT_FOUND_KHR)
#undef NF_STATUS
    default:
      return "an unknown OpenCL status";
  }
}

}  // namespace noisefarm
