# Headless chromium for the browser tests (WebGL through SwiftShader), after lib.sh. Exits 77
# (ctest: skipped) with a clear line where chromium is not installed.
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ]; then
  echo "$NAME: SKIPPED: chromium is not installed (scripts/bootstrap installs Debian's chromium)"
  exit 77
fi
# chromium_run OUT_STDOUT ERR ARGS...: one headless browser with its own profile, no GPU but
# SwiftShader, console messages on stderr (lines with ":CONSOLE"), bounded in time.
chromium_run() {
  local out=$1 err=$2
  shift 2
  timeout 180 "$CHROMIUM" --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
    --user-data-dir="$TMP/chromium-profile" --no-first-run --hide-scrollbars --window-size=1400,800 \
    --enable-logging=stderr --v=0 "$@" > "$out" 2> "$err"
}
body_attr() {  # body_attr DOMFILE NAME: the value of data-NAME on <body>
  grep -o '<body[^>]*>' "$1" | head -n 1 | grep -o " data-$2=\"[^\"]*\"" | sed 's/^[^"]*"//; s/"$//'
}
