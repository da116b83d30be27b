# Tools pitchlab's build does not build (each folder's README.md says how to build and run
# it), declared for the include test only, as strategies/examples is, so that no folder of
# code escapes it (cmake/Layers.cmake). They include no pitchlab header.
pitchlab_layer_check(pitchlab_tools DIRS tools)
