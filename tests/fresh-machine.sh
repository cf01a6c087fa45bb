#!/usr/bin/env bash
# Runs a README command on a newcomer's machine: a fresh Debian 12 root made with
# `debootstrap --variant=minbase bookworm`, with nothing else installed, into which the committed
# checkout is cloned. Whatever the command needs it must install itself (.ci/install-deps.sh), so a
# missing package in the install list fails here, however complete the host is.
#
#   tests/fresh-machine.sh example   README command (a), headless (app/run-example.sh --headless)
#   tests/fresh-machine.sh tests     README command (b) (tests/run-all.sh); CI runs this
#   tests/fresh-machine.sh package   builds the .deb (cpack) in one fresh root, installs it with
#                                    `apt-get install ./deltamatch_*.deb` in a second fresh root without
#                                    build tools, and runs deltamatch-cli info/match and an off-screen
#                                    GUI screenshot there
#
# Caches, outside the clone (DM_FRESH_CACHE, default /var/cache/deltamatch-fresh): the debootstrap base
# root as a tarball (a second run skips debootstrap) and the downloaded .deb archives. The root that a
# command runs in is always new: unpacked from the tarball, used once and deleted.
# Outputs (logs, the .deb, the screenshot) go to DM_FRESH_OUT (default out/fresh-machine).
# Environment passed into the root: DM_SKIP_SANITIZERS, DM_JOBS, DM_FUZZ_SECONDS, CI.
# Needs root (debootstrap, chroot, mounts) and the Debian mirror that this machine's apt uses.
set -euo pipefail

usage() { echo "usage: tests/fresh-machine.sh example|tests|package" >&2; exit 2; }
(($# == 1)) || usage
mode=$1
case "$mode" in example | tests | package) ;; *) usage ;; esac

die() { echo "fresh-machine: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || die "must run as root (debootstrap, chroot and mounts need it); try: sudo $0 $mode"

repo=$(cd "$(dirname "$0")/.." && pwd)
git -C "$repo" rev-parse --git-dir >/dev/null 2>&1 || die "$repo is not a git checkout"
cache=${DM_FRESH_CACHE:-/var/cache/deltamatch-fresh}
out=${DM_FRESH_OUT:-$repo/out/fresh-machine}
suite=bookworm
base_tar=$cache/$suite-minbase.tar
archives=$cache/apt-archives
mkdir -p "$cache" "$archives/partial" "$out"
start=$(date +%s)

# The Debian mirror this machine's apt already uses (deb822 .sources or one-line sources.list).
mirror=${DM_FRESH_MIRROR:-}
if [ -z "$mirror" ]; then
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    mirror=$(awk '/^URIs:/ {u=$2} /^Suites:/ && $0 ~ /(^| )'"$suite"'( |$)/ {print u; exit}' "$f")
    [ -n "$mirror" ] && break
  done
fi
if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
  mirror=$(awk '$1=="deb" && $3=="'"$suite"'" {print $2; exit}' /etc/apt/sources.list)
fi
[ -n "$mirror" ] || die "no Debian $suite mirror found in /etc/apt (set DM_FRESH_MIRROR=URI)"

if ! command -v debootstrap >/dev/null 2>&1; then
  echo "fresh-machine: installing debootstrap"
  apt-get update -qq || die "apt-get update failed: no network to the package mirror?"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap >/dev/null ||
    die "could not install debootstrap"
fi

# Roots and mounts of this run, removed on any exit (failure and Ctrl-C included).
roots=()
cleanup() {
  local rc=$? r m
  trap '' INT TERM  # a second Ctrl-C must not cut the unmounting short (it left a root mounted once)
  for r in "${roots[@]}"; do
    # Unmount everything below the root, deepest first.
    while read -r m; do umount -l "$m" 2>/dev/null || true; done < <(awk -v r="$r" '$2 == r || index($2, r "/") == 1 {print $2}' /proc/self/mounts | sort -r)
    rm -rf --one-file-system "$r"
  done
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "fresh-machine: interrupted" >&2; exit 130' INT TERM

make_base() {
  [ -s "$base_tar" ] && return 0
  echo "== debootstrap --variant=minbase $suite (once; cached as $base_tar)"
  local tmp
  tmp=$(mktemp -d /var/tmp/deltamatch-base.XXXXXX)
  roots+=("$tmp")
  if ! debootstrap --variant=minbase "$suite" "$tmp" "$mirror" >"$out/debootstrap.log" 2>&1; then
    tail -n 5 "$out/debootstrap.log" >&2
    die "debootstrap failed (see $out/debootstrap.log): no network to the package mirror $mirror?"
  fi
  rm -rf "$tmp/var/cache/apt/archives/"*.deb
  tar -C "$tmp" -cf "$base_tar.part" . && mv "$base_tar.part" "$base_tar"
  rm -rf --one-file-system "$tmp"
}

# A new root from the cached base, with this machine's apt sources and settings, DNS and mounts; its
# path is left in $fresh (not echoed: a command substitution's subshell would not record it for cleanup).
new_root() {
  local r
  r=$(mktemp -d /var/tmp/deltamatch-fresh.XXXXXX)
  roots+=("$r")
  fresh=$r
  tar -C "$r" -xf "$base_tar"
  cp /etc/resolv.conf "$r/etc/resolv.conf" 2>/dev/null || true
  rm -f "$r/etc/apt/sources.list"
  cp /etc/apt/sources.list.d/*.sources "$r/etc/apt/sources.list.d/" 2>/dev/null || true
  [ -f /etc/apt/sources.list ] && cp /etc/apt/sources.list "$r/etc/apt/sources.list"
  # Keep only the Debian sources (other vendors' keyrings are not in a fresh root).
  for f in "$r"/etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && ! grep -q 'debian-archive-keyring' "$f" && rm -f "$f"
  done
  # Settings the host's apt needs to reach its mirror (proxy, snapshot validity), nothing else.
  for f in /etc/apt/apt.conf.d/*; do
    [ -f "$f" ] && grep -qE '^[[:space:]]*Acquire::(http|https)?::?[Pp]roxy|Check-Valid-Until' "$f" &&
      cp "$f" "$r/etc/apt/apt.conf.d/"
  done
  # The throwaway root's apt runs as root: the shared download cache below is not the _apt user's.
  echo 'APT::Sandbox::User "root";' >"$r/etc/apt/apt.conf.d/00deltamatch-fresh"
  mount -t proc proc "$r/proc"
  mount --rbind /dev "$r/dev"
  mount --make-rslave "$r/dev"
  mount -t sysfs sysfs "$r/sys"
  mount -t tmpfs -o mode=1777 tmpfs "$r/tmp"
  mount --bind "$archives" "$r/var/cache/apt/archives"
}

# Runs a shell command as root in root $1 with a clean environment.
in_root() {
  local r=$1
  shift
  chroot "$r" /usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8 PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    CI="${CI:-}" DM_SKIP_SANITIZERS="${DM_SKIP_SANITIZERS:-0}" DM_JOBS="${DM_JOBS:-}" DM_FUZZ_SECONDS="${DM_FUZZ_SECONDS:-60}" \
    DEBIAN_FRONTEND=noninteractive /bin/bash -c "$*"
}

clone_into() {
  local r=$1
  mkdir -p "$r/src"
  git clone -q --no-hardlinks "$repo" "$r/src/deltamatch"
  echo "fresh-machine: cloned $(git -C "$r/src/deltamatch" rev-parse --short HEAD) into a fresh $suite minbase root"
}

make_base
new_root
root=$fresh
# A newcomer has git (they cloned the project) and nothing else: the root has neither build tools nor
# Qt, so the README command has to install them.
in_root "$root" 'apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates >/dev/null' ||
  die "apt-get in the fresh root failed: no network to the package mirror $mirror?"
clone_into "$root"

case "$mode" in
  example)
    set +e  # the command's failure is reported below with the wall time, not by set -e
    in_root "$root" 'cd /src/deltamatch && QT_QPA_PLATFORM=offscreen bash app/run-example.sh --headless --out /tmp/example' \
      2>&1 | tee "$out/example.log"
    rc=${PIPESTATUS[0]}
    set -e
    rm -rf "$out/example" && cp -r "$root/tmp/example" "$out/example" 2>/dev/null || true
    ;;
  tests)
    set +e
    in_root "$root" 'cd /src/deltamatch && bash tests/run-all.sh' 2>&1 | tee "$out/tests.log"
    rc=${PIPESTATUS[0]}
    set -e
    ;;
  package)
    set +e
    in_root "$root" 'cd /src/deltamatch && bash .ci/install-deps.sh &&
      cmake -S . -B /tmp/pkg -G Ninja -DCMAKE_BUILD_TYPE=Release -DDM_BUILD_TESTS=OFF -DDM_BUILD_BENCH=OFF >/dev/null &&
      cmake --build /tmp/pkg -j "$(nproc)" && cd /tmp/pkg && cpack -G DEB' 2>&1 | tee "$out/package-build.log"
    rc=${PIPESTATUS[0]}
    set -e
    ((rc == 0)) || die "building the package failed (see $out/package-build.log)"
    deb=$(ls "$root"/tmp/pkg/deltamatch_*_amd64.deb 2>/dev/null | head -n 1)
    [ -n "$deb" ] || die "cpack made no deltamatch_*_amd64.deb"
    rm -f "$out"/deltamatch_*.deb
    cp "$deb" "$out/"
    debname=$(basename "$deb")
    # A second fresh root, with no build tools: only the package and what apt resolves for it.
    new_root
    set +e
    user=$fresh
    cp "$deb" "$user/tmp/"
    cp "$repo/data/f60_mixed.csv" "$user/tmp/"
    in_root "$user" "apt-get update -qq && apt-get install -y -qq --no-install-recommends /tmp/$debname >/dev/null &&
      echo '== installed:' && dpkg -L deltamatch | grep -E '^/usr/(bin|share/(applications|metainfo|man))/' &&
      if command -v g++ cc cmake >/dev/null 2>&1; then echo 'build tools present in the user root' >&2; exit 1; fi &&
      echo '== deltamatch-cli info' && deltamatch-cli info /tmp/f60_mixed.csv &&
      echo '== deltamatch-cli match' && deltamatch-cli match /tmp/f60_mixed.csv --method auto --json /tmp/match.json &&
      echo '== deltamatch (offscreen screenshot)' &&
      QT_QPA_PLATFORM=offscreen deltamatch /tmp/f60_mixed.csv --match auto --screenshot /tmp/package-screenshot.png --size 1600x1000 &&
      test -s /tmp/package-screenshot.png" 2>&1 | tee "$out/package.log"
    rc=${PIPESTATUS[0]}
    set -e
    cp "$user/tmp/package-screenshot.png" "$out/" 2>/dev/null || true
    ;;
esac
end=$(date +%s)
if ((rc == 0)); then
  echo "fresh-machine: $mode passed in a fresh $suite root in $(((end - start) / 60)) min $(((end - start) % 60)) s (log in $out)"
else
  echo "fresh-machine: $mode FAILED (exit $rc) in a fresh $suite root after $(((end - start) / 60)) min $(((end - start) % 60)) s (log in $out)" >&2
fi
exit "$rc"
