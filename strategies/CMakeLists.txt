# strategies: everything that plays. Each strategy registers itself by name in its own
# .cc file; the library is linked whole (WHOLE_ARCHIVE) so the linker cannot drop those
# self-registration objects (the trap OpenSpiel avoids with OBJECT libraries).
pitchlab_layer(pitchlab_strategies WHOLE_ARCHIVE
               DIRS strategies strategies/skills strategies/principle strategies/baselines
                    strategies/simurosot strategies/simurosot_default
                    strategies/teams
               EXCLUDE "/team_host_main\\.cc$"
               LAYERS pitchlab_engine pitchlab_base
               LIBS tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS})

# pitchlab-team-host: runs one SimuroSot library per process (strategies/simurosot/
# host_protocol.h), beside `pitchlab` in the build folder and when installed, where
# the loader looks for it. It links nothing of pitchlab, so its memory limit is spent
# on the library.
add_executable(pitchlab-team-host ${CMAKE_CURRENT_SOURCE_DIR}/simurosot/team_host_main.cc
                                  ${CMAKE_CURRENT_SOURCE_DIR}/simurosot/library_entry.cc)
target_include_directories(pitchlab-team-host PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pitchlab-team-host PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(pitchlab-team-host PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Whatever plays SimuroSot libraries needs the host built.
add_dependencies(pitchlab_strategies pitchlab-team-host)
install(TARGETS pitchlab-team-host RUNTIME DESTINATION bin)

# The SDK: what a team built outside pitchlab links (strategies/plugin_sdk.h; the guide:
# strategies/README.md). A small static library of position-independent code, so that
# it can go into a team's .so: parameter tables and values, spec text, the library
# description format, the field's geometry. Installed with the headers and a CMake
# package (cmake/pitchlabConfig.cmake.in): find_package(pitchlab) gives pitchlab::sdk.
add_library(pitchlab_sdk STATIC
            ${PROJECT_SOURCE_DIR}/strategies/params.cc
            ${PROJECT_SOURCE_DIR}/strategies/spec.cc
            ${PROJECT_SOURCE_DIR}/strategies/simurosot/library_description.cc
            ${PROJECT_SOURCE_DIR}/engine/base/suggest.cc
            ${PROJECT_SOURCE_DIR}/engine/base/number_format.cc
            ${PROJECT_SOURCE_DIR}/engine/field_geometry.cc)
set_target_properties(pitchlab_sdk PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME sdk)
target_compile_features(pitchlab_sdk PUBLIC cxx_std_20)
target_include_directories(pitchlab_sdk PUBLIC
                           $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/pitchlab>)
# Statics of inline functions and templates stay private to each copy of a team
# library loaded into one process (isolate=none; strategies/simurosot/README.md).
target_compile_options(pitchlab_sdk INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-fno-gnu-unique>)
add_library(pitchlab::sdk ALIAS pitchlab_sdk)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS pitchlab_sdk EXPORT pitchlabTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir engine engine/base strategies strategies/simurosot strategies/simurosot/sdk)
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
