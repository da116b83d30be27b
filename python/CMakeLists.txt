# python: the Python package `pitchlab` (cmake/Python.cmake decides whether it is built).
#   python/*.cc          the environment's engine side, a layer like any other
#   python/bindings/     the pybind11 module pitchlab._pitchlab
#   python/pitchlab/     the package's pure-Python part
# In the build tree the package is <build>/python/pitchlab (PYTHONPATH=<build>/python);
# `cmake --install` puts it in PITCHLAB_PYTHON_INSTALL_DIR under the prefix.
set(python_layers pitchlab_experiment_kinds pitchlab_run pitchlab_strategies pitchlab_engine
                  pitchlab_base)
if(NOT PITCHLAB_PYTHON)
  # Not built in this tree (cmake/Python.cmake says why; the sanitizer preset turns it
  # off), but its code keeps its layer: the include test still covers python/.
  pitchlab_layer_check(pitchlab_python DIRS python LAYERS ${python_layers})
  return()
endif()
pitchlab_layer(pitchlab_python DIRS python LAYERS ${python_layers} LIBS TBB::tbb)

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cc)
pybind11_add_module(_pitchlab MODULE NO_EXTRAS ${binding_sources})
target_link_libraries(_pitchlab PRIVATE pitchlab_python)
# pybind11's and Python's headers come in as system headers (pybind11::headers), so
# -Wpedantic -Werror apply to our code only. NO_EXTRAS: no LTO and no stripping; the
# module is compiled as the libraries are.
set_target_properties(_pitchlab PROPERTIES
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/pitchlab)

# The pure-Python part beside the module (copied again when a file changes).
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pitchlab/*.py)
foreach(f IN LISTS package_files)
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/pitchlab/${n} COPYONLY)
endforeach()

set(PITCHLAB_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the pitchlab package (under the prefix)")
install(TARGETS _pitchlab LIBRARY DESTINATION ${PITCHLAB_PYTHON_INSTALL_DIR}/pitchlab)
install(FILES ${package_files} DESTINATION ${PITCHLAB_PYTHON_INSTALL_DIR}/pitchlab)
