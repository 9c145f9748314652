#!/bin/bash
# Fetch the LAMMPS source tree PERI_SHALE builds against, into a cache outside
# the clone, and print its path on the last line of stdout.
#
# Default: Debian's source package "lammps" (LAMMPS 4 Feb 2025), taken from
# the trixie suite through a private apt configuration kept in the cache, so
# the system's apt configuration is never touched. The archive mirror is the
# one this machine's own apt sources already use.
#
# Environment:
#   PERI_SHALE_CACHE      cache root (default ${XDG_CACHE_HOME:-$HOME/.cache}/peri_shale)
#   LAMMPS_DEB_VERSION    Debian source version (default 20250204+dfsg.1-2)
#   LAMMPS_DEB_SUITE      suite carrying it (default trixie)
set -euo pipefail

CACHE="${PERI_SHALE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/peri_shale}"
VERSION="${LAMMPS_DEB_VERSION:-20250204+dfsg.1-2}"
SUITE="${LAMMPS_DEB_SUITE:-trixie}"
UPSTREAM="${VERSION%-*}"          # 20250204+dfsg.1
TREE="$CACHE/lammps-$VERSION"
STAMP="$TREE/.peri_shale_complete"

if [ -f "$STAMP" ] && [ -f "$TREE/src/version.h" ]; then
  echo "$TREE"
  exit 0
fi

mkdir -p "$CACHE"
exec 9>"$CACHE/.fetch.lock"
flock 9
if [ -f "$STAMP" ]; then echo "$TREE"; exit 0; fi

# The mirror: first Debian archive URI of the system's own apt sources.
mirror=""
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  u=$(awk '/^URIs:/ {print $2; exit}' "$f")
  case "$u" in */debian|*/debian/) mirror="$u"; break ;; esac
done
if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
  mirror=$(awk '$1=="deb" && $2 ~ /\/debian\/?$/ {print $2; exit}' /etc/apt/sources.list)
fi
if [ -z "$mirror" ]; then
  echo "fetch-lammps: no Debian archive found in /etc/apt sources; set LAMMPS_SOURCE_DIR instead" >&2
  exit 1
fi
keyring=/usr/share/keyrings/debian-archive-keyring.gpg

APTDIR="$CACHE/apt-$SUITE"     # one apt state per suite (each update drops the lists of others)
mkdir -p "$APTDIR/lists/partial" "$APTDIR/archives/partial" "$APTDIR/parts" "$CACHE/src"
cat > "$APTDIR/sources.list.d.sources" <<SRC
Types: deb-src
URIs: $mirror
Suites: $SUITE
Components: main
Signed-By: $keyring
SRC
cp "$APTDIR/sources.list.d.sources" "$APTDIR/parts/peri-shale-src.sources"
: > "$APTDIR/sources.list"

APTOPTS=(-o "Dir::Etc::SourceList=$APTDIR/sources.list"
         -o "Dir::Etc::SourceParts=$APTDIR/parts"
         -o "Dir::State::Lists=$APTDIR/lists"
         -o "Dir::Cache=$APTDIR"
         -o "Debug::NoLocking=1"
         -o "APT::Sandbox::User=$(id -un)")

echo "fetch-lammps: apt-get source lammps=$VERSION from $SUITE" >&2
apt-get "${APTOPTS[@]}" -qq update >&2
cd "$CACHE/src"

# Every file of the source package with its hash from the signed index.
# Files already in the cache with a good hash are not fetched again.
uris=$(apt-get "${APTOPTS[@]}" -qq source --print-uris "lammps=$VERSION" 2>/dev/null | grep "^'" || true)
if [ -z "$uris" ]; then
  echo "fetch-lammps: the $SUITE index has no source package lammps=$VERSION" \
       "(see LAMMPS_DEB_VERSION, LAMMPS_DEB_SUITE; or set LAMMPS_SOURCE_DIR)" >&2
  exit 1
fi
if ! apt-get "${APTOPTS[@]}" -qq source --download-only "lammps=$VERSION" >&2 2>"$CACHE/src/apt-source.err"; then
  # Some mirrors lack the .dsc or the Debian tarball (seen for sid); fetch
  # the files one by one, each checked by apt against the signed index's hash.
  echo "fetch-lammps: apt-get source incomplete; fetching the files one by one" >&2
  while read -r uri name _size hash; do
    uri=${uri//\'/}
    case "$name" in *.dsc) continue ;; esac
    [ -f "$name" ] && continue
    /usr/lib/apt/apt-helper -o "APT::Sandbox::User=$(id -un)" download-file "$uri" "$name" "$hash" >&2 \
      || echo "fetch-lammps: could not fetch $name" >&2
  done <<< "$uris"
fi

# (the upstream tarball is .tar.xz in trixie, .tar.gz in sid)
# (apt lists only the files not yet in the folder: look for them by name)
orig=$(ls "lammps_${UPSTREAM}".orig.tar.* 2>/dev/null | head -1 || true)
deb=$(ls "lammps_${VERSION}".debian.tar.* 2>/dev/null | head -1 || true)
dsc="lammps_${VERSION}.dsc"
rm -rf "$TREE.tmp"
if [ -f "$dsc" ] && dpkg-source --no-check -x "$dsc" "$TREE.tmp" >&2; then
  :
else
  [ -n "$orig" ] && [ -f "$orig" ] || { echo "fetch-lammps: the LAMMPS tarball ${orig:-(none listed)} could not be fetched" >&2; exit 1; }
  rm -rf "$TREE.tmp"
  mkdir -p "$TREE.tmp"
  # (trixie's tarball has one top folder, sid's none)
  tar -xf "$orig" -C "$TREE.tmp"
  if [ ! -d "$TREE.tmp/src" ]; then
    top=$(find "$TREE.tmp" -mindepth 1 -maxdepth 1)
    if [ "$(wc -l <<< "$top")" = 1 ] && [ -d "$top/src" ]; then
      mv "$top" "$TREE.tmp.top" && rmdir "$TREE.tmp" && mv "$TREE.tmp.top" "$TREE.tmp"
    fi
  fi
  if [ -n "$deb" ] && [ -f "$deb" ]; then
    tar -xf "$deb" -C "$TREE.tmp"
    if [ -f "$TREE.tmp/debian/patches/series" ]; then
      grep -v '^[[:space:]]*#' "$TREE.tmp/debian/patches/series" | while read -r patchfile _; do
        [ -n "$patchfile" ] || continue
        patch -d "$TREE.tmp" -p1 -s -N < "$TREE.tmp/debian/patches/$patchfile" >&2
      done
    fi
  else
    # Debian's patches touch the packaging (install paths, docs), not the
    # sources this package builds
    echo "fetch-lammps: no Debian tarball for $VERSION on the mirror: using LAMMPS's own source without Debian's patches" >&2
  fi
fi
[ -f "$TREE.tmp/src/version.h" ] || { echo "fetch-lammps: unpacked tree has no src/version.h" >&2; exit 1; }
rm -rf "$TREE"
mv "$TREE.tmp" "$TREE"
touch "$STAMP"
echo "$TREE"
