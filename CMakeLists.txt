# pitchlab: deterministic robot-soccer match engine, strategies, tuning and experiments.
cmake_minimum_required(VERSION 3.25)
project(pitchlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# -O2, not CMake's default -O3, for Release: the level the golden hashes are pinned to.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "" FORCE)
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "" FORCE)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PITCHLAB_WERROR "Treat warnings as errors (CI)" OFF)
option(PITCHLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PITCHLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PITCHLAB_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(PITCHLAB_BUILD_PYTHON "Build the Python module when pybind11 and Python are found" ON)

# Determinism contract: no FMA contraction, no fast-math, no -march=native anywhere in
# our code. Box2D itself comes prebuilt from Debian, so golden hashes are stored per
# toolchain (compiler, Box2D, glibc, CPU: tests/engine/golden/README.md).
add_compile_options(-ffp-contract=off -fno-fast-math)
add_compile_options(-Wall -Wextra -Wpedantic)
if(PITCHLAB_WERROR)
  add_compile_options(-Werror)
endif()
if(PITCHLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

include(cmake/Dependencies.cmake)
include(cmake/Python.cmake)  # before any target: the module needs PIC everywhere
include(cmake/Layers.cmake)

add_subdirectory(base)
add_subdirectory(engine)
add_subdirectory(strategies)
add_subdirectory(optimizer)
add_subdirectory(experiments)
add_subdirectory(viewer)
add_subdirectory(cli)
add_subdirectory(python)  # declares its layer even where the module is not built
add_subdirectory(tools)  # nothing built: declares the tools' folders for the layer check

if(PITCHLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The declared layers (the tests' folders too), for the include test (tests/layers/).
pitchlab_write_layers(${PROJECT_BINARY_DIR}/layers.txt)
