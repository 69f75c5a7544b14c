#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The experiment's report page loads in headless Chromium without errors and its screenshot is not
# blank. Skipped (exit 77) when Chromium is not installed (FC_BOOTSTRAP_EXTRA=chromium toolchain/bootstrap).
# Usage: check_report_chromium.sh <experiment output dir> <work dir>
set -euo pipefail
page="$1/report/index.html"
work=$2
chrome=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chrome" ]; then
  echo "SKIP: chromium not installed (Debian package chromium; FC_BOOTSTRAP_EXTRA=chromium toolchain/bootstrap)"
  exit 77
fi
[ -s "$page" ] || { echo "FAIL: no report at $page" >&2; exit 1; }
mkdir -p "$work"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
shot="$work/report.png"
rm -f "$shot"
flags=(--headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update
       --disable-sync --no-first-run --user-data-dir="$profile" --enable-logging=stderr --v=0)
timeout 120 "$chrome" "${flags[@]}" --screenshot="$shot" --window-size=1400,3000 "file://$(realpath "$page")" \
  > "$work/chromium.log" 2>&1 || { cat "$work/chromium.log" >&2; echo "FAIL: chromium failed" >&2; exit 1; }
timeout 120 "$chrome" "${flags[@]}" --dump-dom "file://$(realpath "$page")" > "$work/dom.html" 2>> "$work/chromium.log"
# Errors of the page itself (console errors, resources that fail to load), not Chromium's own noise.
if grep -E "CONSOLE|Uncaught|Failed to load|net::ERR_" "$work/chromium.log" >&2; then
  echo "FAIL: the page logged errors" >&2
  exit 1
fi
grep -q "<svg" "$work/dom.html" || { echo "FAIL: the loaded page has no SVG figure" >&2; exit 1; }
# Not blank: a page of white is a tiny PNG; count distinct colours with a tiny PNG decoder in node.
node - "$shot" <<'JS'
const fs = require('node:fs'); const zlib = require('node:zlib');
const buf = fs.readFileSync(process.argv[2]);
let off = 8, width = 0, height = 0, depth = 0, type = 0; const idat = [];
while (off < buf.length) {
  const len = buf.readUInt32BE(off); const kind = buf.toString('ascii', off + 4, off + 8);
  const data = buf.subarray(off + 8, off + 8 + len);
  if (kind === 'IHDR') { width = data.readUInt32BE(0); height = data.readUInt32BE(4); depth = data[8]; type = data[9]; }
  if (kind === 'IDAT') idat.push(data);
  off += 12 + len;
}
if (depth !== 8 || (type !== 2 && type !== 6)) { console.error(`FAIL: unexpected PNG format depth ${depth} type ${type}`); process.exit(1); }
const bpp = type === 6 ? 4 : 3; const raw = zlib.inflateSync(Buffer.concat(idat)); const stride = width * bpp;
let prev = Buffer.alloc(stride); let nonWhite = 0; const colours = new Set();
for (let y = 0; y < height; y++) {
  const f = raw[y * (stride + 1)]; const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
  for (let i = 0; i < stride; i++) {
    const a = i >= bpp ? line[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
    const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
    const pred = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][f];
    line[i] = (line[i] + pred) & 255;
  }
  for (let x = 0; x < width; x++) {
    const r = line[x * bpp], g = line[x * bpp + 1], bl = line[x * bpp + 2];
    if (r < 240 || g < 240 || bl < 240) nonWhite++;
    if (colours.size < 1000) colours.add((r << 16) | (g << 8) | bl);
  }
  prev = line;
}
const frac = nonWhite / (width * height);
console.log(`report screenshot ${width}x${height}: ${(100 * frac).toFixed(1)}% non-white pixels, ${colours.size}${colours.size >= 1000 ? '+' : ''} colours`);
if (frac < 0.01 || colours.size < 8) { console.error('FAIL: the screenshot is blank'); process.exit(1); }
JS
echo "report loads in headless Chromium without errors; screenshot $shot is not blank"
