#!/usr/bin/env bash
# Looks at the reproduction report as a user would: renders index.html in
# headless Chromium, checks that every table and image is on the page and no
# image is broken, and keeps a screenshot of the page.
# Usage: render_report.sh FIELDGUIDE_BINARY WORK_DIR
set -euo pipefail
bin=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "FAIL: chromium is not installed (scripts/install-deps.sh --with-browser installs it)"
  exit 1
fi
"$bin" reproduce replay 5.5 --out "$dir/report" --quiet
page="file://$(cd "$dir/report" && pwd)/index.html"
flags=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --hide-scrollbars
       --user-data-dir="$dir/profile" --virtual-time-budget=15000)
"$browser" "${flags[@]}" --dump-dom "$page" >"$dir/dom.html" 2>"$dir/browser.log"
"$browser" "${flags[@]}" --window-size=1280,6000 --screenshot="$dir/page.png" "$page" \
  >>"$dir/browser.log" 2>&1
attr() { sed -n "s/.*<body[^>]* $1=\"\([^\"]*\)\".*/\1/p" "$dir/dom.html" | head -1; }
want_images=$(grep -o '<img ' "$dir/report/index.html" | wc -l)
want_tables=$(grep -o '<table' "$dir/report/index.html" | wc -l)
loaded=$(attr data-loaded)
images=$(attr data-images)
broken=$(attr data-broken)
tables=$(attr data-tables)
echo "loaded=$loaded images=$images (page has $want_images) broken=$broken tables=$tables (page has $want_tables)"
status=0
[ "$loaded" = "yes" ] || { echo "FAIL: the page did not finish loading"; status=1; }
[ "$images" = "$want_images" ] && [ "$want_images" -ge 5 ] || { echo "FAIL: image count"; status=1; }
[ "$broken" = "0" ] || { echo "FAIL: $broken broken image(s)"; status=1; }
[ "$tables" = "$want_tables" ] && [ "$want_tables" -ge 4 ] || { echo "FAIL: table count"; status=1; }
size=$(stat -c %s "$dir/page.png" 2>/dev/null || echo 0)
[ "$size" -gt 20000 ] || { echo "FAIL: screenshot missing or empty ($size bytes)"; status=1; }
[ $status -eq 0 ] && echo "ok: rendered page, screenshot $dir/page.png ($size bytes)"
exit $status
