#!/usr/bin/env bash
# Install everything hotbed needs on Debian 12 (bookworm): the toolchain and the libraries.
# Run as root (or with sudo). Idempotent. Packages only from Debian's archive.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  g++ cmake make                      # toolchain (a fresh Debian has none)
  libeigen3-dev                       # sparse linear algebra (pressure equation)
  libgsl-dev                          # special functions, quadrature, ODEs (fixed-bed solution)
  libboost-test-dev                   # Boost.Test (test suites)
  libboost-iostreams-dev              # gnuplot-iostream's pipes
  libcli11-dev                        # command line
  libgnuplot-iostream-dev gnuplot-nox # figures (PNG via pngcairo)
  libtomlplusplus-dev                 # scene files
  clang libclang-rt-14-dev            # libFuzzer and sanitizer runtimes (scripts/fuzz.sh, docs/robustness.md)
  liggghts openmpi-bin                # LIGGGHTS 3.8 (with Open MPI) for the interop tests and bench/liggghts (docs/scale-out.md); 27 s to install
  openfoam                            # OpenFOAM v1912 (DPMFoam, blockMesh) for the interop_dpmfoam tests (docs/scale-out.md); 37-43 s to install
)
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}"
echo "hotbed dependencies installed."
