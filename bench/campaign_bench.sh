#!/usr/bin/env bash
# Campaign benchmark (issue 15): cases per hour of shipsim-campaign with 1 and 2 ranks (mpirun,
# or 1 and 2 threads without MPI) on bench/campaign/half_capsize.ini, where half the cases capsize
# within seconds and half run the whole exposure; the scheduler's overhead per case and the idle
# fraction; a static split of the same cases for comparison; the scaling estimate to 1,000 ranks
# (bench/campaign_scaling_model.cpp) from the measured case times and scheduler costs; and the
# example plan scenarios/campaigns/default_ship_headings.ini with its polar plots.
# Medians of RUNS runs (default 3), 1 and 2 ranks alternating so both see the same machine load.
# Writes docs/results/campaign_scaling.md and docs/results/campaign/*.png.
#   bench/campaign_bench.sh [RUNS]
set -eu
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/bench/provenance.sh"
provenance=$(provenance "$root")  # taken before the run: the tree it ran from
bin=${SHIPSIM_BIN_DIR:-$root/build/bin}
runs=${1:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
plan="$root/bench/campaign/half_capsize.ini"
example="$root/scenarios/campaigns/default_ship_headings.ini"
out="$root/docs/results/campaign_scaling.md"
mkdir -p "$root/docs/results/campaign"

mpi=()
if command -v mpirun > /dev/null && ldd "$bin/shipsim-campaign" | grep -q libmpi; then
  # Root needs --allow-run-as-root; 2 ranks on 2 shared cores need --oversubscribe; no core
  # binding, so a rank is not stuck on a core that other work loads.
  mpi=(mpirun --oversubscribe --bind-to none)
  [ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
fi
campaign() {  # campaign N OUT ARGS...
  local n=$1 dir=$2
  shift 2
  if [ ${#mpi[@]} -gt 0 ]; then
    "${mpi[@]}" -n "$n" "$bin/shipsim-campaign" --threads 1 --out "$dir" --quiet "$@" > "$dir.log" 2>&1
  else
    "$bin/shipsim-campaign" --threads "$n" --out "$dir" --quiet "$@" > "$dir.log" 2>&1
  fi
}
field() { sed -n "s/.*\"$2\":\([^,}]*\).*/\1/p" "$1/timing.json"; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

t_start=$(date +%s)
for i in $(seq "$runs"); do
  for n in 1 2; do
    campaign "$n" "$tmp/r$n-$i" --plan "$plan" --no-plots
    field "$tmp/r$n-$i" cases_per_hour >> "$tmp/cph$n"
    field "$tmp/r$n-$i" idle_fraction >> "$tmp/idle$n"
    field "$tmp/r$n-$i" scheduler_wait_per_request_s >> "$tmp/wait$n"
    field "$tmp/r$n-$i" dispatch_cpu_s_per_request >> "$tmp/dispatch$n"
    field "$tmp/r$n-$i" cores_obtained >> "$tmp/cores$n"
    field "$tmp/r$n-$i" append_s_per_row >> "$tmp/append$n"
    tail -n +3 "$tmp/r$n-$i/cases.csv" | awk -F, '{ print $(NF - 1) }' >> "$tmp/cpu_times"
    tail -n +3 "$tmp/r$n-$i/cases.csv" | awk -F, '{ print $(NF - 2) }' >> "$tmp/wall_times$n"
  done
done
cph1=$(median < "$tmp/cph1")
cph2=$(median < "$tmp/cph2")
speedup=$(awk -v a="$cph1" -v b="$cph2" 'BEGIN { printf "%.2f", b / a }')
idle2=$(median < "$tmp/idle2")
wait2=$(median < "$tmp/wait2")
dispatch2=$(median < "$tmp/dispatch2")
append2=$(median < "$tmp/append2")
cores1=$(median < "$tmp/cores1")
cores2=$(median < "$tmp/cores2")
per_core=$(awk -v a="$cph1" -v b="$cph2" -v c1="$cores1" -v c2="$cores2" 'BEGIN { printf "%.2f", (b / c2) / (a / c1) }')
results() { tail -n +3 "$1/cases.csv" | awk -F, -v OFS=, '{ NF -= 3; print }' | sort -t, -k1,1n; }
for i in $(seq "$runs"); do
  cmp -s <(results "$tmp/r1-$i") <(results "$tmp/r2-$i") || { echo "results differ, run $i" >&2; exit 1; }
done

# A static split of the last 2-rank run's cases (in id order: blocks, and round robin), timed by
# the cases' own CPU times, against dynamic scheduling of the same times (longest first is the
# best any order could do): the idle a static split would cost.
last="$tmp/r2-$runs/cases.csv"
static=$(tail -n +3 "$last" | sort -t, -k1,1n | awk -F, '
  { t[NR - 1] = $(NF - 1); n = NR }
  END {
    for (i = 0; i < n; ++i) { b[(i < n / 2) ? 0 : 1] += t[i]; r[i % 2] += t[i]; s += t[i] }
    mb = b[0] > b[1] ? b[0] : b[1]; mr = r[0] > r[1] ? r[0] : r[1]
    # dynamic, in id order: each case to the rank free first
    f[0] = f[1] = 0
    for (i = 0; i < n; ++i) { k = f[0] <= f[1] ? 0 : 1; f[k] += t[i] }
    md = f[0] > f[1] ? f[0] : f[1]
    printf "%.3f %.3f %.3f %.3f", 1 - s / (2 * mb), 1 - s / (2 * mr), 1 - s / (2 * md), s / n
  }')
read -r idle_block idle_rr idle_dyn mean_cpu <<< "$static"

# The example plan, 2 ranks, with its plots.
campaign 2 "$tmp/example" --plan "$example"
cp "$tmp/example/plots/"*.png "$root/docs/results/campaign/"
example_cases=$(field "$tmp/example" cases)
example_wall=$(field "$tmp/example" wall_s)
tail -n +3 "$tmp/example/cases.csv" | awk -F, '{ print $(NF - 1) }' > "$tmp/example_times"

model1=$("$bin/shipsim-campaign-model" "$tmp/cpu_times" "$(awk -v d="$dispatch2" -v a="$append2" 'BEGIN { print (d > a ? d - a : d) }')" \
  "$append2" "$wait2" 100000)
model2=$("$bin/shipsim-campaign-model" "$tmp/example_times" "$(awk -v d="$dispatch2" -v a="$append2" 'BEGIN { print (d > a ? d - a : d) }')" \
  "$append2" "$wait2" 100000)
model3=$("$bin/shipsim-campaign-model" "$tmp/cpu_times" "$(awk -v d="$dispatch2" -v a="$append2" 'BEGIN { print (d > a ? d - a : d) }')" \
  "$append2" "$wait2" 100000 0.01)
t_total=$(( $(date +%s) - t_start ))
load=$(cut -d' ' -f1-3 /proc/loadavg)
transport=$([ ${#mpi[@]} -gt 0 ] && echo "mpirun -n N (Open MPI, --bind-to none), 1 thread a rank" || echo "N local threads (built without MPI)")

{
  echo "# Campaign scaling (shipsim-campaign)"
  echo
  echo "Generated from $provenance."
  echo
  echo "Generated by \`bench/campaign_bench.sh $runs\` in ${t_total} s on $(nproc) cores (load average at the end: $load;"
  echo "other work on the machine shares the cores, so wall times carry its noise). Ranks: $transport."
  echo
  echo "## Speed-up on 2 ranks"
  echo
  echo "Plan \`bench/campaign/half_capsize.ini\`: 24 cases of the default ship in irregular beam seas, 12 at Hs 0.5 m"
  echo "(run the full 40 s) and 12 at Hs 4 m (capsize within seconds). Median of $runs runs each, 1 and 2 ranks alternating;"
  echo "every run's cases.csv was checked identical between 1 and 2 ranks (all but the timing columns)."
  echo
  echo "| ranks | cases per hour (median) | runs |"
  echo "|---|---|---|"
  echo "| 1 | $(printf '%.0f' "$cph1") | $(tr '\n' ' ' < "$tmp/cph1" | awk '{ for (i = 1; i <= NF; ++i) printf "%.0f ", $i }') |"
  echo "| 2 | $(printf '%.0f' "$cph2") | $(tr '\n' ' ' < "$tmp/cph2" | awk '{ for (i = 1; i <= NF; ++i) printf "%.0f ", $i }') |"
  echo
  echo "**Speed-up with 2 ranks: ${speedup}x** (goal 1.8x)."
  echo
  echo "Cores the runs obtained (the cases' CPU time over the wall time; below the rank count when other work shares"
  echo "the cores): $(printf '%.2f' "$cores1") with 1 rank, $(printf '%.2f' "$cores2") with 2. Cases per hour per core obtained, 2 ranks"
  echo "over 1: ${per_core} (1.0 = the scheduler loses nothing; the wall-clock speed-up reaches 1.8x only when 2 cores are free)."
  echo "On 2 free cores the measured idle fraction and wait per case give 2 (1 - idle) / (1 + wait / mean case time) ="
  echo "$(awk -v i="$idle2" -v w="$wait2" -v m="$mean_cpu" 'BEGIN { printf "%.2f", 2 * (1 - i) / (1 + w / m) }')x (the wait measured here includes the time the loaded machine took to schedule rank 0)."
  echo
  echo "## Scheduler overhead and load balance (2 ranks, medians)"
  echo
  echo "| quantity | value |"
  echo "|---|---|"
  echo "| a worker's wait for its next case (round trip to rank 0, incl. the dispatcher's 1 ms poll) | $(awk -v v="$wait2" 'BEGIN { printf "%.3g ms", 1e3 * v }') per case |"
  echo "| rank 0's CPU time per request (receive, record the row, answer) | $(awk -v v="$dispatch2" 'BEGIN { printf "%.3g us", 1e6 * v }') |"
  echo "| CPU time appending a row to cases.csv (write; fsync at most once a second) | $(awk -v v="$append2" 'BEGIN { printf "%.3g us", 1e6 * v }') |"
  echo "| mean CPU time per case | $(printf '%.3f' "$mean_cpu") s |"
  echo "| overhead per case: wait / mean case time | $(awk -v w="$wait2" -v m="$mean_cpu" 'BEGIN { printf "%.2f %%", 100 * w / m }') |"
  echo "| idle fraction, dynamic scheduling (measured: 1 - busy / (ranks x wall)) | $(awk -v v="$idle2" 'BEGIN { printf "%.1f %%", 100 * v }') |"
  echo "| idle fraction, dynamic, from the cases' CPU times (ideal transport) | $(awk -v v="$idle_dyn" 'BEGIN { printf "%.1f %%", 100 * v }') |"
  echo "| idle fraction, static split in blocks of case ids (same CPU times) | $(awk -v v="$idle_block" 'BEGIN { printf "%.1f %%", 100 * v }') |"
  echo "| idle fraction, static round robin (same CPU times) | $(awk -v v="$idle_rr" 'BEGIN { printf "%.1f %%", 100 * v }') |"
  echo
  echo "## Estimate up to 1,000 ranks"
  echo
  echo "\`bench/campaign_scaling_model.cpp\`: a discrete-event model of the scheduler (one master, FIFO, that records"
  echo "each row and answers each request; N workers) fed with the measured per-case CPU times (drawn with replacement),"
  echo "the master's measured cost per request and per row and the measured round trip; a campaign of 100,000 cases."
  echo "A single master saturates when N requests per mean case time reach its service rate, N_sat = mean case time /"
  echo "cost per request. Beyond that the design hands out guided chunks (at most 16 cases, shrinking to single cases at"
  echo "the end so the ranks finish together) whose rows go out in one write: the master's cost is then per chunk. The"
  echo "tool today dispatches single cases, enough up to N_sat; chunked dispatch is the step after (the model's right"
  echo "half), and past that one master per node forwarding to a root (a two-level tree)."
  echo
  echo "### The bench plan's case times"
  echo
  echo "$model1"
  echo
  echo "### The example plan's case times (60 s exposures)"
  echo
  echo "$model2"
  echo
  echo "### Cases 100 times shorter (a plan of 0.4 s exposures): where one master stops scaling"
  echo
  echo "$model3"
  echo
  echo "## Example plan"
  echo
  echo "\`scenarios/campaigns/default_ship_headings.ini\`: $example_cases cases on 2 ranks in $(printf '%.0f' "$example_wall") s."
  echo "Polar plots (angle: relative wave heading, 0 following; radius: speed; colour: capsize probability):"
  echo
  for f in "$root/docs/results/campaign/"polar_*.png; do echo "![$(basename "$f" .png)](campaign/$(basename "$f"))"; done
  echo
  echo "![probability against Hs](campaign/probability_vs_hs.png)"
} > "$out"
echo "wrote $out (${t_total} s; speed-up ${speedup}x)"
