# SPDX-License-Identifier: Apache-2.0
# A CPack post-build script: CPack 3.25 gives a package holding a shared library postinst and
# postrm scripts that call ldconfig, which Debian replaced by dpkg's trigger (lintian warns:
# maintscript-calls-ldconfig). The library's package carries the trigger (cmake/debian/triggers),
# so it is repacked without those scripts.
foreach(package IN LISTS CPACK_PACKAGE_FILES)
  if(NOT package MATCHES "/libnoisefarm[0-9.]+_[^/]*\\.deb$")
    continue()
  endif()
  set(tree ${CPACK_TOPLEVEL_DIRECTORY}/repacked)
  file(REMOVE_RECURSE ${tree})
  execute_process(COMMAND dpkg-deb --raw-extract ${package} ${tree} COMMAND_ERROR_IS_FATAL ANY)
  file(REMOVE ${tree}/DEBIAN/postinst ${tree}/DEBIAN/postrm)
  execute_process(COMMAND dpkg-deb --root-owner-group --build ${tree} ${package}
                  OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
  file(REMOVE_RECURSE ${tree})
endforeach()
