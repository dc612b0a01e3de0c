#!/usr/bin/env bash
# ci/fresh-root.sh '<step>'...: runs each step (a bash command line, from the
# top of a copy of this clone), in order, stopping at the first that fails, as
# root inside a freshly made minimal Debian 12 root, i.e. on a machine that has
# nothing of ours installed. Needs root on a Debian host.
#
# The pristine base (`debootstrap --variant=minbase bookworm`, nothing else)
# is cached in $TRANSFORMS_CI_CACHE (default /var/cache/transforms-ci) as
# bookworm-base; made when missing (debootstrap into a temporary folder, then
# renamed, so a half-made base is never used), from the Debian mirror that this
# machine's apt sources name, read now. Every run works in a new copy of it
# (cp -a) with /proc, /sys, /dev, /dev/pts and a private /dev/shm mounted, and
# always unmounts and deletes the copy when it ends, failed or not.
#
# Downloaded packages are kept between runs in $TRANSFORMS_CI_CACHE/apt-archives
# (the .deb files only, nothing installed): each run starts with them
# hard-linked into the copy's /var/cache/apt/archives, and afterwards the
# cache becomes exactly the .debs that run had (so it never grows with old
# versions). The proof is unchanged: the copy still has nothing installed, and
# ci/install-deps.sh still runs apt-get update and installs every package; apt
# takes a cached .deb only if its SHA-256 matches the signed index it just
# fetched, and downloads it otherwise. TRANSFORMS_CI_APT_CACHE=0: no reuse.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -gt 0 ] || { echo "usage: ci/fresh-root.sh '<step>'..." >&2; exit 2; }
cache="${TRANSFORMS_CI_CACHE:-/var/cache/transforms-ci}"
base="$cache/bookworm-base"
say() { echo "fresh-root: $*" >&2; }
die() { say "$*"; exit 1; }

[ "$(id -u)" -eq 0 ] || die "needs root (debootstrap, mount, chroot)"

# The mirror this machine's apt uses for bookworm: deb822 sources (URIs:) or
# the classic one-line format.
mirror() {
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    # A stanza is a paragraph; take the URIs of the first one whose Suites has
    # plain "bookworm" (not bookworm-security or -updates).
    awk 'BEGIN { RS = ""; FS = "\n" }
      {
        uri = ""; suite = 0
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^URIs:/) { split($i, w, /[ \t]+/); uri = w[2] }
          if ($i ~ /^Suites:/ && $i ~ /[ \t]bookworm([ \t]|$)/) suite = 1
        }
        if (uri != "" && suite) { print uri; exit }
      }' "$f"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    awk '$1 == "deb" { i = 2; if ($2 ~ /^\[/) while ($i !~ /\]$/) i++; if ($2 ~ /^\[/) i++;
                       if ($(i + 1) == "bookworm") { print $i; exit } }' "$f"
  done
}

make_base() {
  if ! command -v debootstrap >/dev/null; then
    say "installing debootstrap on the host"
    timeout 600 apt-get -q -o Acquire::http::Timeout=30 update >&2 &&
      DEBIAN_FRONTEND=noninteractive timeout 600 apt-get -q -o Acquire::http::Timeout=30 \
        install -y --no-install-recommends debootstrap >&2 ||
      die "could not install debootstrap on the host (apt-get failed or timed out)"
  fi
  local url
  url="$(mirror | head -n 1)"
  [ -n "$url" ] || die "no bookworm mirror in /etc/apt/sources.list or /etc/apt/sources.list.d/"
  say "mirror $url (from this machine's apt sources)"
  timeout 60 wget -q -T 20 -t 2 -O /dev/null "$url/dists/bookworm/Release" ||
    die "mirror $url is unreachable (no dists/bookworm/Release within 60 s)"
  local tmp="$cache/bookworm-base.tmp.$$"
  rm -rf "$tmp"
  say "making $base (debootstrap --variant=minbase bookworm, a few minutes)"
  if ! timeout 1200 debootstrap --variant=minbase bookworm "$tmp" "$url" >"$cache/debootstrap.log" 2>&1; then
    tail -n 20 "$cache/debootstrap.log" >&2
    rm -rf "$tmp"
    die "debootstrap from $url failed or timed out after 20 min; log $cache/debootstrap.log"
  fi
  mv "$tmp" "$base"
}

mkdir -p "$cache"
exec 9>"$cache/lock"
flock 9 # one maker of the base at a time; runs copy it concurrently afterwards
[ -d "$base" ] || make_base
flock -u 9

run="$(mktemp -d "$cache/run.XXXXXX")"
debs="$cache/apt-archives"
reuse_debs() { [ "${TRANSFORMS_CI_APT_CACHE:-1}" = 1 ]; }
# Everything mounted under the copy, deepest first, read from /proc/mounts
# (not from a list kept as we go: a signal between a mount and its record
# would leave that mount behind).
mounted() { awk -v run="$run/" 'index($2, run) == 1 { print $2 }' /proc/mounts | sort -r; }
# Processes whose root is the copy (what we started in it, and anything that
# outlived its step).
inside() {
  find /proc -mindepth 2 -maxdepth 2 -path '/proc/[0-9]*/root' -lname "$run" 2>/dev/null |
    cut -d/ -f3
}
cleanup() {
  set +e # every step of the cleanup runs, whatever fails
  local m pids
  pids="$(inside)"
  if [ -n "$pids" ]; then
    say "stopping what still runs inside: $(echo $pids)"
    # shellcheck disable=SC2086  # one pid a word
    kill -TERM $pids 2>/dev/null
    sleep 2
    pids="$(inside)"
    # shellcheck disable=SC2086
    [ -z "$pids" ] || kill -KILL $pids 2>/dev/null
  fi
  # What the steps left for a person to look at (the browser tests'
  # screenshots) outlives the copy: build/fresh-root/ in the clone keeps it.
  if [ -d "$run/src/build" ]; then
    mkdir -p "$root/build/fresh-root"
    (cd "$run/src" && find build -type d -name screenshots -prune \
      -exec cp -a --parents {} "$root/build/fresh-root/" \;)
  fi
  if reuse_debs && [ -d "$run/var/cache/apt/archives" ]; then
    # (Under the lock: one run replaces the cache at a time; hard links, so
    # a run that is still copying from the old one keeps its files.)
    flock 9
    rm -rf "$debs.new" "$debs.old"
    mkdir "$debs.new"
    find "$run/var/cache/apt/archives" -maxdepth 1 -name '*.deb' -exec ln {} "$debs.new/" \;
    [ ! -d "$debs" ] || mv "$debs" "$debs.old"
    mv "$debs.new" "$debs" && rm -rf "$debs.old"
    say "kept $(find "$debs" -name '*.deb' | wc -l) downloaded packages in $debs"
    flock -u 9
  fi
  for m in $(mounted); do
    umount "$m" 2>/dev/null || umount -l "$m" || say "could not unmount $m"
  done
  # Only delete the copy when nothing is mounted in it any more.
  if [ -z "$(mounted)" ]; then rm -rf "$run"; else say "left $run: still mounted"; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM
mnt() { mount "${@:2}" "$run/$1"; } # mnt <target in the copy> <mount args...>

say "copying $base to $run"
cp -a "$base/." "$run/"
if reuse_debs && [ -d "$debs" ]; then
  flock 9
  say "reusing $(find "$debs" -name '*.deb' | wc -l) downloaded packages from $debs"
  # (-n: the few .debs debootstrap left in the base stay its own.)
  cp -a -l -n "$debs/." "$run/var/cache/apt/archives/"
  flock -u 9
fi
mnt proc -t proc proc
mnt sys -t sysfs -o ro sysfs
mnt dev --bind /dev
mnt dev/pts --bind /dev/pts
mnt dev/shm -t tmpfs -o mode=1777,size=1g shm
cp /etc/resolv.conf "$run/etc/resolv.conf"
# debootstrap writes no /etc/hosts (an installed Debian gets one from its
# installer): without it "localhost" does not resolve, and chromedriver, which
# the browser tests reach on localhost, cannot be connected to.
[ -e "$run/etc/hosts" ] || printf '127.0.0.1\tlocalhost\n::1\tlocalhost ip6-localhost ip6-loopback\n' >"$run/etc/hosts"

# The clone, without its build folders (a fresh clone has none).
mkdir "$run/src"
tar -C "$root" --exclude='./build' --exclude='./build-*' -cf - . | tar -C "$run/src" -xf -

say "running in the fresh root: $*"
# shellcheck disable=SC2016  # expanded inside the chroot
chroot "$run" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  LANG=C.UTF-8 CI="${CI:-true}" TRANSFORMS_JOBS="${TRANSFORMS_JOBS:-}" \
  bash -c 'cd /src
    for step; do
      echo "fresh-root: == $step"
      start=$SECONDS
      bash -c "$step" || { echo "fresh-root: FAILED: $step ($((SECONDS - start)) s)"; exit 1; }
      echo "fresh-root: == passed in $((SECONDS - start)) s: $step"
    done' steps "$@" &
# In the background and waited for, so that a signal to this script runs the
# cleanup at once (it stops what runs inside) instead of after the steps end.
wait $!
