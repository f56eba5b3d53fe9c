#!/usr/bin/env bash
# Installs the Debian 12 packages BTView builds with. Idempotent: a second run only checks.
set -euo pipefail
packages=(cmake ninja-build ccache g++ pkg-config libeigen3-dev zlib1g-dev libcli11-dev
          libdcmtk-dev libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev libomp-14-dev
          libglm-dev libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libpng-dev
          qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6opengl6-dev libgl-dev
          libvtk9-dev qt6-translations-l10n xvfb xauth lintian desktop-file-utils appstream dpkg-dev file
          orthanc dicom3tools dcmtk dcm2niix)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
