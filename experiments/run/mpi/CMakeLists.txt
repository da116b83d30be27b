# cluster: a run's games spread over MPI ranks (`mpirun -np N pitchlab ...`). Rank 0 runs
# the command as always; the other ranks are job servers and its batch runner's
# executor slots (experiments/run/mpi/cluster.h). Built without MPI, it only says so.
pitchlab_layer(pitchlab_run_mpi DIRS experiments/run/mpi
               LAYERS pitchlab_run pitchlab_strategies pitchlab_engine pitchlab_base
               LIBS TBB::tbb fmt::fmt)
if(PITCHLAB_HAVE_MPI)
  target_link_libraries(pitchlab_run_mpi PRIVATE MPI::MPI_C)
  # The C API only: Open MPI's mpi.h would pull in its deprecated C++ bindings.
  target_compile_definitions(pitchlab_run_mpi PRIVATE PITCHLAB_HAVE_MPI=1
                             OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
