# SPDX-License-Identifier: Apache-2.0
# The `noisefarm` Python package: noisefarm/__init__.py (the API, over NumPy), its type stubs,
# and noisefarm._core (pybind11). The build tree's python/ is importable as it is.
set(NOISEFARM_PYTHON_DIR "" CACHE STRING
    "Where the Python package installs, under the prefix; empty: where the prefix's Python finds \
packages (python/site_dir.py)")
set(package_dir ${PROJECT_BINARY_DIR}/python/noisefarm)

pybind11_add_module(noisefarm_python MODULE core_module.cpp)
# Site directories lie three folders below the prefix (lib/python3/dist-packages,
# lib/python3.11/site-packages): the package's folder is a fourth.
set(prefix_from_package ../../../..)
if(NOISEFARM_PYTHON_DIR)
  file(RELATIVE_PATH prefix_from_package /root/${NOISEFARM_PYTHON_DIR}/noisefarm /root)
endif()
set_target_properties(noisefarm_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  INSTALL_RPATH $ORIGIN/${prefix_from_package}/${CMAKE_INSTALL_LIBDIR})
target_link_libraries(noisefarm_python PRIVATE noisefarm::runtime noisefarm_warnings fmt::fmt
                                               toml11::toml11)

set(package_files __init__.py _core.pyi py.typed)
foreach(file IN LISTS package_files)
  configure_file(noisefarm/${file} ${package_dir}/${file} COPYONLY)
  list(APPEND installed_files ${package_dir}/${file})
endforeach()

# The site directory is the install-time prefix's (cmake --install --prefix ~/.local puts the
# package in the user site), so it is asked for when installing, of the prefix's own Python
# where the prefix has one (a virtual environment), else of the Python this was built for; the
# destinations below read it then.
install(CODE "
  set(NOISEFARM_SITE_DIR \"${NOISEFARM_PYTHON_DIR}\")
  if(NOT NOISEFARM_SITE_DIR)
    set(python \"${Python3_EXECUTABLE}\")
    if(EXISTS \"\${CMAKE_INSTALL_PREFIX}/bin/python3\")
      set(python \"\${CMAKE_INSTALL_PREFIX}/bin/python3\")
    endif()
    execute_process(COMMAND \"\${python}\" \"${CMAKE_CURRENT_SOURCE_DIR}/site_dir.py\"
                            \"\${CMAKE_INSTALL_PREFIX}\"
                    OUTPUT_VARIABLE NOISEFARM_SITE_DIR OUTPUT_STRIP_TRAILING_WHITESPACE
                    COMMAND_ERROR_IS_FATAL ANY)
  endif()" COMPONENT Python)
install(TARGETS noisefarm_python LIBRARY DESTINATION \${NOISEFARM_SITE_DIR}/noisefarm
        COMPONENT Python)
install(FILES ${installed_files} DESTINATION \${NOISEFARM_SITE_DIR}/noisefarm COMPONENT Python)
