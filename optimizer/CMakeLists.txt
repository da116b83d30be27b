# optimizer: ask/tell search over a normalized box; each algorithm registers itself by
# name (optimizer.h), so the library is linked whole. Knows the base only: no match, no
# strategy (turning a parameter table into a search space lives in experiments/tune/).
pitchlab_layer(pitchlab_optimizer WHOLE_ARCHIVE DIRS optimizer LAYERS pitchlab_base
               LIBS Eigen3::Eigen ${PITCHLAB_NLOPT_TARGET})
