#!/usr/bin/env bash
# "Where the stiffness is" (issue 13), the section of docs/RESULTS.md that bench/study.sh appends:
# the spectrum of the capsize study's rk4 run (shipsim-log eigen), a sweep of the steering-gear
# time constant T against the step h, and the paper's lagged added-mass form (its eq. 17) against
# the mass matrix (shipsim-study --sweep), each in process on the cores; then
# bench/stiffness_section.py writes the Markdown from their JSON (no number typed by hand).
#   bench/stiffness_study.sh CAPSIZE_STUDY_DIR OUT.md FIGURES_DIR [JSON_DIR]
# CAPSIZE_STUDY_DIR: a shipsim-study --out of scenarios/capsize.ini (its study.json and its
# runs/rk4.inproc log); the figures go to FIGURES_DIR (named capsize_eigen.png, capsize_hT_*.png),
# the sweeps' and the spectrum's JSON to JSON_DIR if given. Binaries: $SHIPSIM_BIN_DIR, default
# build/bin of this checkout. Run from anywhere; scenario paths are the checkout's.
set -eu
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${SHIPSIM_BIN_DIR:-$root/build/bin}
if [ $# -lt 3 ] || [ $# -gt 4 ]; then
  echo "stiffness_study.sh: usage: CAPSIZE_STUDY_DIR OUT.md FIGURES_DIR [JSON_DIR]" >&2
  exit 2
fi
study_dir=$1 out=$2 figures=$3 json_dir=${4:-}
[ -f "$study_dir/study.json" ] || { echo "stiffness_study.sh: $study_dir/study.json: not found (run shipsim-study first)" >&2; exit 2; }
log="$study_dir/runs/rk4.inproc/run.lcmlog"
[ -f "$log" ] || { echo "stiffness_study.sh: $log: not found (the study must include rk4 in process)" >&2; exit 2; }
for tool in shipsim-study shipsim-log; do
  [ -x "$bin/$tool" ] || { echo "stiffness_study.sh: $bin/$tool not found (build first, or set SHIPSIM_BIN_DIR)" >&2; exit 2; }
done
command -v python3 >/dev/null || { echo "stiffness_study.sh: python3 not found (scripts/bootstrap installs it)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
start=$(date +%s)
cd "$root"
# A step that fails says why (its output is in $tmp, removed on exit).
step() {  # NAME ERRFILE COMMAND...
  local name=$1 err=$2
  shift 2
  if ! "$@"; then
    echo "stiffness_study.sh: $name failed: $(tail -n 3 "$err" 2>/dev/null | tr '\n' ' ')" >&2
    exit 1
  fi
}

# The spectrum along the capsize run, every second (a state every output_dt, the Jacobian by
# central differences: about 0.05 s each).
step "shipsim-log eigen" "$tmp/eigen.err" bash -c '"$0" eigen "$1" --every 1 --json --png "$2/capsize_eigen.png" > "$2/eigen.json" 2> "$2/eigen.err"' \
  "$bin/shipsim-log" "$log" "$tmp"
# The steering gear against the step: T from the scenario's 1 s down to 0.01 s (its pole -1/T sets
# h|lambda| = h/T), h from half the scenario's to twice it; the paper's Table 2 methods and rk4.
methods="rk4,merson,higham-hall,gauss-legendre-2,radau-iia-3,sdirk4"
step "the h x T sweep" "$tmp/hT.err" bash -c '"$0" --scenario scenarios/capsize.ini --methods "$1" \
  --sweep h=0.025,0.05,0.1 --sweep rudder.time_constant_s=0.01,0.1,1 --out "$2/hT" > /dev/null 2> "$2/hT.err"' \
  "$bin/shipsim-study" "$methods" "$tmp"
# The paper's eq. 17 read literally (coupled accelerations lagged) against the mass matrix.
step "the added-mass-form sweep" "$tmp/form.err" bash -c '"$0" --scenario scenarios/capsize.ini --methods "$1" \
  --sweep forces.added_mass_form=mass-matrix,lagged-rhs --out "$2/form" > /dev/null 2> "$2/form.err"' \
  "$bin/shipsim-study" "$methods,scraton,kaps-rentrop" "$tmp"
elapsed=$(( $(date +%s) - start ))

mkdir -p "$figures"
cp "$tmp/capsize_eigen.png" "$figures/capsize_eigen.png"
for f in "$tmp/hT/figures"/sweep_*.png; do
  [ -e "$f" ] || continue
  b=$(basename "$f" .png)
  cp "$f" "$figures/capsize_hT_${b#sweep_}.png"
done
# The spectrum's log path is this run's temporary one: name it relative to the study instead.
jq --arg l "runs/rk4.inproc/run.lcmlog" '.log = $l' "$tmp/eigen.json" > "$tmp/eigen_rel.json"
if [ -n "$json_dir" ]; then
  mkdir -p "$json_dir"
  cp "$tmp/eigen_rel.json" "$json_dir/stiffness_capsize_spectrum.json"
  cp "$tmp/hT/sweep.json" "$json_dir/stiffness_capsize_hT.json"
  cp "$tmp/form/sweep.json" "$json_dir/stiffness_capsize_added_mass_form.json"
fi
step "stiffness_section.py" /dev/null python3 "$root/bench/stiffness_section.py" --study "$study_dir/study.json" --spectrum "$tmp/eigen_rel.json" \
  --hT "$tmp/hT/sweep.json" --form "$tmp/form/sweep.json" --figures "results/figures" \
  --elapsed "$elapsed" --out "$out"
echo "stiffness_study.sh: wrote $out in ${elapsed} s" >&2
