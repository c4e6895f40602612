#!/usr/bin/env bash
# Installs the Debian 12 packages Tumorvis builds, tests and runs with. Nothing else is
# downloaded, at build or at run time.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  qtbase5-dev libqt5opengl5-dev            # Qt 5.15 (widgets, OpenGL, Qt Test)
  fonts-dejavu-core                        # the fonts the screenshot baselines were drawn with
  libvtk9-dev libvtk9-qt-dev               # VTK 9.1 (+ Qt support, built on Qt 5)
  libinsighttoolkit5-dev                   # ITK 5.2
  libdcmtk-dev                             # DCMTK 3.6.7
  libglm-dev libtbb-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth                               # GUI and GL tests under Xvfb + Mesa
  mricron-data                             # the Colin27 T1 the sample study is built from
  libqhull-dev                             # convex hulls for minimum-volume ellipsoids
  libcli11-dev                             # the tumorvis command line (CLI11, header-only)
  dcm2niix elastix time bc                 # benchmark peers (loader, registration), timing
  dicom3tools                              # dciodvfy: conformance test of the DICOM Tumorvis writes
  python3-pydicom                          # real SEG and RTSTRUCT test files (pydicom/data/test_files)
  orthanc                                  # the real PACS the PACS tests start on loopback ports
  pybind11-dev python3-dev python3-numpy   # the tumorvis Python module
  python3-pytest                           # scripted module tests (Testing/Python)
  python3-dask python3-distributed         # cohorts on Dask (python3 -m tumorvis.cohort)
  clang libclang-rt-14-dev                 # the fuzz targets' short run (libFuzzer + clang's sanitizers)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
