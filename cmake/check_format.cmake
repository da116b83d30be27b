# Checks that every C and C++ file of the tree is formatted as .clang-format says.
# Run as
#   cmake -DSOURCE=<tree> -DCLANG_FORMAT=<clang-format> -P cmake/check_format.cmake
# The files are git's tracked ones (a tree git does not track: every .h/.cc/.c but build/),
# except the SimuroSot team sources written as their authors would
# (tests/strategies/foreign/simurosot_sources/). Prints each file that differs and how to
# fix it, and fails when one does.
cmake_minimum_required(VERSION 3.25)
if(NOT SOURCE OR NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format was not found when CMake configured: install the Debian "
                      "package clang-format (bash .ci/install-deps.sh does) and re-run cmake")
endif()
execute_process(COMMAND git ls-files -- "*.h" "*.cc" "*.c" WORKING_DIRECTORY ${SOURCE}
                OUTPUT_VARIABLE listed RESULT_VARIABLE git_rc ERROR_QUIET)
if(git_rc EQUAL 0 AND NOT listed STREQUAL "")
  string(REPLACE "\n" ";" files "${listed}")
else()  # not a checkout (or a folder git ignores): every source file under it
  file(GLOB_RECURSE files RELATIVE ${SOURCE} ${SOURCE}/*.h ${SOURCE}/*.cc ${SOURCE}/*.c)
  list(FILTER files EXCLUDE REGEX "(^|/)(build|node_modules)/")
endif()
list(FILTER files EXCLUDE REGEX "simurosot_sources/")
list(FILTER files EXCLUDE REGEX "^$")
# One run over every file; its errors name the files that differ.
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${files} WORKING_DIRECTORY ${SOURCE}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE errors)
set(differ "")
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "[^\n:]+:[0-9]+:[0-9]+: error" hits "${errors}")
  foreach(hit IN LISTS hits)
    string(REGEX REPLACE ":[0-9]+:[0-9]+: error$" "" f "${hit}")
    list(APPEND differ ${f})
  endforeach()
  list(REMOVE_DUPLICATES differ)
  if(NOT differ)
    message(FATAL_ERROR "clang-format failed:\n${errors}")
  endif()
endif()
list(LENGTH files n)
list(LENGTH differ bad)
if(bad GREATER 0)
  string(REPLACE ";" "\n  " shown "${differ}")
  message(FATAL_ERROR "${bad} of ${n} files differ from .clang-format:\n  ${shown}\n"
                      "format them with: clang-format -i FILE...")
endif()
message("format: every one of ${n} files is formatted as .clang-format says")
