# An out-of-tree pitchlab team: builds keeper_striker.so against an installed pitchlab,
#
#   cmake --install build/release --prefix /opt/pitchlab
#   cmake -S strategies/examples/keeper_striker -B /tmp/ks -DCMAKE_PREFIX_PATH=/opt/pitchlab
#   cmake --build /tmp/ks
#   pitchlab check --strategy 'plugin(lib=/tmp/ks/keeper_striker.so)'
#
# (strategies/README.md, "Write your own strategy").
cmake_minimum_required(VERSION 3.25)
project(keeper_striker LANGUAGES CXX)

find_package(pitchlab 0.1 REQUIRED)

add_library(keeper_striker MODULE keeper_striker.cc)
target_link_libraries(keeper_striker PRIVATE pitchlab::sdk)
# Loaded by path, named by its file: no "lib" prefix.
set_target_properties(keeper_striker PROPERTIES PREFIX "")
