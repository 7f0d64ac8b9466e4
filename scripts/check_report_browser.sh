#!/usr/bin/env bash
# Opens a report.html in headless Chromium and checks that it loads without errors and that every figure renders:
#   1. the file is self-contained (no <script>, <link>, <img>, <iframe>, src=, url(), or http(s) references other
#      than XML namespace declarations);
#      and no duplicate ids (several inline SVGs must not share clip-path ids);
#   2. Chromium's DOM after loading has as many <svg> elements as the file, each with drawing content and a
#      non-empty viewBox, and the document has no parser-inserted error elements;
#   3. laid out in a 1400 px wide window, every figure's text lies inside its figure's frame and every legend
#      entry inside its legend box (measured by the browser: a copy of the report with a measuring script, the
#      report itself has none);
#   4. a full-page screenshot at that width is not blank (many distinct colours, most rows not white).
# Usage: scripts/check_report_browser.sh REPORT.html [SCREENSHOT.png]
# Exit 0: all checks passed; 1: a check failed; 77: Chromium is not installed (only allowed outside CI).
set -euo pipefail

report=${1:?usage: check_report_browser.sh REPORT.html [SCREENSHOT.png]}
screenshot=${2:-}
chromium=${CHROMIUM:-/usr/bin/chromium}

if [[ ! -x $chromium ]]; then
  if [[ ${CI:-} == true ]]; then
    echo "check_report_browser: $chromium not found (scripts/setup.sh installs it); required in CI" >&2
    exit 1
  fi
  echo "check_report_browser: $chromium not found; skipping (scripts/setup.sh installs it)" >&2
  exit 77
fi
[[ -f $report ]] || { echo "check_report_browser: no such file $report" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
url="file://$(realpath "$report")"
[[ -n $screenshot ]] || screenshot=$work/screenshot.png
flags=(--headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update
       --disable-sync --no-first-run --hide-scrollbars --user-data-dir="$work/profile")

fail() { echo "check_report_browser: FAIL: $*" >&2; exit 1; }

# 1. Self-contained.
if grep -Eqi '<script|<link|<img|<iframe|<object|<embed|[[:space:]]src=|url\([^#]' "$report"; then
  fail "$report references external resources or scripts: $(grep -Eoi '<script|<link|<img|<iframe|<object|<embed|[[:space:]]src=|url\([^#]' "$report" | sort -u | tr '\n' ' ')"
fi
external=$(grep -Eo '(https?|ftp)://[^"'"'"' )<>]*' "$report" | grep -Ev '^http://www\.w3\.org/(2000/svg|1999/xlink)$' | sort -u || true)
[[ -z $external ]] || fail "$report references $(echo "$external" | tr '\n' ' ')"

duplicates=$(grep -Eo '[[:space:]]id="[^"]*"' "$report" | sort | uniq -d | head -3 | tr '\n' ' ')
[[ -z $duplicates ]] || fail "$report has duplicate ids: $duplicates"

# 2. The DOM after loading.
timeout 120 "$chromium" "${flags[@]}" --dump-dom "$url" >"$work/dom.html" 2>"$work/dom.err" ||
  fail "chromium --dump-dom failed: $(tail -3 "$work/dom.err")"
python3 - "$report" "$work/dom.html" <<'PY' || exit 1
import re, sys
source = open(sys.argv[1], encoding="utf-8").read()
dom = open(sys.argv[2], encoding="utf-8").read()
expected = len(re.findall(r"<svg\b", source))
svgs = re.findall(r"<svg\b(.*?)>(.*?)</svg>", dom, flags=re.S)
problems = []
if expected == 0:
    problems.append("the report has no figures")
if len(svgs) != expected:
    problems.append(f"{len(svgs)} <svg> elements after loading, {expected} in the file")
for index, (attributes, body) in enumerate(svgs, 1):
    drawn = len(re.findall(r"<(polyline|path|line|rect|circle|polygon|text)\b", body))
    box = re.search(r'viewBox="([^"]*)"', attributes)
    size = [float(v) for v in box.group(1).split()] if box else []
    if drawn < 20:
        problems.append(f"figure {index} has only {drawn} drawing elements")
    if len(size) != 4 or size[2] <= 0 or size[3] <= 0:
        problems.append(f"figure {index} has no usable viewBox")
if "<parsererror" in dom:
    problems.append("the browser reported a parser error")
if "</html>" not in dom or "<h1>" not in dom:
    problems.append("the document did not load completely")
if problems:
    print("check_report_browser: FAIL: " + "; ".join(problems), file=sys.stderr)
    sys.exit(1)
print(f"check_report_browser: DOM ok: {len(svgs)} figures, each with drawing content")
PY

# 3. Figures fit their frame at 1400 px: the browser measures every <text> of every figure against the figure's
#    frame and, for legend entries, against the legend's box (its outline is the one #4D4D4D stroke, figure.hpp).
cp "$report" "$work/measured.html"
cat >>"$work/measured.html" <<'JS'
<script>
window.addEventListener("load", () => {
  const lines = [];
  document.querySelectorAll("figure svg").forEach((svg) => {
    const frame = svg.getBoundingClientRect();
    const boxes = [...svg.querySelectorAll('polyline[stroke="#4D4D4D"]')].map((p) => p.getBoundingClientRect());
    let frame_over = 0, box_over = 0, frame_text = "", box_text = "";
    svg.querySelectorAll("text").forEach((t) => {
      const r = t.getBoundingClientRect();
      if (r.width === 0) return;
      const f = Math.max(r.right - frame.right, frame.left - r.left, r.bottom - frame.bottom, frame.top - r.top);
      if (f > frame_over) { frame_over = f; frame_text = t.textContent; }
      boxes.forEach((b) => {
        if (r.left < b.left - 1 || r.left > b.right || r.top < b.top - 1 || r.bottom > b.bottom + 1) return;
        if (r.right - b.right > box_over) { box_over = r.right - b.right; box_text = t.textContent; }
      });
    });
    lines.push([svg.closest("figure").id, frame.width.toFixed(0), frame_over.toFixed(1), box_over.toFixed(1),
                JSON.stringify(frame_text), JSON.stringify(box_text)].join("\t"));
  });
  const pre = document.createElement("pre");
  pre.id = "figure-fit";
  pre.textContent = lines.join("\n");
  document.body.appendChild(pre);
});
</script>
JS
timeout 120 "$chromium" "${flags[@]}" --window-size=1400,2000 --virtual-time-budget=10000 --dump-dom \
  "file://$work/measured.html" >"$work/measured-dom.html" 2>"$work/measured.err" ||
  fail "chromium --dump-dom (figure fit) failed: $(tail -3 "$work/measured.err")"
python3 - "$work/measured-dom.html" <<'PY' || exit 1
import html, re, sys
dom = open(sys.argv[1], encoding="utf-8").read()
found = re.search(r'<pre id="figure-fit">(.*?)</pre>', dom, flags=re.S)
if not found:
    sys.exit("check_report_browser: FAIL: the figure-fit measurement did not run")
problems, count = [], 0
for line in html.unescape(found.group(1)).splitlines():
    figure, width, frame_over, box_over, frame_text, box_text = line.split("\t")
    count += 1
    if float(frame_over) > 0.5:
        problems.append(f"{figure}: text {frame_text} runs {frame_over} px past the figure's frame ({width} px wide)")
    if float(box_over) > 0.5:
        problems.append(f"{figure}: legend entry {box_text} runs {box_over} px past its legend box")
if problems:
    sys.exit("check_report_browser: FAIL: at a 1400 px window " + "; ".join(problems))
print(f"check_report_browser: figures fit at 1400 px: {count} figures, every text inside its frame and legend box")
PY

# 4. A screenshot of the whole page is not blank. The page height comes from the figures' and text's extent;
#    a tall window captures all of it; a 0.3 scale factor keeps the PNG small enough to decode quickly.
timeout 120 "$chromium" "${flags[@]}" --window-size=1400,9000 --force-device-scale-factor=0.3 --screenshot="$screenshot" "$url" \
  >"$work/shot.out" 2>"$work/shot.err" || fail "chromium --screenshot failed: $(tail -3 "$work/shot.err")"
[[ -s $screenshot ]] || fail "no screenshot written"
python3 - "$screenshot" <<'PY' || exit 1
# Decodes the PNG (8-bit RGB/RGBA, non-interlaced, as Chromium writes) with the standard library only.
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
if data[:8] != b"\x89PNG\r\n\x1a\n":
    sys.exit("check_report_browser: FAIL: screenshot is not a PNG")
pos, idat, header = 8, b"", None
while pos < len(data):
    length, kind = struct.unpack(">I4s", data[pos:pos + 8])
    chunk = data[pos + 8:pos + 8 + length]
    if kind == b"IHDR":
        header = struct.unpack(">IIBBBBB", chunk)
    elif kind == b"IDAT":
        idat += chunk
    pos += 12 + length
width, height, depth, colour, _, _, interlace = header
if depth != 8 or colour not in (2, 6) or interlace:
    sys.exit(f"check_report_browser: FAIL: unexpected PNG format depth={depth} colour={colour}")
channels = 3 if colour == 2 else 4
raw = zlib.decompress(idat)
stride = width * channels
previous = bytearray(stride)
colours, inked_rows = set(), 0
for row in range(height):
    filter_type = raw[row * (stride + 1)]
    line = bytearray(raw[row * (stride + 1) + 1:(row + 1) * (stride + 1)])
    for i in range(stride):
        left = line[i - channels] if i >= channels else 0
        up = previous[i]
        corner = previous[i - channels] if i >= channels else 0
        if filter_type == 1: line[i] = (line[i] + left) & 255
        elif filter_type == 2: line[i] = (line[i] + up) & 255
        elif filter_type == 3: line[i] = (line[i] + (left + up) // 2) & 255
        elif filter_type == 4:
            p = left + up - corner
            pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
            line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
    previous = line
    if row % 4:
        continue
    pixels = [bytes(line[i:i + 3]) for i in range(0, stride, channels * 4)]
    colours.update(pixels)
    if any(p != b"\xff\xff\xff" for p in pixels):
        inked_rows += 1
sampled = (height + 3) // 4
if len(colours) < 16 or inked_rows < sampled // 4:
    sys.exit(f"check_report_browser: FAIL: screenshot looks blank ({len(colours)} colours, {inked_rows}/{sampled} rows with ink)")
print(f"check_report_browser: screenshot ok: {width}x{height}, {len(colours)} colours, {inked_rows}/{sampled} sampled rows with ink")
PY
echo "check_report_browser: PASS $report"
