# The Python module `pitchlab` (python/): built when pybind11 and a Python interpreter
# with its development headers are found (Debian: python3-pybind11 pybind11-dev
# python3-numpy), unless PITCHLAB_BUILD_PYTHON is OFF. Sets PITCHLAB_PYTHON.
#
# The interpreter is Debian's /usr/bin/python3 unless Python3_EXECUTABLE says otherwise:
# the Debian packages (numpy, pandas, pytest, pybind11) install for it, not for a pyenv
# or virtualenv python that may come first on PATH.
#
# Not with PITCHLAB_SANITIZE: a sanitized extension cannot be loaded into an
# unsanitized interpreter (it would need LD_PRELOAD=libasan.so), so the sanitizer build
# leaves the module and its tests out and says so.
#
# Everything the module links is compiled as position-independent code (the static
# layers go into a shared object), with -fno-semantic-interposition so that the
# compiler still inlines as it does for the executables.
set(PITCHLAB_PYTHON OFF)
if(NOT PITCHLAB_BUILD_PYTHON)
  return()
endif()
if(PITCHLAB_SANITIZE)
  message(STATUS "pitchlab: Python module not built under PITCHLAB_SANITIZE "
                 "(a sanitized extension cannot load into an unsanitized python)")
  return()
endif()
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the pitchlab module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  # pybind11's own search must settle on the same interpreter.
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pitchlab: Python module not built (needs Python 3 headers and pybind11: "
                 "apt-get install python3-dev python3-pybind11 pybind11-dev python3-numpy)")
  return()
endif()
set(PITCHLAB_PYTHON ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
message(STATUS "pitchlab: Python module for ${Python3_EXECUTABLE} "
               "(${Python3_VERSION}, pybind11 ${pybind11_VERSION})")
