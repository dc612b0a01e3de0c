#!/usr/bin/env bash
# ci/deps-check.sh <build-dir>: fails when a configured build uses a file that
# no package of ci/install-deps.sh's list installs (the package itself or one
# it depends on), i.e. when a fresh Debian 12 machine would fail to configure
# or build it. Fast (seconds, no network); ci/test.sh runs it before building.
#
# "Uses" is what CMake recorded, so it covers our find_package() calls and the
# find_dependency() calls inside the package configs they load:
#   - every file CMake read while configuring (package configs, Find modules),
#     from `ninja -t query build.ninja`;
#   - every include folder and library the build compiles or links with, from
#     build.ninja;
#   - every file or folder the cache holds (<Pkg>_DIR, FILEPATH and PATH
#     entries: Find-module results such as OPENGL_opengl_LIBRARY, the tools).
# Each is mapped to the Debian package that owns it (dpkg's file lists); a file no package owns
# (/usr/local, /opt, a hand install) fails too.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$(cd "${1:?usage: ci/deps-check.sh <build-dir>}" && pwd)"
say() { echo "deps-check: $*" >&2; }
[ -f "$build_dir/build.ninja" ] || { say "$build_dir is not a configured Ninja build"; exit 2; }

# Cache entries that are found when present but never needed, so a machine
# that has them is no evidence that one without them fails: FindOpenGL's
# optional components (MuJoCo's find_dependency(OpenGL) names none), and
# CMAKE_LINKER (a Ninja build links through the compiler driver; with clang-14
# CMake records ld.lld-14 if lld-14 happens to be installed).
optional='^(OPENGL_egl_LIBRARY|OPENGL_EGL_INCLUDE_DIR|OPENGL_glu_LIBRARY|CMAKE_LINKER)$'

mapfile -t listed < <(bash "$root/ci/install-deps.sh" --list)
for package in "${listed[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    { say "$package (in the install list) is not installed; run ci/install-deps.sh"; exit 2; }
done
# The list and everything it pulls in (Depends and Pre-Depends, recursively).
declare -A provided=()
while read -r package; do provided[$package]=1; done < <(
  apt-cache depends --recurse --installed --no-recommends --no-suggests --no-conflicts \
    --no-breaks --no-replaces --no-enhances "${listed[@]}" | grep -v -e '^ ' -e '^<')

# "<origin>\t<path>" for everything the build uses.
used() {
  ninja -C "$build_dir" -t query build.ninja | sed -n 's/^ *| *\(\/.*\)/CMake read\t\1/p'
  sed -n 's/^ *\(INCLUDES\|LINK_LIBRARIES\) = //p' "$build_dir/build.ninja" | tr ' ' '\n' |
    sed -n 's/^\(-I\|-isystem\)\{0,1\}\(\/.*\)/compiled or linked with\t\2/p'
  while IFS='=' read -r key value; do
    name="${key%%:*}"
    case "$key" in *:FILEPATH | *:PATH | *_DIR:*) ;; *) continue ;; esac
    [[ "$name" =~ $optional || "$name" == CMAKE_INSTALL_PREFIX ]] && continue
    printf '%s\t%s\n' "cache $name" "$value"
  done < <(grep -E '^[A-Za-z0-9_]+:[A-Z]+=/' "$build_dir/CMakeCache.txt")
  printf 'cache CMAKE_COMMAND\t%s\n' "$(sed -n 's/^CMAKE_COMMAND:INTERNAL=//p' "$build_dir/CMakeCache.txt")"
}

# Each path as written (a -dev package's libfoo.so symlink) and with its
# symlinks resolved (the runtime library; /usr/bin/c++ -> g++-12): a package
# owning either one provides it.
declare -A origin=() target=()
while IFS=$'\t' read -r from path; do
  [ -e "$path" ] || continue
  path="$(realpath -s "$path")"
  case "$path/" in "$root"/* | "$build_dir"/*) continue ;; esac
  [ -n "${origin[$path]:-}" ] && continue
  origin[$path]="$from"
  target[$path]="$(realpath "$path")"
done < <(used | awk -F '\t' '!seen[$2]++')

# Who owns what: dpkg's file lists, /var/lib/dpkg/info/<pkg>[:arch].list,
# read in one pass ("<list file>:<path>" per hit), which is what dpkg -S does.
declare -A owners=()
while IFS= read -r line; do
  path="${line#*.list:}"
  owner="${line%%.list:*}"
  owner="${owner##*/}"
  owners[$path]+="${owner%%:*} "
done < <(printf '%s\n' "${!origin[@]}" "${target[@]}" | sort -u |
  grep -F -x -H -f - /var/lib/dpkg/info/*.list)

failed=0
for path in "${!origin[@]}"; do
  candidates="${owners[$path]:-}"
  [ "${target[$path]}" = "$path" ] || candidates+="${owners[${target[$path]}]:-}"
  if [ -z "$candidates" ]; then
    say "${origin[$path]} $path, which no Debian package owns (a hand install?)"
    failed=1
    continue
  fi
  ok=0
  for owner in $candidates; do
    [ -n "${provided[$owner]:-}" ] && ok=1
  done
  if [ "$ok" -eq 0 ]; then
    say "${origin[$path]} $path, from ${candidates% }: not in ci/install-deps.sh's list (nor pulled in by it)"
    failed=1
  fi
done

if [ "$failed" -ne 0 ]; then
  say "FAILED: a fresh Debian 12 machine would not have the files above; add their packages to ci/install-deps.sh"
  exit 1
fi
echo "deps-check: all ${#origin[@]} files and folders $build_dir uses come from the ${#listed[@]} listed packages"
