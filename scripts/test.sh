#!/usr/bin/env bash
# Installs the dependencies, builds (release preset) and runs the default test suite
# (ctest without the `long` label). This is the README's test command and CI's.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(bash scripts/cpu-count.sh)
# Tests that use OpenMP threads share the CPUs with other tests: let idle threads
# sleep instead of spinning, and never start more threads than there are CPUs.
export OMP_WAIT_POLICY=PASSIVE
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-$jobs}"
cmake --preset release -G Ninja > /dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs" "$@"
