#!/usr/bin/env bash
# Opens the report's spin-up animation in a real browser (headless Chromium,
# from the Debian packages; installed here if missing) and checks that it
# draws and moves: screenshots at two virtual times must both show a picture
# (larger than a blank page's) and must differ.
#   scripts/check_animation.sh [SVG] [OUT_DIR]
set -euo pipefail
svg=$(realpath "${1:-comparisons/report/spinup_animation.svg}")
out=${2:-$(mktemp -d)}
mkdir -p "$out"
[ -s "$svg" ] || { echo "check_animation: $svg is missing or empty" >&2; exit 1; }
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  command -v apt-get >/dev/null || { echo "check_animation: no chromium and no apt-get to install it" >&2; exit 1; }
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends chromium >/dev/null
  browser=$(command -v chromium)
fi
shot() { # shot FILE VIRTUAL_MS URL
  "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=900,420 \
    --virtual-time-budget="$2" --screenshot="$1" "$3" >/dev/null 2>&1
  [ -s "$1" ] || { echo "check_animation: chromium wrote no screenshot $1" >&2; exit 1; }
}
printf '<svg xmlns="http://www.w3.org/2000/svg" width="900" height="420"><rect width="900" height="420" fill="white"/></svg>' > "$out/blank.svg"
shot "$out/blank.png" 100 "file://$out/blank.svg"
shot "$out/early.png" 2000 "file://$svg"
shot "$out/late.png" 9000 "file://$svg"
blank=$(stat -c %s "$out/blank.png")
for f in early late; do
  size=$(stat -c %s "$out/$f.png")
  [ "$size" -gt $((blank * 3)) ] || { echo "check_animation: $f.png ($size B) looks blank (blank page: $blank B)" >&2; exit 1; }
done
cmp -s "$out/early.png" "$out/late.png" && { echo "check_animation: the picture does not move (2 s and 9 s identical)" >&2; exit 1; }
echo "check_animation: $svg draws and moves in $("$browser" --version 2>/dev/null | head -1); screenshots in $out"
