#!/usr/bin/env bash
# Installs the Debian 12 packages ikbench needs that are not installed yet.
# Idempotent; prints nothing when everything is present. Needs root (or sudo) only to install.
set -euo pipefail

# libqhull-dev: Debian's mujocoConfig.cmake lists /usr/include/libqhull_r as an include dir.
# libconsole-bridge-dev: sim/src/urdf_robot.cpp catches urdfdom's error messages (console_bridge).
# nlohmann-json3-dev: bench.json (bench/suite).
packages=(
  build-essential cmake pkg-config
  libmujoco-dev libqhull-dev libeigen3-dev liburdfdom-dev libconsole-bridge-dev libcli11-dev libyaml-cpp-dev
  libgtest-dev libbenchmark-dev liborocos-kdl-dev libkdl-parser-dev nlohmann-json3-dev
)
# Optional groups, requested by later stages (plots, renders, regression tools).
[[ "${IKB_WITH_REPORT:-1}" == 1 ]] && packages+=(libosmesa6-dev zlib1g-dev python3-matplotlib python3-yaml ffmpeg chromium)
[[ "${IKB_WITH_PERF:-1}" == 1 ]] && packages+=(valgrind libbenchmark-tools python3-scipy)
# Fuzzing the parsers (scripts/fuzz.sh, the fuzz preset): clang-14 with libFuzzer.
[[ "${IKB_WITH_FUZZ:-1}" == 1 ]] && packages+=(clang-14 libfuzzer-14-dev libclang-rt-14-dev)
# A single-node Slurm cluster for the `slurm` ctest (scripts/slurm-local.sh): munge + slurmctld + slurmd.
[[ "${IKB_WITH_SLURM:-1}" == 1 ]] && packages+=(slurm-wlm munge)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
((${#missing[@]})) || exit 0

sudo=()
[[ $(id -u) -eq 0 ]] || sudo=(sudo)
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq >/dev/null
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
