#!/usr/bin/env bash
# The package test (ctest label "package"): builds the Debian package from the build tree, runs
# lintian on it (errors fail), unpacks it into a scratch root with dpkg -x, runs the installed
# btvol and btview (a headless screenshot of the bundled sample, under Xvfb), and validates the
# desktop entry and the AppStream metadata.
#   packaging/test-package.sh BUILD_DIR
set -euo pipefail
build=$(realpath "$1")
work="$build/package-test"
rm -rf "$work"
mkdir -p "$work"
cd "$build"

echo "== cpack"
cpack -G DEB -B "$work" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/btview_*.deb)
echo "$deb"
dpkg-deb --info "$deb" | sed -n '/Package:/,$p'

echo "== lintian"
# Errors fail the test; warnings and notes are printed for the record.
lintian --fail-on error --tag-display-limit 0 "$deb" | tee "$work/lintian.log"

echo "== contents"
root="$work/root"
dpkg -x "$deb" "$root"
for f in usr/bin/btview usr/bin/btvol \
         usr/share/applications/org.btview.BTView.desktop \
         usr/share/metainfo/org.btview.BTView.metainfo.xml \
         usr/share/mime/packages/org.btview.BTView.xml \
         usr/share/icons/hicolor/48x48/apps/org.btview.BTView.png \
         usr/share/icons/hicolor/128x128/apps/org.btview.BTView.png \
         usr/share/icons/hicolor/256x256/apps/org.btview.BTView.png \
         usr/share/icons/hicolor/scalable/apps/org.btview.BTView.svg \
         usr/share/man/man1/btview.1.gz usr/share/man/man1/btvol.1.gz \
         usr/share/doc/btview/copyright usr/share/doc/btview/changelog.Debian.gz; do
  [ -e "$root/$f" ] || { echo "missing from the package: /$f"; exit 1; }
done
if find "$root" -name '*.a' -o -name '*.h' | grep -q .; then
  echo "the package ships static libraries or headers:"; find "$root" -name '*.a' -o -name '*.h'
  exit 1
fi
# Nothing may point back into the build or source tree at run time.
if grep -rl --binary-files=text "$build" "$root/usr/bin" >/dev/null; then
  echo "an installed binary refers to the build tree $build"; exit 1
fi

echo "== installed btvol --version"
version=$("$root/usr/bin/btvol" --version)
echo "$version"
[ "$version" = "btvol $(dpkg-deb -f "$deb" Version | sed 's/-[^-]*$//')" ]

echo "== installed btview --screenshot (bundled sample, under Xvfb)"
shot="$work/sample.png"
(cd /tmp && xvfb-run -a -s "-screen 0 1024x768x24" \
  "$root/usr/bin/btview" --screenshot "$shot" --size 256x256 --sample)
python3 - "$shot" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
w, h = struct.unpack('>II', data[16:24])
assert (w, h) == (256, 256), (w, h)
# Decode the IDAT stream and count distinct pixels: a real render has many.
pos, idat = 8, b''
while pos < len(data):
    n, kind = struct.unpack('>I4s', data[pos:pos + 8])
    if kind == b'IDAT':
        idat += data[pos + 8:pos + 8 + n]
    pos += 12 + n
raw = zlib.decompress(idat)
bpp = (len(raw) // h - 1) // w
rows = [raw[y * (w * bpp + 1) + 1:(y + 1) * (w * bpp + 1)] for y in range(h)]
distinct = {rows[y][x * bpp:(x + 1) * bpp] for y in range(0, h, 4) for x in range(0, w, 4)}
print(f'{w}x{h}, {bpp} bytes per pixel, {len(distinct)} distinct sampled pixel values')
assert len(distinct) > 20, 'the screenshot looks empty'
PY

echo "== desktop-file-validate and appstreamcli validate"
desktop-file-validate "$root/usr/share/applications/org.btview.BTView.desktop"
appstreamcli validate --no-net "$root/usr/share/metainfo/org.btview.BTView.metainfo.xml"
echo "package test passed: $deb"
