#!/bin/bash
# Builds the harness against FIRASim's sources and prints the curves (the committed
# tests/experiments/scripted/fidelity/firasim_curves.csv) on stdout, the table's figures on stderr.
#   tools/firasim_curves/run.sh FIRASIM_GIT WORK [FULL [GAP]] > curves.csv
# FIRASIM_GIT: a git directory of FIRASim holding commit 8933c09; WORK: a scratch folder
# outside this repository, where its sources are extracted and everything is built. Needs
# g++ and ODE's headers and library (Debian: libode-dev).
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 FIRASIM_GIT WORK [FULL [GAP]]" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
git_dir=$1
work=$2
shift 2
commit=8933c09
mkdir -p "$work/firasim" "$work/overlay" "$work/obj"
git -C "$git_dir" archive "$commit" | tar -x -C "$work/firasim"
# FIRASim's headers, but its configwidget.h and graphics.h (Qt, VarTypes, OpenGL) replaced
# by the stand-ins in stubs/: robot.h and physics/ are linked into an overlay folder so
# that their own #include "configwidget.h" does not find FIRASim's beside them.
ln -sfn "$work/firasim/include/physics" "$work/overlay/physics"
ln -sfn "$work/firasim/include/robot.h" "$work/overlay/robot.h"
flags=(-O2 -DdDOUBLE -I"$here/stubs" -I"$work/overlay" -I"$work/overlay/physics")
objs=()
for f in pball pbox pcylinder pfixedbox pground pobject pworld; do
  g++ -std=c++11 "${flags[@]}" -c "$work/firasim/src/physics/$f.cpp" -o "$work/obj/$f.o"
  objs+=("$work/obj/$f.o")
done
g++ -std=c++11 "${flags[@]}" -c "$work/firasim/src/robot.cpp" -o "$work/obj/robot.o"
g++ -std=c++17 -Wall -Wextra "${flags[@]}" "$here/harness.cc" "${objs[@]}" \
  "$work/obj/robot.o" -lode -o "$work/harness"
"$work/harness" "$commit" "$(pkg-config --modversion ode)" "$@"
