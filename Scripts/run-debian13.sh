#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Run the README's test command (or COMMAND) on a copy of this tree inside a Debian 13
# (trixie) root made with debootstrap from this machine's own Debian archive, as a new
# user of Debian 13 would: Scripts/setup.sh installs ParaView 5.13 there, builds, and
# the suite runs under Xvfb. Run as root.
#
#   Scripts/run-debian13.sh [--vtk] [--fresh] [--remove] [-- COMMAND ...]
#
#   --vtk     the plain-VTK build instead: Debian 13's libvtk9-dev and python3-vtk9,
#             no ParaView (they conflict with ParaView's packages: a root of its own)
#   --fresh   make the root anew even when a cached one exists
#   --remove  delete the root afterwards
#
# The root is cached in $RBFKNN_ROOT_CACHE (default /var/cache/rbfknn), as
# debian13-paraview or debian13-vtk, so that a second run reuses its packages. /proc,
# /sys and /dev are mounted in it while the command runs and unmounted on every exit.
# The packages debootstrap and apt download are kept in $RBFKNN_ROOT_CACHE/debian13-debs
# (bound on the root's /var/cache/apt/archives), so that a fresh root, of either
# flavour, downloads only what no root before it did.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$top/Scripts/debian-root.sh"

flavor=paraview
fresh=0
remove=0
while [ $# -gt 0 ]; do
  case "$1" in
    --vtk) flavor=vtk ;;
    --fresh) fresh=1 ;;
    --remove) remove=1 ;;
    --) shift; break ;;
    *) echo "usage: $0 [--vtk] [--fresh] [--remove] [-- COMMAND ...]" >&2; exit 2 ;;
  esac
  shift
done
command=("$@")
if [ ${#command[@]} -eq 0 ]; then
  command=(./Scripts/run-tests.sh)
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "run-debian13: run as root (debootstrap, chroot and mount need it)" >&2
  exit 2
fi

cache=$(realpath -m "${RBFKNN_ROOT_CACHE:-/var/cache/rbfknn}") # debootstrap wants it absolute
root="$cache/debian13-$flavor"
debs="$cache/debian13-debs"
trap 'rbfknn_root_unmount "$root"' EXIT
rbfknn_root_unmount "$root"
if [ "$fresh" -eq 1 ]; then
  rbfknn_root_remove "$root"
fi
if [ ! -x "$root/bin/bash" ]; then
  start=$SECONDS
  rbfknn_root_make "$root" trixie "$debs"
  echo "run-debian13: root made in $((SECONDS - start)) s"
fi

# The tree as git sees it (tracked and untracked files, not ignored ones), or the
# whole folder outside a checkout.
src="$root/src/rbfknn"
rm -rf --one-file-system "$src"
mkdir -p "$src"
if git -C "$top" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  (cd "$top" && git ls-files -z -co --exclude-standard | tar --null -T - -cf -) | tar -xf - -C "$src"
else
  tar -C "$top" --exclude=./build --exclude=./build-asan --exclude=./build-fuzz \
    --exclude=./results -cf - . | tar -xf - -C "$src"
fi

rbfknn_root_mount "$root" "$debs"
plain_vtk=0
[ "$flavor" = vtk ] && plain_vtk=1
echo "run-debian13: running ${command[*]} in $root ($flavor)"
status=0
chroot "$root" /usr/bin/env -i HOME=/root TERM="${TERM:-dumb}" LANG=C.UTF-8 CI="${CI:-}" \
  PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  RBFKNN_PLAIN_VTK="$plain_vtk" \
  /bin/bash -c 'cd /src/rbfknn && exec "$@"' run-debian13 "${command[@]}" || status=$?

rbfknn_root_unmount "$root"
trap - EXIT
if [ "$remove" -eq 1 ]; then
  rbfknn_root_remove "$root"
fi
exit "$status"
