#!/usr/bin/env bash
# The tuning page in Debian's Chromium, driven by Playwright (page.test.mjs): builds the `circle`
# example (the numbers the page must equal) and the `serve` example, which builds the module and
# serves the page on loopback; the screenshot, the downloaded axis.toml and the measured
# recompute times go to out/web/.
#
# Needs: Node with npm, /usr/bin/chromium (Debian's `chromium`; CHROMIUM overrides the path), the
# wasm32-unknown-unknown target and wasm-bindgen-cli of the binding's version. STICTION_WEB_PROFILE
# picks the profile of the two examples (release by default; CI passes dev to reuse its test
# build: the numbers are the same, only the native examples run slower).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
profile="${STICTION_WEB_PROFILE:-release}"
folder="$profile"
[ "$profile" = dev ] && folder=debug
target="${CARGO_TARGET_DIR:-$root/target}"

cargo build --locked --profile "$profile" --example circle
cargo build --locked --profile "$profile" -p stiction-web --example serve
(cd web/tests && npm ci --no-fund --no-audit --silent)

log=$(mktemp)
"$target/$folder/examples/serve" --port 0 >"$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; rm -f "$log"' EXIT
# The server prints its address once the module is built: a counted wait (at most 10 minutes).
for _ in $(seq 1200); do
    grep -q '^serving the tuning page at ' "$log" && break
    if ! kill -0 "$server" 2>/dev/null; then cat "$log" >&2; exit 1; fi
    sleep 0.5
done
url=$(sed -n 's/^serving the tuning page at //p' "$log")
[ -n "$url" ] || { cat "$log" >&2; echo "the server printed no address" >&2; exit 1; }

PAGE_URL="$url" CIRCLE="$target/$folder/examples/circle" OUT="$root/out/web" \
    CHROMIUM="${CHROMIUM:-/usr/bin/chromium}" node web/tests/page.test.mjs
