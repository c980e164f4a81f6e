# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Functions for a Debian root made with debootstrap, sourced by Scripts/run-debian13.sh.
# A root with /proc, /sys and /dev mounted in it must never be deleted as it is:
# rbfknn_root_remove refuses while /proc/mounts lists anything under the root, and
# deletes with `rm -rf --one-file-system`.

# The Debian archive this machine's apt uses: the first URI of a `deb` source for the
# machine's own release (deb822 .sources files, then one-line .list files), unless
# RBFKNN_DEBIAN_MIRROR names one.
rbfknn_debian_mirror() {
  if [ -n "${RBFKNN_DEBIAN_MIRROR:-}" ]; then
    echo "$RBFKNN_DEBIAN_MIRROR"
    return
  fi
  local codename mirror
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
  mirror=$(cat /etc/apt/sources.list.d/*.sources 2>/dev/null | awk -v want="$codename" '
    BEGIN { RS = ""; FS = "\n" }
    {
      uris = ""; suites = ""; types = ""; off = 0
      for (i = 1; i <= NF; i++) {
        line = $i
        if (line ~ /^Types:/) types = line
        if (line ~ /^Enabled:[ \t]*no/) off = 1
        if (line ~ /^URIs:/) { sub(/^URIs:[ \t]*/, "", line); uris = line }
        if (line ~ /^Suites:/) { sub(/^Suites:[ \t]*/, "", line); suites = line }
      }
      if (off || types !~ /[ \t]deb([ \t]|$)/) next
      n = split(suites, s, /[ \t]+/)
      for (j = 1; j <= n; j++) if (s[j] == want) { split(uris, u, /[ \t]+/); print u[1]; exit }
    }')
  if [ -z "$mirror" ]; then
    mirror=$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null | awk -v want="$codename" '
      $1 == "deb" {
        i = 2
        if ($i ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
        if ($(i + 1) == want) { print $i; exit }
      }')
  fi
  if [ -z "$mirror" ]; then
    echo "debian-root: no Debian archive for '$codename' in /etc/apt; set RBFKNN_DEBIAN_MIRROR" >&2
    return 1
  fi
  echo "$mirror"
}

# Kill what still runs inside the root (an X server, an MPI daemon), then unmount
# everything below it, deepest first. Safe to call when nothing is mounted.
rbfknn_root_unmount() {
  local root=$1 pid mounts
  [ -d "$root" ] || return 0
  root=$(realpath "$root")
  for pid in /proc/[0-9]*; do
    if [ "$(readlink "$pid/root" 2>/dev/null)" = "$root" ]; then
      kill -9 "${pid#/proc/}" 2>/dev/null || true
    fi
  done
  mounts=$(awk -v r="$root/" 'index($2, r) == 1 { print $2 }' /proc/mounts | sort -r)
  for m in $mounts; do
    umount "$m" 2>/dev/null || umount -l "$m" 2>/dev/null || true
  done
}

# Mount /proc, /sys and /dev (with /dev/pts and /dev/shm, for Xvfb and Open MPI) in the
# root. The /dev tree is a recursive bind made a slave, so nothing done in the root
# propagates back to the machine's /dev. With a second argument, that folder of the
# machine is bound on the root's /var/cache/apt/archives: the packages apt downloads
# there are kept for the next root (apt checks each against the archive's index).
rbfknn_root_mount() {
  local root=$1 debs=${2:-}
  mount -t proc proc "$root/proc"
  mount -t sysfs sysfs "$root/sys"
  mount --rbind /dev "$root/dev"
  mount --make-rslave "$root/dev"
  if [ -n "$debs" ]; then
    mkdir -p "$debs" "$root/var/cache/apt/archives"
    mount --bind "$debs" "$root/var/cache/apt/archives"
  fi
  cp -L /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
}

# Delete the root, refusing while anything is mounted below it.
rbfknn_root_remove() {
  local root=$1
  [ -e "$root" ] || return 0
  root=$(realpath "$root")
  if awk -v r="$root/" 'index($2, r) == 1 { found = 1 } END { exit !found }' /proc/mounts; then
    echo "debian-root: not deleting $root: something is still mounted under it" >&2
    return 1
  fi
  rm -rf --one-file-system "$root"
}

# Make a minimal root of Debian release $2 at $1 with debootstrap, from this machine's
# archive; built beside the target and moved there only when complete. With a third
# argument (an absolute path), debootstrap keeps and reuses its packages there.
rbfknn_root_make() {
  local root=$1 release=$2 debs=${3:-} mirror
  mirror=$(rbfknn_debian_mirror)
  command -v debootstrap > /dev/null || {
    apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q debootstrap
  }
  rbfknn_root_remove "$root.partial"
  mkdir -p "$(dirname "$root")"
  echo "debian-root: debootstrap $release into $root"
  local cache=()
  if [ -n "$debs" ]; then
    mkdir -p "$debs"
    cache=(--cache-dir="$debs")
  fi
  debootstrap --variant=minbase "${cache[@]}" "$release" "$root.partial" "$mirror" \
    > "$root.log" 2>&1 || {
    tail -20 "$root.log" >&2
    return 1
  }
  mv "$root.partial" "$root"
}
