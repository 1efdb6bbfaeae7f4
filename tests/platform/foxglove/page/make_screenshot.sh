#!/usr/bin/env bash
# Makes services/naoloop/figures/live_view.png: `naoloop view` on one DDS domain, live_view.html in
# headless Chromium connected to it, a calibration demo and a team simulation feeding it; the
# picture is taken once the page shows a camera image with its corners and the team on the field.
# Loopback only; stops everything it starts.
#
#   tests/platform/foxglove/page/make_screenshot.sh [OUT.png]
#
# Needs Chromium (Debian: apt-get install chromium; another binary: CHROMIUM=...), Node 20 or
# later, and a build of naoloop and the demo's services (cmake --build build --target
# naoloop_main_job). Environment: BUILD_DIR (build), DOMAIN (231), SETTLE_S (20: seconds of the
# demo before the picture), WAIT_S (120: the bound on the whole wait).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../../.." && pwd)"
out="$(realpath -m "${1:-$root/services/naoloop/figures/live_view.png}")"
bin="${BUILD_DIR:-$root/build}/bin"
domain="${DOMAIN:-231}"
settle_s="${SETTLE_S:-20}"
wait_s="${WAIT_S:-120}"

command -v "${CHROMIUM:-chromium}" >/dev/null || { echo "make_screenshot.sh: needs chromium (apt-get install chromium)" >&2; exit 2; }
command -v node >/dev/null || { echo "make_screenshot.sh: needs node" >&2; exit 2; }
[[ -x "$bin/naoloop" ]] || { echo "make_screenshot.sh: no $bin/naoloop (build naoloop_main_job)" >&2; exit 2; }

work="$(mktemp -d)"
pids=()
# Stops what this script started: SIGINT (the commands' Ctrl-C), then SIGKILL after 15 s.
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 150); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT

"$bin/naoloop" view --port 0 --bind 127.0.0.1 --domain "$domain" >"$work/view.out" 2>&1 &
pids+=($!)
port=""
for _ in $(seq 100); do
  port="$(grep -o '"event":"listening","port":[0-9]*' "$work/view.out" | grep -o '[0-9]*$' || true)"
  [[ -n "$port" ]] && break
  sleep 0.1
done
[[ -n "$port" ]] || { echo "make_screenshot.sh: naoloop view did not listen:" >&2; cat "$work/view.out" >&2; exit 1; }

page="file://$here/live_view.html?ws=ws://127.0.0.1:$port"
node --experimental-websocket --no-warnings "$here/screenshot.mjs" "$page" "$work/shot.png" 1370 630 0.74 \
  "$settle_s" "$wait_s" &
shot=$!
pids+=($shot)
sleep 2
"$bin/naoloop" demo --domain "$domain" --image-size 640x480 >"$work/demo.out" 2>&1 &
pids+=($!)
sleep 5
"$bin/naoloop" sim-team --scenario kickoff --seconds 300 --domain "$domain" >"$work/team.out" 2>&1 &
pids+=($!)

status=0
wait "$shot" || status=$?
if [[ $status -ne 0 ]]; then
  echo "make_screenshot.sh: the page did not get ready (screenshot.mjs exit $status)" >&2
  exit 1
fi
mkdir -p "$(dirname "$out")"
mv "$work/shot.png" "$out"
echo "$out: $(stat -c %s "$out") bytes"
