# experiments: wires everything together, one layer per folder (cmake/Layers.cmake),
# each naming what it builds on:
#   stats, plot, report (base) ; metrics (engine) ; play (strategies, metrics)
#   tournament (play, stats) ; paper (metrics, stats, report) ; tune (tournament,
#   optimizer, plot) ; config (tune) ; kinds (config, paper, report, plot) ;
#   viewer (engine) ; cluster (play: MPI ranks) ; cli (kinds, viewer, cluster)
foreach(part stats metrics play plot report tournament paper tune config kinds viewer
        cluster commands)
  add_subdirectory(${part})
endforeach()
