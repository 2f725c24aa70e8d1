# SPDX-License-Identifier: Apache-2.0
# Turns every file under kernels/ into a generated C++ table, so an installed noisefarm needs no
# source tree. noisefarm_embed_kernels(TARGET) adds the generated file to TARGET's sources.
set(NOISEFARM_KERNEL_DIR ${CMAKE_CURRENT_LIST_DIR}/../kernels)
cmake_path(NORMAL_PATH NOISEFARM_KERNEL_DIR)

function(noisefarm_embed_kernels target)
  file(GLOB_RECURSE kernel_files CONFIGURE_DEPENDS
       ${NOISEFARM_KERNEL_DIR}/*.cl ${NOISEFARM_KERNEL_DIR}/*.h)
  list(SORT kernel_files)
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_kernels.cpp)
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -DKERNEL_DIR=${NOISEFARM_KERNEL_DIR} -DOUTPUT=${generated}
            "-DFILES=${kernel_files}" -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedKernelsScript.cmake
    DEPENDS ${kernel_files} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedKernelsScript.cmake
    COMMENT "Embedding the OpenCL kernel sources"
    VERBATIM)
  target_sources(${target} PRIVATE ${generated})
endfunction()
