# MPI runs (experiments/run/mpi/): a tournament, a sweep and a tune under
# `mpirun -np 2` and `-np 3` give every output byte for byte as one process does, and a
# rank killed mid-run is reported and resumed with another number of ranks
# (mpi_identity.sh). Registered only when MPI was found. Open MPI's own libraries leak
# at exit by LeakSanitizer's count: those reports are suppressed (lsan_mpi.supp), ours
# are not.
if(NOT PITCHLAB_HAVE_MPI OR NOT MPIEXEC_EXECUTABLE)
  return()
endif()
set(script ${CMAKE_CURRENT_SOURCE_DIR}/mpi_identity.sh)
# Under the sanitizers: Open MPI's leaks are suppressed by library name, which needs full
# stacks (the slow unwinder: Open MPI is built without frame pointers) and its plugins
# kept loaded until exit (else their frames are "<unknown module>"). Checked with an
# ASan-built MPI program: reports without these settings, none with them.
set(env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mpi.supp:print_suppressions=0"
        "OMPI_MCA_mca_base_component_disable_dlclose=1")
if(PITCHLAB_SANITIZE)
  list(APPEND env "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0")
endif()
foreach(case tournament sweep tune kill_resume)
  foreach(np 2 3)
    if(case STREQUAL "kill_resume" AND np EQUAL 2)
      continue()  # resumes with np - 1 ranks: from 3 to 2
    endif()
    set(name mpi_${case}_np${np})
    set(extra "")
    if(case STREQUAL "tournament" AND np EQUAL 3)
      # A SimuroSot library: its team host is a child process forked by a worker rank.
      set(extra $<TARGET_FILE:simurosot_sample_team>)
    endif()
    add_test(NAME ${name}
             COMMAND bash ${script} $<TARGET_FILE:pitchlab> ${MPIEXEC_EXECUTABLE}
                     ${CMAKE_CURRENT_BINARY_DIR}/${name} ${case} ${np} ${extra})
    set_tests_properties(${name} PROPERTIES LABELS mpi TIMEOUT 180 ENVIRONMENT "${env}"
                         RUN_SERIAL ON)
  endforeach()
endforeach()
