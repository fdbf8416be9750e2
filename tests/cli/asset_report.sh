#!/usr/bin/env bash
# asset_report.sh PACE_CONFORMANCE FILE CODE VERDICT IMAGES: pace-conformance FILE --frames 2
# exits CODE and writes a report whose verdict reads VERDICT, checked in headless chromium:
# the page's verdict element, and every one of its IMAGES pictures loaded.
set -u
tool=$1 file=$2 code=$3 verdict=$4 images=$5
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$tool" "$file" --frames 2 --size 320x240 --out "$out/report.html" > "$out/stdout" 2>&1
got=$?
if [ "$got" -ne "$code" ]; then echo "pace-conformance exited $got, expected $code:"; cat "$out/stdout"; exit 1; fi
[ -f "$out/report.html" ] || { echo "no report written"; cat "$out/stdout"; exit 1; }
browser=$(command -v chromium || command -v chromium-browser)
[ -n "$browser" ] || { echo "chromium is not installed (./pace.sh deps installs it)"; exit 1; }
# --no-sandbox: the suite may run as root, where chromium's sandbox refuses to start.
dom=$("$browser" --headless --no-sandbox --disable-gpu --dump-dom "file://$out/report.html" 2> "$out/chromium.log")
page_verdict=$(echo "$dom" | grep -oP 'id="verdict"[^>]*>\K[^<]*')
loaded=$(echo "$dom" | grep -oP 'data-loaded="\K[0-9]+')
count=$(echo "$dom" | grep -oP 'data-images="\K[0-9]+')
case "$page_verdict" in
  "$verdict"*) ;;
  *) echo "the page's verdict is '$page_verdict', expected '$verdict...'"; exit 1 ;;
esac
if [ "$count" != "$images" ] || [ "$loaded" != "$images" ]; then
  echo "the page shows $count pictures of which $loaded loaded; expected $images"; exit 1
fi
echo "ok: exit $got, verdict '$page_verdict', $loaded of $count pictures loaded in chromium"
