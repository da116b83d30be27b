# The layers are enforced: `layers_includes` fails when any file of code (every folder:
# the libraries, the command line, the viewer, Python, the examples and the tests) is in
# no declared layer or includes a header of a layer it does not declare
# (cmake/Layers.cmake), and `layers_planted_violation` shows that check failing on a copy
# of the tree with forbidden includes and an undeclared folder planted.
add_test(NAME layers_includes
         COMMAND ${CMAKE_COMMAND} -DLAYERS=${PROJECT_BINARY_DIR}/layers.txt
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME layers_planted_violation
         COMMAND ${CMAKE_COMMAND} -DLAYERS=${PROJECT_BINARY_DIR}/layers.txt
                 -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/planted
                 -DCHECKER=${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/planted_violation.cmake)
set_tests_properties(layers_includes layers_planted_violation PROPERTIES LABELS layers)
