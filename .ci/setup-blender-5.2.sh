#!/usr/bin/env bash
# Idempotent: a Debian sid chroot at $SID_ROOT with Debian's Blender 5.2.x (LTS) and what the
# tests need inside it. See shared notes "real-blender.md" for why each package is here;
# python3-matplotlib draws the plots of examples/lecture_figures.py, which tests/test_figures.py runs.
set -euo pipefail
SID_ROOT=${SID_ROOT:-/opt/sid}
PACKAGES="blender xvfb xauth imagemagick python3-numpy python3-scipy python3-pytest python3-pil python3-matplotlib
  libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 libopengl0
  python3-cattr python3-requests python3-zstandard"
STAMP="$SID_ROOT/.shading-lab-ready-$(echo "$PACKAGES" | md5sum | cut -c1-12)"
if [ -f "$STAMP" ]; then
  mountpoint -q "$SID_ROOT/proc" || mount -t proc proc "$SID_ROOT/proc"
  exit 0
fi
if [ "$(id -u)" != 0 ]; then echo "setup-blender-5.2: must run as root (debootstrap, chroot)" >&2; exit 1; fi
export DEBIAN_FRONTEND=noninteractive
if ! command -v debootstrap >/dev/null; then
  apt-get update -qq && apt-get install -y -qq debootstrap >/dev/null
fi
if [ ! -x "$SID_ROOT/usr/bin/apt-get" ]; then
  # A half-made chroot is removed only when nothing is mounted inside it.
  mountpoint -q "$SID_ROOT/proc" && umount "$SID_ROOT/proc"
  if grep -q " $SID_ROOT/" /proc/mounts; then
    echo "setup-blender-5.2: something is still mounted under $SID_ROOT; not removing it" >&2; exit 1
  fi
  rm -rf "$SID_ROOT"
  debootstrap --variant=minbase sid "$SID_ROOT" http://deb.debian.org/debian
fi
mountpoint -q "$SID_ROOT/proc" || mount -t proc proc "$SID_ROOT/proc"
chroot "$SID_ROOT" apt-get -qq -o Acquire::Check-Valid-Until=false update
# shellcheck disable=SC2086
chroot "$SID_ROOT" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
  $PACKAGES >/dev/null
touch "$STAMP"
