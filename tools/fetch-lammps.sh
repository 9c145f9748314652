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

APTDIR="$CACHE/apt"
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

# Every file of the source package with its SHA256 from the signed index.
# Files already in the cache with a good hash are not fetched again.
uris=$(apt-get "${APTOPTS[@]}" -qq source --print-uris "lammps=$VERSION" 2>/dev/null | grep "^'" || true)
if ! apt-get "${APTOPTS[@]}" -qq source --download-only "lammps=$VERSION" >&2 2>"$CACHE/src/apt-source.err"; then
  # Some mirrors lack the .dsc; fetch the tarballs one by one, hash-checked by apt.
  echo "fetch-lammps: apt-get source incomplete ($(tr '\n' ' ' < "$CACHE/src/apt-source.err")); fetching files separately" >&2
  while read -r uri name size hash; do
    uri=${uri//\'/}
    case "$name" in *.dsc) continue ;; esac
    [ -f "$name" ] && continue
    /usr/lib/apt/apt-helper -o "APT::Sandbox::User=$(id -un)" download-file "$uri" "$name" "$hash" >&2
  done <<< "$uris"
fi

orig="lammps_${UPSTREAM}.orig.tar.xz"
deb="lammps_${VERSION}.debian.tar.xz"
dsc="lammps_${VERSION}.dsc"
rm -rf "$TREE.tmp"
if [ -f "$dsc" ]; then
  dpkg-source --no-check -x "$dsc" "$TREE.tmp" >&2
else
  [ -f "$orig" ] && [ -f "$deb" ] || { echo "fetch-lammps: $orig or $deb missing" >&2; exit 1; }
  mkdir -p "$TREE.tmp"
  tar -xJf "$orig" -C "$TREE.tmp" --strip-components=1
  tar -xJf "$deb" -C "$TREE.tmp"
  if [ -f "$TREE.tmp/debian/patches/series" ]; then
    grep -v '^[[:space:]]*#' "$TREE.tmp/debian/patches/series" | while read -r patchfile _; do
      [ -n "$patchfile" ] || continue
      patch -d "$TREE.tmp" -p1 -s -N < "$TREE.tmp/debian/patches/$patchfile" >&2
    done
  fi
fi
[ -f "$TREE.tmp/src/version.h" ] || { echo "fetch-lammps: unpacked tree has no src/version.h" >&2; exit 1; }
rm -rf "$TREE"
mv "$TREE.tmp" "$TREE"
touch "$STAMP"
echo "$TREE"
