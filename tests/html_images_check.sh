#!/bin/bash
# Opens an HTML page in headless Chromium and checks, after every image loaded, that each one is
# whole (at least 100 × 100 px) and not blank (≥ 300 dark pixels in a 200 × 150 thumbnail).
#   tests/html_images_check.sh PAGE.html MIN_IMAGES
# Prints "IKB-CHECK images=N bad=K ..." and exits 0 when N ≥ MIN_IMAGES and K = 0, 1 otherwise,
# 77 without chromium. Writes only .check.js/.check.html beside the page (removed at exit).
set -euo pipefail
page="$1"; min="$2"
CHROMIUM="$(command -v chromium || true)"
[ -n "$CHROMIUM" ] || { echo "html_images_check: chromium not found (scripts/install-deps.sh)"; exit 77; }
dir="$(cd "$(dirname "$page")" && pwd)"
log="$(mktemp)"
trap 'rm -f "$dir/.check.js" "$dir/.check.html" "$log" "$log.dom"' EXIT
n_img=$(grep -o "<img " "$page" | wc -l)
[ "$n_img" -ge "$min" ] || { echo "html_images_check: $page has $n_img images, fewer than $min"; exit 1; }
cat > "$dir/.check.js" <<'JS'
window.addEventListener("load", function () {
  var bad = [];
  for (var i = 0; i < document.images.length; i++) {
    var im = document.images[i], src = im.getAttribute("src");
    if (!im.complete || im.naturalWidth < 100 || im.naturalHeight < 100) { bad.push("BROKEN " + src); continue; }
    var c = document.createElement("canvas"); c.width = 200; c.height = 150;
    var g = c.getContext("2d"); g.drawImage(im, 0, 0, 200, 150);
    var d = g.getImageData(0, 0, 200, 150).data, ink = 0;
    for (var k = 0; k < d.length; k += 4) if (d[k] < 200 || d[k + 1] < 200 || d[k + 2] < 200) ink++;
    if (ink < 300) bad.push("EMPTY " + src + " (" + ink + " dark pixels)");
  }
  var p = document.createElement("pre"); p.id = "ikb-check";
  p.textContent = "IKB-CHECK images=" + document.images.length + " bad=" + bad.length + " " + bad.join("; ");
  document.body.appendChild(p);
});
JS
sed 's#</body>#<script src=".check.js"></script></body>#' "$page" > "$dir/.check.html"
timeout 120 "$CHROMIUM" --headless --no-sandbox --disable-gpu --allow-file-access-from-files \
    --virtual-time-budget=20000 --dump-dom "file://$dir/.check.html" > "$log.dom" 2>"$log" \
    || { echo "html_images_check: chromium exited $?: $(tail -2 "$log")"; exit 1; }
line=$(grep -o 'IKB-CHECK[^<]*' "$log.dom" || true)
[ -n "$line" ] || { echo "html_images_check: the check did not run in chromium: $(tail -2 "$log")"; exit 1; }
echo "$line"
echo "$line" | grep -q "images=$n_img bad=0 "
