# shipsim-log's tools on real logs: `info` prints a scenario that reruns the same case (a launched
# run rerun in process gives bit-identical states), `gaps` finds none in a clean log, `compare`
# gives 0 % for identical runs and a small difference between two methods, `csv` tabulates every
# channel it knows with a header of names and units, `plot` writes PNGs, and bad arguments are one
# line and exit status 2.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/default.ini"
LOG="$BIN/shipsim-log"
"$LAUNCH" --scenario "$TMP/default.ini" --method merson --set wave.height_m=3 \
  --set integrator.t_end=10 --out "$TMP/lcm" > /dev/null 2> "$TMP/stderr"
check "launch exit status 0 ($(tail -n 2 "$TMP/stderr"))" [ $? = 0 ]

# info: the resolved configuration as a scenario file; rerunning it gives the same states.
"$LOG" info "$TMP/lcm/run.lcmlog" > "$TMP/case.ini"
check "info: exit status 0" [ $? = 0 ]
check "info: holds the changed keys" bash -c "grep -qx 'method = merson' '$TMP/case.ini' && grep -qx 'height_m = 3' '$TMP/case.ini'"
check "info: names the answering autopilot" grep -q '^# answered by: shipsim-autopilot pd' "$TMP/case.ini"
(cd / && "$BIN/shipsim-run" --config "$TMP/case.ini" --out "$TMP/rerun" > /dev/null)
check "info: the scenario reruns (from another directory)" [ $? = 0 ]
# (each seq once: a state re-sent after run.rpc_retry_s is logged twice)
"$LOG" csv "$TMP/lcm/run.lcmlog" --channel SHIPSIM_STATE | awk -F, '!seen[$1]++' > "$TMP/a.csv"
"$LOG" csv "$TMP/rerun/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/b.csv"
check "info: the rerun's states are bit-identical (101 states)" \
  bash -c "[ \$(wc -l < '$TMP/a.csv') = 102 ] && cmp -s '$TMP/a.csv' '$TMP/b.csv'"
"$LOG" info "$TMP/rerun/run.lcmlog" | grep -v '^#' > "$TMP/case2.ini"
check "info: the rerun's configuration is the same" \
  cmp -s "$TMP/case2.ini" <(grep -v '^#' "$TMP/case.ini")

# gaps
"$LOG" gaps "$TMP/lcm/run.lcmlog" > "$TMP/gaps.txt"
check "gaps: exit status 0 on a clean log" [ $? = 0 ]
check "gaps: total missing 0" grep -qx 'total missing: 0' "$TMP/gaps.txt"
check "gaps: lists the states 0..100" grep -qE '^SHIPSIM_STATE +[0-9]+ +0 +100 +0 ' "$TMP/gaps.txt"
check "gaps: force requests per client" grep -q '^SHIPSIM_FORCE_REQUEST#' "$TMP/gaps.txt"
"$LOG" gaps "$TMP/lcm/run.lcmlog" --json > "$TMP/gaps.json"
check "gaps --json" grep -q '^{"missing":0,"channels":{' "$TMP/gaps.json"
# A log with a gap: the integrator skips every 7th SOLVER_STATS it would publish (the test-only
# SHIPSIM_TEST_DROP; nothing re-sends statistics), 14 of its 100; gaps exits 3 and lists them.
SHIPSIM_TEST_DROP=SHIPSIM_SOLVER_STATS:7 "$LAUNCH" --scenario "$TMP/default.ini" --set integrator.t_end=10 \
  --out "$TMP/lossy" > /dev/null 2> "$TMP/lossy.err"
check "lossy launch exit status 0 ($(tail -n 1 "$TMP/lossy.err"))" [ $? = 0 ]
"$LOG" gaps "$TMP/lossy/run.lcmlog" > "$TMP/gaps-lossy.txt"
check "gaps: exit status 3 when something is missing (docs/USER_GUIDE.md)" [ $? = 3 ]
check "gaps: the 14 missing statistics, total 14" bash -c \
  "grep -qE '^SHIPSIM_SOLVER_STATS +86 +[0-9]+ +[0-9]+ +14 +0 ' '$TMP/gaps-lossy.txt' && grep -qx 'total missing: 14' '$TMP/gaps-lossy.txt'"
check "gaps: the other channels complete" grep -qE '^SHIPSIM_STATE +[0-9]+ +0 +100 +0 ' "$TMP/gaps-lossy.txt"
"$LOG" gaps "$TMP/lossy/run.lcmlog" --json > "$TMP/gaps-lossy.json"
check "gaps --json: exit status 3, missing 14" bash -c "[ $? = 3 ] && jq -e '.missing == 14' '$TMP/gaps-lossy.json' > /dev/null"

# compare
"$LOG" compare "$TMP/rerun/run.lcmlog" "$TMP/lcm/run.lcmlog" --json > "$TMP/same.json"
check "compare: identical runs differ by 0 %" [ "$(grep -o '"percent":0[,}]' "$TMP/same.json" | wc -l)" = 2 ]
"$BIN/shipsim-run" --config "$TMP/default.ini" --method rk4 --set wave.height_m=3 \
  --set integrator.t_end=10 --out "$TMP/rk4" > /dev/null
"$LOG" compare "$TMP/rk4/run.lcmlog" "$TMP/lcm/run.lcmlog" --signals roll,yaw_rate,rudder > "$TMP/cmp.txt"
check "compare: exit status 0" [ $? = 0 ]
roll=$(awk '$1 == "roll" { print $2 }' "$TMP/cmp.txt")
check "compare: rk4 against merson, roll differs by 0 < $roll % < 1 %" \
  awk -v d="$roll" 'BEGIN { exit !(d > 0 && d < 1) }'
check "compare: three signals and the grid" bash -c \
  "grep -q '^yaw_rate ' '$TMP/cmp.txt' && grep -q '^rudder ' '$TMP/cmp.txt' && grep -q '^grid: 101 points from t = 0 to 10 s' '$TMP/cmp.txt'"

# csv: every channel it knows, a header of names with units
for ch in STATE SOLVER_STATS RUDDER_CMD EVENT; do
  "$LOG" csv "$TMP/lcm/run.lcmlog" --channel SHIPSIM_$ch > "$TMP/$ch.csv"
  check "csv $ch: exit status 0" [ $? = 0 ]
  check "csv $ch: header with seq,t_s" grep -q '^seq,t_s,' <(head -n 1 "$TMP/$ch.csv")
done
check "csv RUDDER_CMD: a row per state (101)" [ "$(tail -n +2 "$TMP/RUDDER_CMD.csv" | cut -d, -f1 | sort -un | wc -l)" = 101 ]
check "csv SOLVER_STATS: units in the names" grep -q ',h_s,.*,wall_step_s,wall_total_s$' <(head -n 1 "$TMP/SOLVER_STATS.csv")
check "csv EVENT: the end" grep -q ',0,1,"integrator","reached t_end' "$TMP/EVENT.csv"
# csv STATE: the water on deck (the state's V_deck) is the last column, after the 17 that were
# there before it (readers by position keep working); on a run that ships water over the bulwark
# (the capsize scenario, in process) its largest value is the summary's max_deck_water_m3, which
# the summary takes from the messages, not from the CSV.
check "csv STATE: deck_water_m3 last, the older columns in place" grep -qx \
  'seq,t_s,x_m,y_m,z_m,phi_rad,theta_rad,psi_rad,u_mps,v_mps,w_mps,p_radps,q_radps,r_radps,rudder_rad,rudder_cmd_rad,wave_elevation_m,deck_water_m3' \
  <(head -n 1 "$TMP/STATE.csv")
scenario_copy "$ROOT/scenarios/capsize.ini" "$TMP/capsize.ini"
"$BIN/shipsim-run" --scenario "$TMP/capsize.ini" --out "$TMP/deck" > /dev/null
"$LOG" csv "$TMP/deck/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/deck.csv"
"$LOG" summary "$TMP/deck/run.lcmlog" --json > "$TMP/deck.json"
deck_check=$(python3 - "$TMP/deck.csv" "$TMP/deck.json" <<'PY'
import csv, json, sys
column = max(float(r["deck_water_m3"]) for r in csv.DictReader(open(sys.argv[1])))
summary = json.load(open(sys.argv[2]))["max_deck_water_m3"]
print("column max %r, summary %r" % (column, summary))
sys.exit(0 if column == summary and column > 1 else 1)
PY
)
check "csv STATE: the deck water's maximum is the summary's ($deck_check)" [ $? = 0 ]

# plot
"$LOG" plot "$TMP/lcm/run.lcmlog" --out "$TMP/plots" > "$TMP/plot.out" 2>&1
check "plot: exit status 0 ($(tail -n 2 "$TMP/plot.out"))" [ $? = 0 ]
for f in motions rudder step_time stiffness; do
  check "plot: $f.png is a PNG" bash -c "[ \"\$(head -c 8 '$TMP/plots/$f.png' | od -An -tx1 | tr -d ' ')\" = 89504e470d0a1a0a ]"
done

# bad arguments: one line, exit status 2
expect_error "compare with one log" "compare: expected two logs (A REF), got 1" "$LOG" compare "$TMP/lcm/run.lcmlog"
expect_error "compare unknown signal" "unknown signal 'heel' (allowed: x, y, z, roll" \
  "$LOG" compare "$TMP/lcm/run.lcmlog" "$TMP/rk4/run.lcmlog" --signals roll,heel
expect_error "info of a missing log" "$TMP/nope.lcmlog: no such log file" "$LOG" info "$TMP/nope.lcmlog"
expect_error "csv of an unknown channel" "no tabulable messages on channel 'SHIPSIM_NOPE'" \
  "$LOG" csv "$TMP/lcm/run.lcmlog" --channel SHIPSIM_NOPE
expect_error "unknown command" "unknown command 'frob'" "$LOG" frob "$TMP/lcm/run.lcmlog"
sleep 0.2
check "no process left behind" [ -z "$(leftover_processes)" ]
finish
