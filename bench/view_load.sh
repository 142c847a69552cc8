#!/usr/bin/env bash
# shipsim-view's file size and load time (issue 16: a one-hour log gives a file that opens in under
# 3 s). For the default run (60 s), the default scenario run for an hour, and the irregular beam sea
# (100 components, Hs 0.6 m as bench/long_run_bench.sh) for an hour: the HTML's size, and in headless
# chromium (SwiftShader) the median over RUNS loads of the time from navigation start to the data
# parsed and to the first frame drawn (the page's performance.now()), the cost of that first
# render call (SwiftShader compiles the shaders in it), and the
# browser's whole wall time (its start included). Ratios are against the default run, measured in
# the same invocation. Writes docs/results/view_load.md.
#   bench/view_load.sh [RUNS]
set -eu
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/bench/provenance.sh"
provenance=$(provenance "$root")  # taken before the run: the tree it ran from
bin=${SHIPSIM_BIN_DIR:-$root/build/bin}
runs=${1:-3}
chromium=$(command -v chromium) || { echo "view_load.sh: chromium is not installed (scripts/bootstrap)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

attr() { grep -o '<body[^>]*>' "$1" | grep -o " data-$2=\"[^\"]*\"" | sed 's/^[^"]*"//; s/"$//'; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

cases=(default hour irregular_hour)
declare -A args=(
  [default]="--config $root/scenarios/default.ini"
  [hour]="--config $root/scenarios/default.ini --set integrator.t_end=3600"
  [irregular_hour]="--config $root/scenarios/beam_sea_irregular.ini --set integrator.t_end=3600 --set wave.components=100 --set wave.hs_m=0.6"
)
declare -A bytes states parsed first frame wall
for c in "${cases[@]}"; do
  # shellcheck disable=SC2086
  "$bin/shipsim-run" ${args[$c]} --out "$tmp/$c" > /dev/null
  json=$("$bin/shipsim-view" "$tmp/$c/run.lcmlog" --out "$tmp/$c/view.html" --json)
  bytes[$c]=$(echo "$json" | grep -o '"bytes":[0-9]*' | cut -d: -f2)
  states[$c]=$(echo "$json" | grep -o '"states":[0-9]*' | cut -d: -f2)
  : > "$tmp/$c/p"; : > "$tmp/$c/f"; : > "$tmp/$c/r"; : > "$tmp/$c/w"
  for i in $(seq "$runs"); do
    t0=$(date +%s.%N)
    timeout 300 "$chromium" --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
      --user-data-dir="$tmp/profile" --no-first-run --window-size=1400,800 --dump-dom \
      "file://$tmp/$c/view.html#paused" > "$tmp/$c/dom" 2> /dev/null
    t1=$(date +%s.%N)
    [ "$(attr "$tmp/$c/dom" ready)" = 1 ] || { echo "view_load.sh: $c: the page did not draw" >&2; exit 1; }
    attr "$tmp/$c/dom" parsed-ms >> "$tmp/$c/p"
    attr "$tmp/$c/dom" load-ms >> "$tmp/$c/f"
    attr "$tmp/$c/dom" render-ms >> "$tmp/$c/r"
    awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }' >> "$tmp/$c/w"
  done
  parsed[$c]=$(median < "$tmp/$c/p"); first[$c]=$(median < "$tmp/$c/f")
  frame[$c]=$(median < "$tmp/$c/r"); wall[$c]=$(median < "$tmp/$c/w")
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

out="$root/docs/results/view_load.md"
{
  echo "# shipsim-view: file size and load time"
  echo
  echo "Generated from $provenance."
  echo
  echo "Written by \`bench/view_load.sh $runs\` (medians of $runs loads in headless chromium $("$chromium" --version 2>/dev/null | awk '{print $2}'),"
  echo "WebGL through SwiftShader, window 1400x800; $(nproc) cores, load average $load_before before and"
  echo "$load_after after: the machine is shared, so the times are upper bounds). Times are the page's own,"
  echo "from navigation start; the first render call includes SwiftShader's shader compilation; \"browser"
  echo "wall\" is the whole headless chromium process, its start included."
  echo
  echo "| run | states | file [MB] | data parsed [ms] | first frame [ms] | first frame's render call [ms] | browser wall [s] | first frame / default |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
  for c in "${cases[@]}"; do
    printf "| %s | %s | %.2f | %s | %s | %s | %.1f | %.2f |\n" "$c" "${states[$c]}" \
      "$(awk -v b="${bytes[$c]}" 'BEGIN { print b / 1048576 }')" "${parsed[$c]}" "${first[$c]}" \
      "${frame[$c]}" "${wall[$c]}" "$(awk -v a="${first[$c]}" -v b="${first[default]}" 'BEGIN { print a / b }')"
  done
} > "$out"
cat "$out"
