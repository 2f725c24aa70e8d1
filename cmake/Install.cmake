# SPDX-License-Identifier: Apache-2.0
# What `cmake --install` puts under the prefix, in the four components that CPack makes the four
# Debian packages of, as Debian splits a library:
#   Tool (noisefarm): bin/noisefarm, share/man/man1/noisefarm.1.gz, the bash completion;
#   Library (libnoisefarm0.1, after its SONAME): lib/libnoisefarm.so.0.1*;
#   Development (libnoisefarm-dev): include/noisefarm/*.h, the libnoisefarm.so link,
#     lib/cmake/noisefarm/ (find_package(noisefarm) -> noisefarm::noisefarm), lib/pkgconfig/;
#   Python (python3-noisefarm): the noisefarm package, where the prefix's Python finds it
#     (python/CMakeLists.txt).
# Each has share/doc/PACKAGE/ with the licence, Debian's copyright file and the changelog.
include(CMakePackageConfigHelpers)

set(noisefarm_packages Tool noisefarm Library libnoisefarm${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                       Development libnoisefarm-dev)
if(NOISEFARM_BUILD_PYTHON)
  list(APPEND noisefarm_packages Python python3-noisefarm)
endif()

# The changelog as Debian's policy wants it in every package: gzip -9n (no name, no time).
set(changelog ${PROJECT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${changelog}
                   COMMAND gzip -9nc ${PROJECT_SOURCE_DIR}/cmake/debian/changelog > ${changelog}
                   DEPENDS ${PROJECT_SOURCE_DIR}/cmake/debian/changelog VERBATIM)
add_custom_target(noisefarm_changelog ALL DEPENDS ${changelog})
while(noisefarm_packages)
  list(POP_FRONT noisefarm_packages component package)
  install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/cmake/debian/copyright
                ${changelog}
          DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/${package} COMPONENT ${component})
  string(TOUPPER ${component} upper)
  set(CPACK_DEBIAN_${upper}_PACKAGE_NAME ${package})
endwhile()

install(TARGETS noisefarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Tool)
install(FILES ${PROJECT_BINARY_DIR}/cli/noisefarm.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
        COMPONENT Tool)
install(FILES ${PROJECT_BINARY_DIR}/cli/noisefarm.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME noisefarm
        COMPONENT Tool)
install(TARGETS noisefarm_runtime EXPORT noisefarmTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Library
                NAMELINK_COMPONENT Development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/noisefarm
        ${PROJECT_BINARY_DIR}/runtime/include/noisefarm
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development
        FILES_MATCHING PATTERN "*.h")

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/noisefarm)
install(EXPORT noisefarmTargets NAMESPACE noisefarm:: DESTINATION ${config_dir}
        COMPONENT Development)
configure_package_config_file(cmake/noisefarmConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/noisefarmConfig.cmake
                              INSTALL_DESTINATION ${config_dir})
# 0.x: a newer minor version may break what an older one offered.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/noisefarmConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/noisefarmConfig.cmake
              ${PROJECT_BINARY_DIR}/noisefarmConfigVersion.cmake
        DESTINATION ${config_dir} COMPONENT Development)

# The prefix relative to the .pc file, so the file holds wherever the tree is installed.
file(RELATIVE_PATH NOISEFARM_PC_PREFIX /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
configure_file(cmake/noisefarm.pc.in ${PROJECT_BINARY_DIR}/noisefarm.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/noisefarm.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
        COMPONENT Development)

# The Debian packages, one a component. Library dependencies come from dpkg-shlibdeps (the
# exact Debian 12 packages the binaries link) and the library's shlibs file; the others depend
# on this version of the library. An OpenCL driver is recommended rather than required, since a
# GPU vendor's ICD serves as well as PoCL; ffmpeg makes the GIF and MP4 previews.
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL Tool Library Development)
set(CPACK_PACKAGE_NAME noisefarm)
set(CPACK_PACKAGE_VENDOR "noisefarm maintainers")
set(CPACK_PACKAGE_CONTACT
    "noisefarm maintainers <maintainers@users.noreply.noisefarm.example>")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps runs in each component's staging folder: the library is in its sibling's.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ../Library/usr/${CMAKE_INSTALL_LIBDIR})
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
set(CPACK_STRIP_FILES ON)  # as Debian ships binaries; debug builds keep theirs in the tree
# Each component's description: its summary line, then this, then what the package holds (CPack
# indents the lines as a control file wants them).
set(description_tail
    "\nEvery classic noise type of procedural texturing as OpenCL kernels,\nfractals, materials \
and animated fire, rendered as OpenEXR frame\nsequences on every OpenCL device of a machine at \
once and on render\nfarms.\n.\n")

set(CPACK_COMPONENT_TOOL_DEPENDS Library)
set(CPACK_DEBIAN_TOOL_PACKAGE_RECOMMENDS "pocl-opencl-icd | opencl-icd")
set(CPACK_DEBIAN_TOOL_PACKAGE_SUGGESTS "ffmpeg")
set(CPACK_COMPONENT_TOOL_DESCRIPTION
    "procedural noise and turbulence on every OpenCL device${description_tail}This package \
holds the noisefarm command: render, validate,\nsample, analyze and farm (Slurm) jobs.")

set(CPACK_DEBIAN_LIBRARY_PACKAGE_SECTION libs)
# Only the library has a SONAME, so only its package gets a shlibs file.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_LIBRARY_PACKAGE_RECOMMENDS "pocl-opencl-icd | opencl-icd")
# ldconfig runs through dpkg's trigger, not from maintainer scripts of CPack's making.
set(CPACK_DEBIAN_LIBRARY_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/cmake/debian/triggers)
set(CPACK_POST_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/debian/drop_ldconfig_calls.cmake)
set(CPACK_COMPONENT_LIBRARY_DESCRIPTION
    "procedural noise and turbulence on OpenCL devices - library${description_tail}This \
package holds libnoisefarm, the shared library the\nnoisefarm command and the Python package \
are built on.")

set(CPACK_COMPONENT_DEVELOPMENT_DEPENDS Library)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "procedural noise and turbulence on OpenCL devices - development files${description_tail}\
This package holds the C++17 headers of libnoisefarm,\nits CMake package (find_package) and \
its pkg-config file.")

if(NOISEFARM_BUILD_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL Python)
  math(EXPR python_next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_COMPONENT_PYTHON_DEPENDS Library)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
      "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< \
${Python3_VERSION_MAJOR}.${python_next_minor}), python3-numpy")
  set(CPACK_COMPONENT_PYTHON_DESCRIPTION
      "procedural noise and turbulence on OpenCL devices - Python 3${description_tail}This \
package holds the noisefarm Python package: noises\nand patterns sampled at NumPy arrays, \
frames as arrays, whole jobs.")
endif()
include(CPack)
