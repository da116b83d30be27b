# Every third-party dependency is a Debian 12 package; each is found here once, with a
# message naming the package to install when it is missing (.ci/install-deps.sh
# installs all of them).
function(pitchlab_require name package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR
      "pitchlab needs ${name} (Debian package '${package}'). "
      "Install it with: apt-get install ${package}   (or run: bash .ci/install-deps.sh)")
  endif()
endfunction()

pitchlab_require(box2d libbox2d-dev)              # physics (engine/)
pitchlab_require(Eigen3 libeigen3-dev)            # linear algebra for CMA-ES (optimizer/)
pitchlab_require(TBB libtbb-dev)                  # parallel games (experiments/)
pitchlab_require(nlohmann_json nlohmann-json3-dev) # JSON output, replays' JSONL export
pitchlab_require(CLI11 libcli11-dev)              # the pitchlab command line
pitchlab_require(fmt libfmt-dev)                  # formatted tables and messages
pitchlab_require(tomlplusplus libtomlplusplus-dev) # experiment configs, parameter files
pitchlab_require(ZLIB zlib1g-dev)                 # compressed game streams (games.jsonl.gz)

# Open MPI (Debian 'libopenmpi-dev', 'openmpi-bin'), optional: `mpirun -np N pitchlab ...`
# spreads a run's games over ranks (experiments/run/mpi/). On when found; without it the
# build runs on one machine, as `pitchlab --version` says.
option(PITCHLAB_MPI "Run games across MPI ranks when launched by mpirun/srun" ON)
set(PITCHLAB_HAVE_MPI OFF)
if(PITCHLAB_MPI)
  find_package(MPI QUIET COMPONENTS C)
  if(MPI_C_FOUND)
    set(PITCHLAB_HAVE_MPI ON)
  endif()
endif()
if(PITCHLAB_HAVE_MPI)
  message(STATUS "pitchlab: MPI ${MPI_C_VERSION} found: runs spread over mpirun/srun ranks")
else()
  message(STATUS "pitchlab: built without MPI (PITCHLAB_MPI=${PITCHLAB_MPI}; Debian "
                 "package libopenmpi-dev): runs use one machine")
endif()

# NLopt's C++ API (nlopt.hpp) lives in the nlopt_cxx flavour of the package.
find_package(NLopt CONFIG QUIET PATHS /usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx
             /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
if(NOT NLopt_FOUND)
  find_package(NLopt CONFIG QUIET)
endif()
if(NOT NLopt_FOUND)
  message(FATAL_ERROR "pitchlab needs NLopt's C++ API (Debian package 'libnlopt-cxx-dev'). "
                      "Install it with: apt-get install libnlopt-cxx-dev")
endif()
if(TARGET NLopt::nlopt_cxx)
  set(PITCHLAB_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  set(PITCHLAB_NLOPT_TARGET NLopt::nlopt)
endif()

if(PITCHLAB_BUILD_TESTS)
  pitchlab_require(GTest libgtest-dev)            # unit and end-to-end tests
endif()
if(PITCHLAB_BUILD_BENCHMARKS)
  pitchlab_require(benchmark libbenchmark-dev)    # speed figures (tests/benchmarks)
endif()
