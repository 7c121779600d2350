#!/usr/bin/env bash
# System packages the test suite needs: Mesa's EGL/GL (llvmpipe), Xvfb, Qt's xcb libraries.
# `sysdeps.sh run` checks only what the editor needs to run (`make run`): GL and Qt's xcb
# libraries, libxcb-cursor0 among them (without it PyQt6 cannot open a window on X11).
# `sysdeps.sh engines` adds what `make test-engines` needs: Godot 3 (Debian's godot3).
# `sysdeps.sh inkscape` is for `make test-inkscape` and for regenerating tests/fixtures/inkscape
# (tools/make_inkscape_fixtures.py): without dpkg it also checks that the command inkscape is there.
# Installs them with apt-get when run as root; otherwise prints the exact line to run.
set -euo pipefail
packages=(libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 libopengl0 libxkbcommon-x11-0
  libxcb-cursor0 libxcb-icccm4 libxcb-keysyms1 libxcb-shape0 libxcb-render-util0 libxcb-image0
  libxcb-xinerama0 libxcb-randr0 libxcb-xkb1 libfontconfig1 libdbus-1-3 libglib2.0-0)
if [ "${1:-}" != "run" ]; then
  packages+=(xvfb xauth)
fi
if [ "${1:-}" = "engines" ]; then
  packages+=(godot3)
fi
if [ "${1:-}" = "inkscape" ]; then
  packages+=(inkscape)
fi
missing=()
if command -v dpkg-query >/dev/null 2>&1; then
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
else
  command -v Xvfb >/dev/null 2>&1 || { echo "sysdeps: needs Xvfb, Mesa EGL and Qt's xcb libraries (no dpkg here: install them with your package manager)"; exit 1; }
  if [ "${1:-}" = "engines" ]; then
    command -v godot3 >/dev/null 2>&1 || { echo "sysdeps: make test-engines needs Godot 3 as the command godot3 (no dpkg here: install it with your package manager)"; exit 1; }
  fi
  if [ "${1:-}" = "inkscape" ]; then
    command -v inkscape >/dev/null 2>&1 || { echo "sysdeps: make test-inkscape needs the command inkscape (no dpkg here: install it with your package manager)"; exit 1; }
  fi
fi
[ ${#missing[@]} -eq 0 ] && exit 0
line="apt-get install -y ${missing[*]}"
if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then
  echo "sysdeps: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $line -qq >/dev/null
else
  echo "sysdeps: missing system packages; run as root:  sudo $line"
  exit 1
fi
