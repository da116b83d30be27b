# strategies: everything that plays, one layer per folder, each declared in its folder:
#   core (interface, registry, specs, parameters) <- skills <- principle <- teams;
#   skills <- baselines; core <- foreign (library teams) <- simurosot_default.
# Each team registers itself by name in its own .cc file, so the team layers are linked
# whole (WHOLE_ARCHIVE): the linker cannot drop those self-registration objects (the
# trap OpenSpiel avoids with OBJECT libraries). pitchlab_strategies is every team.
foreach(part core skills principle teams baselines foreign simurosot_default)
  add_subdirectory(${part})
endforeach()
# The examples (a C++ plugin against the SDK, a SimuroSot-style C team) build against
# the SDK's headers only: declared for the include test.
pitchlab_layer_check(pitchlab_examples DIRS strategies/examples LAYERS pitchlab_foreign)
pitchlab_layer_group(pitchlab_strategies
                     LAYERS pitchlab_principle pitchlab_teams pitchlab_baselines
                            pitchlab_foreign pitchlab_simurosot_default
                            pitchlab_skills pitchlab_strategy_core)

# The SDK: what a team built outside pitchlab links (strategies/foreign/plugin/plugin_sdk.h; the guide:
# strategies/README.md). A small static library of position-independent code, so that
# it can go into a team's .so: parameter tables and values, spec text, the library
# description format, numbers from text, the field's geometry. Installed with the headers and a CMake
# package (cmake/pitchlabConfig.cmake.in): find_package(pitchlab) gives pitchlab::sdk.
add_library(pitchlab_sdk STATIC
            ${PROJECT_SOURCE_DIR}/strategies/core/params.cc
            ${PROJECT_SOURCE_DIR}/strategies/core/spec.cc
            ${PROJECT_SOURCE_DIR}/strategies/foreign/library_description.cc
            ${PROJECT_SOURCE_DIR}/base/suggest.cc
            ${PROJECT_SOURCE_DIR}/base/number_format.cc
            ${PROJECT_SOURCE_DIR}/base/parse_number.cc
            ${PROJECT_SOURCE_DIR}/engine/field_geometry.cc)
set_target_properties(pitchlab_sdk PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME sdk)
target_compile_features(pitchlab_sdk PUBLIC cxx_std_20)
# Installed, the headers are PREFIX/include/pitchlab/<path in the tree>: a team includes
# <pitchlab/strategies/foreign/plugin/plugin_sdk.h> (PREFIX/include, as the header says),
# and the SDK's headers include each other by their path in the tree (PREFIX/include/
# pitchlab), as in the build tree.
target_include_directories(pitchlab_sdk PUBLIC
                           $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/pitchlab>
                           $<INSTALL_INTERFACE:include>)
# Statics of inline functions and templates stay private to each copy of a team
# library loaded into one process (isolate=none; strategies/foreign/simurosot/README.md).
target_compile_options(pitchlab_sdk INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-fno-gnu-unique>)
add_library(pitchlab::sdk ALIAS pitchlab_sdk)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS pitchlab_sdk EXPORT pitchlabTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir base engine strategies/core strategies/foreign strategies/foreign/plugin
            strategies/foreign/simurosot strategies/foreign/simurosot/sdk)
  file(GLOB headers ${PROJECT_SOURCE_DIR}/${dir}/*.h)
  install(FILES ${headers} DESTINATION include/pitchlab/${dir})
endforeach()
install(EXPORT pitchlabTargets NAMESPACE pitchlab::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pitchlab)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pitchlabConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/pitchlabConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pitchlab
                              PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pitchlabConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pitchlabConfig.cmake
              ${PROJECT_BINARY_DIR}/pitchlabConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pitchlab)
