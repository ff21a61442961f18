#!/usr/bin/env bash
# Installs what the LAMMPS adapter (examples/lammps) needs:
#   - Debian's LAMMPS (GRANULAR + MPI), its development files and Open MPI;
#   - the headers that liblammps-dev lacks but its own headers include (src/fmt, src/GRANULAR/*.h,
#     neigh_request.h, ...), from Debian's source package of exactly the installed version, unpacked
#     into a build-local folder. Source entries are enabled in a private apt configuration derived
#     from the system's own sources; the system's apt configuration is not changed.
#
# Usage: examples/lammps/install-deps.sh [DEST]     (DEST defaults to build/lammps-src)
# Afterwards DEST/src holds the LAMMPS source headers (pass -DTHMC_LAMMPS_SOURCE_DIR=DEST/src if
# DEST is not the default). Re-running is cheap: nothing is fetched twice.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
dest=${1:-$root/build/lammps-src}
sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"

# ---- 1. Debian packages (only those missing) ------------------------------------------------------
packages=(lammps liblammps-dev openmpi-bin libopenmpi-dev dpkg-dev xz-utils g++ cmake make libgtest-dev)
"$root/.ci/install-packages" "${packages[@]}"

# ---- 2. the matching source package's headers -----------------------------------------------------
version=$(dpkg-query -W -f='${source:Version}' liblammps-dev)
stamp="$dest/.version"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$version" ] && [ -d "$dest/src/GRANULAR" ]; then
  echo "install-deps (lammps): LAMMPS $version source headers already in $dest/src"
  exit 0
fi
echo "install-deps (lammps): fetching the source package lammps $version into $dest"
rm -rf "$dest"
apt_dir="$dest/apt"
mkdir -p "$apt_dir/sources.list.d" "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$dest/download"

# deb-src twins of the system's enabled binary entries (one-line .list files and deb822 .sources files).
: > "$apt_dir/sources.list"
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [ -f "$f" ] || continue
  sed -n -E 's/^[[:space:]]*deb[[:space:]]+/deb-src /p' "$f" >> "$apt_dir/sources.list"
done
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  sed -E 's/^Types:.*/Types: deb-src/' "$f" > "$apt_dir/sources.list.d/$(basename "$f")"
done

apt_opts=(-o Dir::Etc::SourceList="$apt_dir/sources.list"
          -o Dir::Etc::SourceParts="$apt_dir/sources.list.d"
          -o Dir::State::Lists="$apt_dir/lists"
          -o Dir::Cache="$apt_dir/cache"
          -o APT::Sandbox::User=root
          -o Acquire::Languages=none)
# Third-party entries without source indexes only warn; the lammps source must be found below.
apt-get "${apt_opts[@]}" -qq update || echo "install-deps (lammps): some source indexes failed (ignored)"
(cd "$dest/download" && apt-get "${apt_opts[@]}" -qq source --download-only "lammps=$version")
dsc=$(ls "$dest/download"/lammps_*.dsc | head -n1)
# apt checked the files against the signed source index; no second signature check here.
dpkg-source --no-check -x "$dsc" "$dest/tree" > /dev/null

# Keep only the headers of src/ (the rest of the source tree is not needed and is large).
mkdir -p "$dest/src"
(cd "$dest/tree/src" && find . -name '*.h' -print0 | tar -c --null -T - -f -) | tar -x -f - -C "$dest/src"
rm -rf "$dest/tree" "$dest/download" "$apt_dir/cache" "$apt_dir/lists" "$dest"/lammps_*
echo "$version" > "$stamp"
echo "install-deps (lammps): LAMMPS $version source headers in $dest/src"
