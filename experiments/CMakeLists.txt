# experiments: what runs experiments, one layer per folder (cmake/Layers.cmake), each
# naming what it builds on:
#   stats, plot, report (base) ; metrics (engine) ; run (strategies, metrics: the one
#   runner) ; run/mpi (run: MPI ranks) ; tournament (run, stats) ; paper (metrics,
#   stats, report) ; tune (tournament, optimizer, plot) ; config (strategies) ; kinds (config,
#   paper, report, plot) ; check, scripted, bench (run)
# The experiment configs themselves (*.toml) and the scenarios (scenarios/) are data.
foreach(part stats metrics run run/mpi plot report tournament paper tune config kinds check
        scripted bench)
  add_subdirectory(${part})
endforeach()
