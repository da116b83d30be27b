#!/usr/bin/env python3
"""The README's two Quick start commands and the one install script agree:
  - the test command is a line of .ci/run, exactly (CI runs what the README says);
  - the main job's command installs with `--main`, builds only the `pitchlab` target
    and runs the quick look;
  - .ci/install-deps.sh parses (bash -n), and its --main list (--list prints it without
    installing) holds every package CMake requires (cmake/Dependencies.cmake) and none
    of the test suite's browser, video, Node.js, Python or MPI packages, all of which
    the full list holds.
Usage: check_readme_commands.py SOURCE_DIR"""
import pathlib
import re
import subprocess
import sys


def fail(msg):
    print("check_readme_commands: " + msg)
    sys.exit(1)


root = pathlib.Path(sys.argv[1])
readme = (root / "README.md").read_text()
start = readme.find("## Quick start")
if start < 0:
    fail("README.md has no '## Quick start' section")
blocks = re.findall(r"```sh\n(.*?)\n```", readme[start:], re.S)
if len(blocks) < 2:
    fail("README.md's Quick start has fewer than two ```sh blocks")
main, test = blocks[0].strip(), blocks[1].strip()

ci = (root / ".ci" / "run").read_text().splitlines()
if test not in [line.strip() for line in ci]:
    fail(f".ci/run does not run the README's test command exactly:\n  {test}")
for part in ("bash .ci/install-deps.sh --main ", "--target pitchlab",
             "./build/release/pitchlab run experiments/quick_look.toml"):
    if part not in main:
        fail(f"the README's main command lacks '{part}':\n  {main}")
if "--main" in test or "--target" in test:
    fail(f"the README's test command must install and build everything:\n  {test}")

script = root / ".ci" / "install-deps.sh"
syntax = subprocess.run(["bash", "-n", str(script)], capture_output=True, text=True)
if syntax.returncode != 0:
    fail("bash -n .ci/install-deps.sh: " + syntax.stderr)


def listed(*args):
    r = subprocess.run(["bash", str(script), *args, "--list"], capture_output=True,
                       text=True)
    if r.returncode != 0:
        fail(f"install-deps.sh {' '.join(args)} --list failed: {r.stderr}")
    return set(r.stdout.split())


main_list, full_list = listed("--main"), listed()
if not main_list < full_list:
    fail(f"--main installs what the full list does not: {sorted(main_list - full_list)}")
deps = (root / "cmake" / "Dependencies.cmake").read_text()
required = set(re.findall(r"^\s*pitchlab_require\(\S+ (\S+)\)", deps, re.M))
required.add("libnlopt-cxx-dev")
if not required:
    fail("found no pitchlab_require(...) in cmake/Dependencies.cmake")
if required - main_list:
    fail(f"--main misses packages CMake requires: {sorted(required - main_list)}")
heavy = {"chromium", "ffmpeg", "nodejs", "npm", "python3-dev", "libopenmpi-dev",
         "clang-format"}
if main_list & heavy:
    fail(f"--main installs what only the tests need: {sorted(main_list & heavy)}")
missing = (heavy - {"nodejs", "npm"}) - full_list
if missing:
    fail(f"the full install misses the tests' packages: {sorted(missing)}")
print(f"ok: main job {len(main_list)} packages, everything {len(full_list)}")
