#!/usr/bin/env bash
# Checks that the .deb installs and runs on a clean Debian 12 (bookworm):
#   1. builds the package (only what it holds: tvm, tvm-studio, man pages, changelog, sample),
#   2. runs lintian on it (any error or warning fails),
#   3. makes a clean bookworm root with debootstrap (minbase), whose apt reaches the mirror
#      the way this machine's apt does (its sources, keyrings and Acquire settings, copied),
#   4. installs the package there with `apt-get install ./tvm-studio_*.deb` (no Recommends,
#      so its Depends alone must be enough), and runs `tvm --version` (the package's version),
#      `tvm-studio --version` (no display), `tvm info` on the bundled sample and a `tvm edit`,
#   5. adds Xvfb and Mesa and runs `tvm-studio --screenshot` on the sample.
# A long-run check (minutes, most of it downloading), as root (or through sudo). The screenshot
# is left in build/release/package/check-install-screenshot.png.
#
# Environment: TVM_CHECK_ROOT (default /var/tmp/tvm-check-install) holds the root and download
# caches kept between runs (debootstrap's and apt's .debs, so a second run downloads nothing);
# TVM_KEEP_ROOT=1 leaves the installed root in place for a look.
set -euo pipefail

source_dir=$(cd "$(dirname "$0")/.." && pwd)
build_dir="$source_dir/build/release"
package_dir="$build_dir/package"
work=${TVM_CHECK_ROOT:-/var/tmp/tvm-check-install}
root="$work/root"
suite=bookworm
started=$SECONDS

say() { echo "check-install: $*"; }
fail() { echo "check-install: FAILED: $*" >&2; exit 1; }
elapsed() { echo "$((SECONDS - started)) s"; }

if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || fail "needs root (debootstrap, chroot) and there is no sudo"
  exec sudo --preserve-env=TVM_CHECK_ROOT,TVM_KEEP_ROOT "$0" "$@"
fi
for tool in debootstrap lintian chroot mount; do
  command -v "$tool" >/dev/null 2>&1 || fail "$tool not found (packaging/install-deps.sh --tests installs it)"
done

# --- 1. the package --------------------------------------------------------------------------
say "building the package ($(elapsed))"
cd "$source_dir"
[ -f "$build_dir/CMakeCache.txt" ] || cmake --preset release >/dev/null
cmake --build --preset release --target tvm tvm-studio tvm_package_docs tvm_package_sample
rm -rf "$package_dir"
cpack --config "$build_dir/CPackConfig.cmake" -B "$package_dir" >/dev/null
debs=("$package_dir"/tvm-studio_*.deb)
[ -f "${debs[0]}" ] || fail "cpack made no tvm-studio_*.deb in $package_dir"
deb=${debs[0]}
version=$(dpkg-deb -f "$deb" Version)
say "built $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB, $(elapsed))"

# --- 2. lintian ------------------------------------------------------------------------------
say "lintian $(basename "$deb")"
# As root lintian says it would rather not be; the tags are what count.
lintian_rc=0
lintian_out=$(lintian --fail-on error,warning --info --display-experimental "$deb" 2>&1) || lintian_rc=$?
grep -v 'running with root privileges is not recommended' <<<"$lintian_out" || true
[ "$lintian_rc" -eq 0 ] || fail "lintian reports errors or warnings (above)"
say "lintian: no errors, no warnings ($(elapsed))"

# --- 3. a clean bookworm root -----------------------------------------------------------------
mounted=()
unmount_all() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount "${mounted[$i]}" 2>/dev/null || umount -l "${mounted[$i]}" 2>/dev/null || true
  done
  mounted=()
}
# Never delete through a mount: the bound /dev is the machine's own.
remove_root() {
  unmount_all
  if findmnt -rno TARGET | grep -q "^$root\(/\|$\)"; then
    fail "$root still has mounts (findmnt | grep $root); not removing it"
  fi
  rm -rf --one-file-system "$root"
}
cleanup() {
  unmount_all
  if [ "${TVM_KEEP_ROOT:-0}" != 1 ] && [ -d "$root" ]; then remove_root; fi
}
trap cleanup EXIT
mount_into() {  # mount_into TARGET mount-arguments...
  local target="$root$1"
  shift
  mkdir -p "$target"
  mount "$@" "$target"
  mounted+=("$target")
}

# The mirror this machine's apt uses for bookworm (deb822 .sources or one-line .list files).
mirror=""
for sources in /etc/apt/sources.list.d/*.sources; do
  [ -f "$sources" ] || continue
  mirror=$(awk -v suite="$suite" '
    /^$/ { if (uri != "" && has) { print uri; exit } uri = ""; has = 0; next }
    /^URIs:/ { uri = $2 }
    /^Suites:/ { for (i = 2; i <= NF; i++) if ($i == suite) has = 1 }
    END { if (uri != "" && has) print uri }' "$sources" | head -n 1)
  [ -n "$mirror" ] && break
done
if [ -z "$mirror" ]; then
  mirror=$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
    sed -E 's/\[[^]]*\]//' | awk -v suite="$suite" '$1 == "deb" && $3 == suite { print $2; exit }')
fi
[ -n "$mirror" ] || fail "no apt source for $suite in /etc/apt/sources.list*"
# A proxy apt is configured with reaches debootstrap's downloader through the environment.
eval "$(apt-config shell http_proxy Acquire::http::Proxy https_proxy Acquire::https::Proxy)"
[ -n "${http_proxy:-}" ] && export http_proxy
[ -n "${https_proxy:-}" ] && export https_proxy

[ -d "$root" ] && remove_root
mkdir -p "$work/debootstrap-cache" "$work/apt-archives/partial"
say "debootstrap $suite (minbase) from $mirror into $root"
debootstrap --variant=minbase --cache-dir="$work/debootstrap-cache" "$suite" "$root" "$mirror" \
  >"$work/debootstrap.log" 2>&1 || { tail -n 20 "$work/debootstrap.log"; fail "debootstrap failed (log: $work/debootstrap.log)"; }
say "root made ($(du -sm --one-file-system "$root" | cut -f1) MB, $(elapsed))"

# The machine's apt settings: its sources (the same mirrors, suites and signed-by keys),
# keyrings, and the Acquire options it reaches them with (proxies, validity checks).
rm -f "$root"/etc/apt/sources.list "$root"/etc/apt/sources.list.d/*
[ -f /etc/apt/sources.list ] && cp /etc/apt/sources.list "$root/etc/apt/"
for f in /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] && cp "$f" "$root/etc/apt/sources.list.d/"
done
for d in keyrings trusted.gpg.d; do
  [ -d "/etc/apt/$d" ] && cp -a "/etc/apt/$d/." "$root/etc/apt/$d/"
done
[ -f /etc/apt/trusted.gpg ] && cp /etc/apt/trusted.gpg "$root/etc/apt/"
for f in /etc/apt/apt.conf.d/*; do
  [ -f "$f" ] && grep -q '^[[:space:]]*Acquire' "$f" && cp "$f" "$root/etc/apt/apt.conf.d/"
done
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
# A root thrown away after the check needs no fsync after every file dpkg unpacks.
echo force-unsafe-io >"$root/etc/dpkg/dpkg.cfg.d/tvm-check-install-unsafe-io"

mount_into /proc -t proc proc
mount_into /sys -t sysfs -o ro sysfs
mount_into /dev --bind /dev
mount_into /dev/pts --bind /dev/pts
mount_into /dev/shm -t tmpfs -o mode=1777 tmpfs
mount_into /var/cache/apt/archives --bind "$work/apt-archives"

in_root() {
  env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LC_ALL=C.UTF-8 \
    DEBIAN_FRONTEND=noninteractive ${http_proxy:+http_proxy=$http_proxy} \
    ${https_proxy:+https_proxy=$https_proxy} chroot "$root" "$@"
}

# --- 4. install and run ------------------------------------------------------------------------
cp "$deb" "$root/tmp/"
say "apt-get install ./$(basename "$deb") in the root"
in_root apt-get update -qq
in_root sh -c "cd /tmp && apt-get install -y -qq --no-install-recommends ./$(basename "$deb")" \
  >"$work/install.log" 2>&1 || { tail -n 30 "$work/install.log"; fail "apt-get install of the package failed (log: $work/install.log)"; }
say "installed, with $(grep -c '^Setting up' "$work/install.log") packages ($(du -sm --one-file-system "$root" | cut -f1) MB, $(elapsed))"

sample=/usr/share/tvm-studio/samples/humanoid-wave
run() {
  say "in the root: $*" >&2
  in_root "$@"
}
printed=$(run tvm --version)
echo "$printed"
[ "$printed" = "tvm $version" ] || fail "tvm --version printed '$printed' (expected 'tvm $version', the package's version)"
printed=$(run tvm-studio --version)
echo "$printed"
[ "$printed" = "TVM Studio $version" ] || fail "tvm-studio --version printed '$printed' (expected 'TVM Studio $version')"
run tvm info "$sample" | tee "$work/info.txt"
grep -q "^frames  *24 " "$work/info.txt" || fail "tvm info $sample: no \"frames 24\" line (expected the sample's 24 frames)"
run tvm edit "$sample" --translate 10 0 0 0.05 0 --out /tmp/edited --quiet
run tvm info /tmp/edited >/dev/null
in_root test -f /usr/share/man/man1/tvm.1.gz || fail "tvm.1.gz not installed"

# --- 5. the workstation under Xvfb with Mesa -----------------------------------------------------
say "adding Xvfb and Mesa"
in_root apt-get install -y -qq --no-install-recommends xvfb xauth libgl1-mesa-dri \
  >>"$work/install.log" 2>&1 || { tail -n 30 "$work/install.log"; fail "installing xvfb and Mesa failed"; }
run xvfb-run -a -s "-screen 0 1600x1000x24 +extension GLX +render -noreset" \
  tvm-studio --screenshot /tmp/screenshot.png --size 1280x800 --frame 12 "$sample"
in_root test -s /tmp/screenshot.png || fail "tvm-studio --screenshot wrote no image"
cp "$root/tmp/screenshot.png" "$package_dir/check-install-screenshot.png"
[ "$(head -c 8 "$package_dir/check-install-screenshot.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
  fail "$package_dir/check-install-screenshot.png is not a PNG"
# A window of one colour compresses to a few KiB; the sample's frame with the panels is ~190.
[ "$(du -k "$package_dir/check-install-screenshot.png" | cut -f1)" -gt 40 ] ||
  fail "$package_dir/check-install-screenshot.png is under 40 KiB (expected the window with the sample drawn, ~190 KiB)"
say "screenshot: $package_dir/check-install-screenshot.png ($(du -k "$package_dir/check-install-screenshot.png" | cut -f1) KiB)"

say "passed: $(basename "$deb") installs on a clean $suite and runs ($(elapsed) in all)"
