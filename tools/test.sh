#!/usr/bin/env bash
# Runs every test: builds the project (Release) in build/ and runs CTest (unit tests of the engine,
# the fit tool, the Box2D cross-check and the numerics guards).
# Usage: bash tools/test.sh            (BUILD_DIR and CMAKE_ARGS may be set in the environment)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
build=${BUILD_DIR:-build}
# A new tree with Ninja where it is installed (as the workflow's build rule: workflow/rules/common.smk,
# cmake_generator); a tree that exists keeps its generator.
generator=()
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
