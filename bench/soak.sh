#!/usr/bin/env bash
# Soak: three hours of simulated irregular sea through the process network (shipsim-launch),
# sampling every process's resident memory (VmRSS from /proc) every few seconds. Reports each
# process's growth after a warm-up per thousand integration steps (goal: under 1 kB per thousand
# steps, a rate the run is long enough to see: 216 000 steps, so such a leak adds 200 kB, well
# above the 4 kB page and the ~80 kB a clean process grows once) and the seq gaps of the log
# (shipsim-log gaps), and writes docs/results/soak.md. About 7 minutes on 2 cores; a bench, not
# in CI.
#
#   bench/soak.sh [--t-end S] [--interval S] [--warmup S] [--out DIR] [--doc FILE] [--set K=V]...
#
# The sea is the scenario's with Hs 0.6 m (--set wave.hs_m=0.6, replaced by any --set given): at
# its own Hs 1.0 m the A-2 capsizes at t = 1506 s (measured), which would end the soak early; at
# 0.6 m it lasts the 10800 s (bench/long_run_bench.sh).
# Runs inside a private network namespace when it can (root and unshare), like the tests.
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
. "$root/bench/provenance.sh"
provenance=$(provenance "$root")  # taken before the run: the tree it ran from
t_end=10800
interval=2
warmup=30
out="$root/out/soak"
doc="$root/docs/results/soak.md"
sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --t-end) t_end=$2; shift 2 ;;
    --interval) interval=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --doc) doc=$2; shift 2 ;;
    --set) sets+=("$2"); shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "soak.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
out=$(mkdir -p "$out" && cd "$out" && pwd)
doc=$(mkdir -p "$(dirname "$doc")" && cd "$(dirname "$doc")" && pwd)/$(basename "$doc")
bin=${SHIPSIM_BIN_DIR:-$root/build/bin}
export SHIPSIM_BIN_DIR="$bin"

if [ -z "${SHIPSIM_IN_NETNS:-}" ] && [ "$(id -u)" = 0 ] && command -v unshare >/dev/null; then
  again=()
  for kv in "${sets[@]+"${sets[@]}"}"; do again+=(--set "$kv"); done
  exec unshare -n env SHIPSIM_IN_NETNS=1 bash "$0" --t-end "$t_end" --interval "$interval" \
    --warmup "$warmup" --out "$out" --doc "$doc" "${again[@]+"${again[@]}"}"
fi
if [ -n "${SHIPSIM_IN_NETNS:-}" ]; then
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo
fi

# A private copy of the scenario: this run's processes are the ones whose command line names it.
scenario="$out/soak.ini"
sed "s|^hull = \.\./hulls/|hull = $root/hulls/|" "$root/scenarios/beam_sea_irregular.ini" > "$scenario"
[ ${#sets[@]} -gt 0 ] || sets=(wave.hs_m=0.6)
set_args=()
for kv in "${sets[@]}"; do set_args+=(--set "$kv"); done
rss_csv="$out/rss.csv"
echo "wall_s,process,pid,rss_kb" > "$rss_csv"

"$root/scripts/shipsim-launch" --scenario "$scenario" --set integrator.t_end="$t_end" "${set_args[@]}" \
  --out "$out/run" > "$out/launch.out" 2> "$out/launch.err" &
launcher=$!
t0=$(date +%s.%N)
while kill -0 "$launcher" 2>/dev/null; do
  now=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  for pid in $(pgrep -f -- "$out/"); do
    [ -r "/proc/$pid/status" ] || continue
    name=$(tr '\0' '\n' < "/proc/$pid/cmdline" 2>/dev/null | head -n 1)
    name=${name##*/}
    rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2>/dev/null)
    # The network's processes and its recorders; not the launcher's closing `shipsim-log summary`,
    # which reads the whole log after the run (its memory is the log's size, not a leak).
    case "$name" in shipsim-log) continue ;; shipsim-*|lcm-logger) ;; *) continue ;; esac
    [ -n "$rss" ] && echo "$now,$name,$pid,$rss" >> "$rss_csv"
  done
  sleep "$interval"
done
wait "$launcher"
status=$?
log="$out/run/run.lcmlog"
"$bin/shipsim-log" gaps "$log" > "$out/gaps.txt"
gaps_status=$?
"$bin/shipsim-log" summary "$log" --json > "$out/summary.json"

# Per process: RSS at the first sample after the warm-up, at the end (the last sample), the peak.
table=$(awk -F, -v w="$warmup" '
  NR > 1 && $1 >= w {
    key = $2
    if (!(key in first)) { first[key] = $4; t_first[key] = $1 }
    last[key] = $4; t_last[key] = $1
    if ($4 > peak[key]) peak[key] = $4
  }
  END {
    for (k in first)
      printf "| %s | %.0f–%.0f | %d | %d | %d | %+d |\n", k, t_first[k], t_last[k], first[k], last[k], peak[k], last[k] - first[k]
  }' "$rss_csv" | sort)
max_growth=$(awk -F'|' 'NF > 6 { g = $7 + 0; if (g > m) m = g } END { print m + 0 }' <<< "$table")
samples=$(($(wc -l < "$rss_csv") - 1))
json=$(cat "$out/summary.json")
field() { grep -o "\"$1\":[^,}]*" <<< "$json" | head -n 1 | cut -d: -f2; }
sim_t=$(grep -o '"final_state":{"t_s":[^,]*' <<< "$json" | cut -d: -f3)
wall=$(field wall_s)
states=$(field states)
trips=$(field force_round_trips)
capsized=$(field capsized)
missing=$(grep -o '"seq_gaps":{[^}]*}' <<< "$json")
# Steps after the warm-up: rk4 at the scenario's fixed h, the integration at a steady pace in wall
# time, so the window's share of the steps is its share of the integration's wall time.
h=$(awk -F= '/^h *=/ { gsub(/[ #].*/, "", $2); print $2 }' "$scenario" | tr -d ' ')
window=$(awk -F, -v w="$warmup" 'NR > 1 && $1 >= w { if (!s) s = $1; e = $1 } END { print e - s }' "$rss_csv")
kilosteps=$(awk -v t="${sim_t:-0}" -v h="${h:-0.05}" -v win="$window" -v wall="${wall:-1}" \
  'BEGIN { printf "%.1f", t / h * (win < wall ? win / wall : 1) / 1000 }')
per_kilostep=$(awk -v g="$max_growth" -v k="$kilosteps" 'BEGIN { printf "%.3f", (k > 0 ? g / k : 1e9) }')
leak_kb=$(awk -v k="$kilosteps" 'BEGIN { printf "%.0f", k }')  # what 1 kB per 1000 steps would add
verdict="met"
awk -v r="$per_kilostep" 'BEGIN { exit !(r < 1) }' || verdict="NOT met"

cat > "$doc" <<EOF
# Soak: $t_end s of simulated irregular sea in the process network

Generated by \`bench/soak.sh\` on $(date -u +%Y-%m-%d) from $provenance; rerun it to
regenerate. Scenario \`scenarios/beam_sea_irregular.ini\` (ITTC spectrum, Hs 1.0 m, Tp 7.4 s, 100
components, rk4 at h = 0.05 s) with \`integrator.t_end = $t_end\` and \`${sets[*]}\` (at Hs 1.0 m
this ship capsizes at t = 1506 s, which would end the soak), launched by
\`scripts/shipsim-launch\` (wave, hull, autopilot, integrator and the recorders) in a private network
namespace; resident memory (VmRSS) of every process sampled every $interval s ($samples samples).

- launcher exit status: $status; simulated time reached: ${sim_t:-?} s (capsized: ${capsized:-?});
  integration wall time ${wall:-?} s; ${states:-?} states; ${trips:-?} force round trips.
- RSS growth after a ${warmup} s warm-up (last sample minus the first after the warm-up): at most
  **${max_growth} kB** over all processes, over about ${kilosteps} thousand integration steps
  (${window} s of wall time): **${per_kilostep} kB per thousand steps**; goal under 1 kB per
  thousand steps: **${verdict}**. A leak of 1 kB per thousand steps would have added ${leak_kb} kB
  in this window; the run bounds any leak to the rate above (RSS moves in 4 kB pages, and a
  process's one-off growth, its buffers reaching their working size, counts against it here).
- \`shipsim-log gaps\`: exit status $gaps_status ($([ "$gaps_status" = 0 ] && echo "no seq gap on any channel" || echo "gaps found, see below")); the summary's
  \`seq_gaps\`: \`${missing}\`.

| process | window [s] | RSS after warm-up [kB] | RSS at the end [kB] | peak [kB] | growth [kB] |
|---|---|---|---|---|---|
$table

\`shipsim-log gaps\` of the run:

\`\`\`
$(cat "$out/gaps.txt")
\`\`\`
EOF
echo "soak: exit $status, t = ${sim_t:-?} s, max RSS growth ${max_growth} kB ($verdict), gaps exit $gaps_status; wrote $doc"
[ "$status" = 0 ] && [ "$gaps_status" = 0 ] && [ "$verdict" = met ]
