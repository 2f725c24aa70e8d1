# SPDX-License-Identifier: Apache-2.0
# The `noisefarm` Python module (pybind11, NumPy arrays): devices, sample, render_image, render.
set(NOISEFARM_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Where the Python module installs, under the prefix (Debian's layout by default)")
file(RELATIVE_PATH library_from_module /root/${NOISEFARM_PYTHON_DIR} /root/${CMAKE_INSTALL_LIBDIR})

pybind11_add_module(noisefarm_python MODULE noisefarm_module.cpp)
set_target_properties(noisefarm_python PROPERTIES
  OUTPUT_NAME noisefarm
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  INSTALL_RPATH $ORIGIN/${library_from_module})
target_link_libraries(noisefarm_python PRIVATE noisefarm::runtime noisefarm_warnings fmt::fmt)
install(TARGETS noisefarm_python LIBRARY DESTINATION ${NOISEFARM_PYTHON_DIR})
