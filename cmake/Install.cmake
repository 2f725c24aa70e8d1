# SPDX-License-Identifier: Apache-2.0
# What `cmake --install` puts under the prefix, and the .deb CPack makes of it:
#   bin/noisefarm, share/man/man1/noisefarm.1, share/bash-completion/completions/noisefarm,
#   lib/libnoisefarm.so.*, include/noisefarm/*.h,
#   lib/cmake/noisefarm/ (find_package(noisefarm) -> noisefarm::noisefarm),
#   lib/pkgconfig/noisefarm.pc, share/doc/noisefarm/{LICENSE,copyright} (Apache-2.0).
include(CMakePackageConfigHelpers)

# The licence, and the machine-readable copyright file Debian's policy asks of a package.
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/cmake/debian/copyright
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

install(TARGETS noisefarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_BINARY_DIR}/cli/noisefarm.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_BINARY_DIR}/cli/noisefarm.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME noisefarm)
install(TARGETS noisefarm_runtime EXPORT noisefarmTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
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

# The Debian package: one package with the tool, the library and its headers. Its library
# dependencies come from dpkg-shlibdeps (the exact Debian 12 packages the binaries link);
# an OpenCL driver is recommended rather than required, since a GPU vendor's ICD serves as well
# as PoCL; the Python module wants NumPy. ffmpeg makes the GIF and MP4 previews.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME noisefarm)
set(CPACK_PACKAGE_VENDOR "noisefarm maintainers")
set(CPACK_PACKAGE_CONTACT
    "noisefarm maintainers <maintainers@users.noreply.noisefarm.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # as Debian ships binaries; debug builds keep theirs in the tree
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "pocl-opencl-icd | opencl-icd, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ffmpeg")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "${PROJECT_DESCRIPTION}\n Every classic noise type of procedural texturing as OpenCL kernels,\n fractals, materials and animated fire, rendered as OpenEXR frame\n sequences on every OpenCL device of a machine at once and on render\n farms. Includes libnoisefarm, its headers, CMake and pkg-config files.")
include(CPack)
