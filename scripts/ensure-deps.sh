#!/usr/bin/env bash
# Install the Debian 12 packages frenetkit needs, and only those missing.
# Idempotent: when everything is present it does nothing (no apt, no network).
# Root installs directly; otherwise sudo if there is one; otherwise it prints
# the command to run and fails.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config        # gcc, g++, make; the build
  paraview-dev paraview python3-paraview  # VTK (ParaView's copy), pvpython
  python3-numpy xvfb xauth                # ParaView tests, headless
  libgeographiclib-dev libmuparser-dev    # reference values, expressions
  libexpat1-dev                           # GPX input (frenetkit_gpx)
  valgrind
)
# libvtk9-dev conflicts with ParaView's VTK: installing it removes
# python3-paraview, and installing python3-paraview removes it.
CONFLICTS=(libvtk9-dev)

say() { printf 'ensure-deps: %s\n' "$*"; }
installed() {
  [ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null)" = "install ok installed" ]
}

missing=()
for p in "${PACKAGES[@]}"; do
  installed "$p" || missing+=("$p")
done

for p in "${CONFLICTS[@]}"; do
  if installed "$p"; then
    if [ ${#missing[@]} -gt 0 ]; then
      say "refusing: $p is installed and installing ${missing[*]} would remove it (or break ParaView)."
      say "remove it first: apt-get remove $p"
      exit 1
    fi
    say "warning: $p is installed; it conflicts with ParaView's VTK (python3-paraview). Do not rely on it."
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  say "all ${#PACKAGES[@]} packages present, nothing to do"
  exit 0
fi
say "missing: ${missing[*]}"

if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
elif command -v sudo >/dev/null 2>&1; then
  SUDO=(sudo)
else
  say "not root and no sudo; as root run:"
  say "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}"
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
say "apt-get update"
"${SUDO[@]}" apt-get update -qq
say "apt-get install ${missing[*]}"
# Never let apt resolve a conflict by removing a package (e.g. libvtk9-dev's
# dance with python3-paraview): --no-remove makes that an error instead.
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -qq --no-install-recommends --no-remove "${missing[@]}"

still=()
for p in "${missing[@]}"; do
  installed "$p" || still+=("$p")
done
if [ ${#still[@]} -gt 0 ]; then
  say "still missing after install: ${still[*]}"
  exit 1
fi
say "installed ${#missing[@]} packages"
