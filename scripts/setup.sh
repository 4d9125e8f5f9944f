#!/usr/bin/env bash
# Installs dropgrid's build dependencies from Debian packages. Idempotent: packages that are
# already installed are left alone and no network is used when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev          # sparse/dense matrices
  libsuitesparse-dev     # CHOLMOD
  libopenblas-dev        # BLAS for CHOLMOD's supernodal factorization
  libsundials-dev        # CVODE / ARKODE
  libyaml-dev            # model files (libyaml's event parser)
  libspectra-dev         # shift-invert Lanczos eigen-solver
  nlohmann-json3-dev     # JSON result files
  libcli11-dev           # command-line parsing
  gnuplot-nox            # dropgrid plot / report draw with it
  fonts-dejavu-core      # the plots' font
  pybind11-dev python3-dev  # the Python module
  python3-pytest         # its tests
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libopenmpi-dev openmpi-bin  # dropgrid sweep across machines (mpirun -np N)
  chromium python3-vtk9 python3-numpy  # tests: the report renders; the ParaView series reads back
  calculix-ccx           # tests: dropgrid export inp against CalculiX's frequencies
)

bash "$(dirname "$0")/install_missing.sh" setup "${packages[@]}"
