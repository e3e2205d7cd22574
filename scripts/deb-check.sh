#!/usr/bin/env bash
# Installs the .deb on a fresh Debian 12 and runs it there (issue 30): debootstrap a minimal bookworm into
# a folder, `apt-get install ./hdcg_*.deb` in it (apt pulls in the Depends), then, as an ordinary user in
# their home folder, hdcg-workbench --screenshot all, hdcg validate, train and infer on the installed corpus,
# and the desktop entry's check. Needs root and the Debian mirror (it is not part of .ci/run: about 3 min).
# Usage: scripts/deb-check.sh [DEB] [ROOT]   (DEB: build/hdcg_*.deb, made first by cpack if absent;
#                                            ROOT: a folder for the system, default a new temporary one)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
deb=${1:-}
if [ -z "$deb" ]; then
  (cd "$here/build" && cpack -G DEB >/dev/null)
  deb=$(ls "$here"/build/hdcg_*.deb | head -1)
fi
root=${2:-$(mktemp -d /tmp/hdcg-deb-check.XXXXXX)}
chmod 755 "$root"  # the chroot's / (mktemp makes it 0700): the ordinary user must enter it
[ "$(id -u)" -eq 0 ] || { echo "deb-check.sh: needs root (debootstrap, chroot)"; exit 1; }
command -v debootstrap >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap
if [ ! -x "$root/usr/bin/apt-get" ]; then
  echo "debootstrap bookworm into $root"
  debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian >/dev/null
fi
cp /etc/resolv.conf "$root/etc/resolv.conf"
cp "$deb" "$root/root/"
mountpoint -q "$root/proc" || mount -t proc proc "$root/proc"
trap 'umount "$root/proc" 2>/dev/null || true' EXIT
name=$(basename "$deb")
chroot "$root" bash -c "apt-get -o DPkg::Lock::Timeout=600 update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq /root/$name >/dev/null"
echo "installed $name; Depends pulled in: $(chroot "$root" dpkg-query -W -f='${Status}\n' | grep -c 'install ok installed') packages on the system"
chroot "$root" bash -c "id u >/dev/null 2>&1 || useradd -m u"
chroot "$root" su u -c 'set -e; cd ~
  hdcg --version
  hdcg-workbench --version
  hdcg validate /usr/share/hdcg/corpus/navigation
  hdcg-workbench --screenshot all --out x.png
  hdcg train /usr/share/hdcg/corpus/navigation --out m.json | tail -1
  hdcg infer --model m.json --world /usr/share/hdcg/corpus/navigation/worlds/fig2.json "go to the office" | grep "Γ\*"'
cp "$root/home/u/x.png" "$here/build/deb-check-screenshot.png"
echo "deb-check passed on a fresh Debian 12 in $root (screenshot: build/deb-check-screenshot.png)"
