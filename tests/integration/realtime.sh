# Real-time mode (shipsim-launch --realtime FACTOR): simulated time paced to the wall clock, the
# autopilot answering asynchronously; every overrun reported, the summary giving the fraction of
# intervals on time and the worst overrun. Lock-step stays the default.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/capsize.ini" "$TMP/capsize.ini"
field() {  # field FILE JQ-PATH
  jq -r "$2" "$1"
}

# (a) 10 s of the capsize scenario at 10x real time: the integration takes at least ~1 s of wall
# time (a lower bound holds on a loaded machine), the autopilot answers, t_end is reached.
"$LAUNCH" --scenario "$TMP/capsize.ini" --realtime 10 --set integrator.t_end=10 --out "$TMP/rt10" \
  > "$TMP/rt10.out" 2> "$TMP/rt10.err"
rc=$?
S=$TMP/rt10/summary.json
check "x10: launcher exit 0 (was $rc; $(tail -n 2 "$TMP/rt10.err"))" [ "$rc" = 0 ]
check "x10: summary has the realtime block" [ "$(field "$S" '.realtime | type')" = object ]
check "x10: factor 10 requested" [ "$(field "$S" '.realtime.factor')" = 10 ]
check "x10: 100 intervals" [ "$(field "$S" '.realtime.intervals')" = 100 ]
# The three figures must tell one story: the fraction on time is the share of intervals without
# an overrun, the worst overrun is zero exactly when there was none.
check "x10: fraction on time = 1 - overruns / intervals ($(field "$S" '.realtime.fraction_on_time'), $(field "$S" '.realtime.overruns') overruns)" \
  holds '(.realtime.fraction_on_time - (1 - .realtime.overruns / .realtime.intervals) | fabs) < 1e-9' "$S"
check "x10: worst overrun > 0 exactly when an interval overran ($(field "$S" '.realtime.worst_overrun_s') s)" \
  holds '(.realtime.overruns > 0) == (.realtime.worst_overrun_s > 0)' "$S"
# (How many intervals are on time at 10x depends on the machine's load: 47 % to 100 % measured on
# 2 shared cores, so it is reported, not bounded; the pacing bounds are the wall-time ones.)
check "x10: paced: wall time $(field "$S" '.wall_s') s >= 0.95 x 10/10 s" holds '.wall_s >= 0.95' "$S"
check "x10: reached t_end = 10 s" holds '.final_state.t_s == 10 and .end.node == "integrator"' "$S"
check "x10: the autopilot answered (rudder commands in the log)" \
  holds '.messages.SHIPSIM_RUDDER_CMD >= 100 and (.autopilot | startswith("shipsim-autopilot"))' "$S"
check "x10: asynchronous: the held command answers the previous state (k >= 1: >= 1 interval old)" \
  holds '.realtime.mean_command_age_intervals >= 0.99' "$S"
check "x10: pacing: the integrator ran no faster than 10x" \
  holds '.realtime_factor <= 10.5' "$S"
"$BIN/shipsim-log" csv "$TMP/rt10/run.lcmlog" --channel SHIPSIM_SOLVER_STATS > "$TMP/rt10.csv"
check "x10: every interval's lateness is in the log (late_s, overruns columns)" \
  bash -c "head -1 '$TMP/rt10.csv' | grep -q ',rudder_seq,realtime_factor,late_s,overruns,worst_overrun_s,' &&
           [ \$(tail -n +2 '$TMP/rt10.csv' | wc -l) = 100 ]"
# The summary's counts are the log's: late intervals counted, the worst the largest late_s.
check "x10: the summary's overruns and worst overrun are the log's late_s" bash -c "
  awk -F, -v n_sum=$(field "$S" '.realtime.overruns') -v w_sum=$(field "$S" '.realtime.worst_overrun_s') '
    NR == 1 { for (i = 1; i <= NF; i++) c[\$i] = i; next }
    { if (\$c[\"late_s\"] > 0) n++; if (\$c[\"late_s\"] > w) w = \$c[\"late_s\"] }
    END { d = w - w_sum; if (d < 0) d = -d; exit !(n == n_sum && d <= 1e-6 * (w_sum > 1 ? w_sum : 1)) }' '$TMP/rt10.csv'"
"$BIN/shipsim-log" summary "$TMP/rt10/run.lcmlog" > "$TMP/rt10.txt"
check "x10: the text summary has the real-time line" \
  grep -qE '^real time   factor 10 requested: 100 intervals, [0-9]+ overruns \([0-9.]+ % on time\), worst overrun' "$TMP/rt10.txt"

# (b) An impossible factor: 5000x with rk4 over LCM leaves 20 us per interval for 8 round trips.
# Every interval is late, each one reported, and the run still completes with exact time.
"$LAUNCH" --scenario "$TMP/capsize.ini" --realtime 5000 --set integrator.t_end=5 --out "$TMP/rt5000" \
  > "$TMP/rt5000.out" 2> "$TMP/rt5000.err"
rc=$?
S=$TMP/rt5000/summary.json
check "x5000: launcher exit 0 (was $rc; $(tail -n 2 "$TMP/rt5000.err"))" [ "$rc" = 0 ]
check "x5000: overruns > 0 ($(field "$S" '.realtime.overruns'))" holds '.realtime.overruns > 0' "$S"
check "x5000: worst overrun > 0 ($(field "$S" '.realtime.worst_overrun_s') s)" holds '.realtime.worst_overrun_s > 0' "$S"
check "x5000: fraction on time < 1 ($(field "$S" '.realtime.fraction_on_time'))" holds '.realtime.fraction_on_time < 1' "$S"
check "x5000: the run completed at t_end = 5 s" holds '.final_state.t_s == 5' "$S"
check "x5000: fraction on time = 1 - overruns / intervals" \
  holds '(.realtime.fraction_on_time - (1 - .realtime.overruns / .realtime.intervals) | fabs) < 1e-9' "$S"
# 20 us per interval cannot hold 8 LCM round trips of tens of us each: nearly every one is late.
check "x5000: nearly every interval late (fraction on time <= 0.1)" holds '.realtime.fraction_on_time <= 0.1' "$S"
"$BIN/shipsim-log" csv "$TMP/rt5000/run.lcmlog" --channel SHIPSIM_SOLVER_STATS > "$TMP/rt5000.csv"
check "x5000: the per-interval late_s add up to the overrun count" bash -c "
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[\$i] = i; next }
           { if (\$c[\"late_s\"] > 0) n++; last = \$c[\"overruns\"] }
           END { exit !(n > 0 && n == last) }' '$TMP/rt5000.csv'"

# (c) Lock-step is still the default: no real-time fields, the command answers its own state.
"$LAUNCH" --scenario "$TMP/capsize.ini" --set integrator.t_end=2 --out "$TMP/lockstep" > /dev/null 2>&1
S=$TMP/lockstep/summary.json
check "lock-step: exit 0" [ -s "$S" ]
check "lock-step: realtime is null" [ "$(field "$S" '.realtime')" = null ]
"$BIN/shipsim-log" summary "$TMP/lockstep/run.lcmlog" > "$TMP/lockstep.txt"
check "lock-step: no real-time line" bash -c "! grep -q '^real time' '$TMP/lockstep.txt'"
"$BIN/shipsim-log" csv "$TMP/lockstep/run.lcmlog" --channel SHIPSIM_SOLVER_STATS > "$TMP/lockstep.csv"
check "lock-step: rudder_seq = seq, no lateness, factor 0" bash -c "
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[\$i] = i; next }
           { n++; if (\$c[\"rudder_seq\"] != \$1 || \$c[\"late_s\"] != 0 || \$c[\"realtime_factor\"] != 0) bad++ }
           END { exit !(n == 20 && bad == 0) }' '$TMP/lockstep.csv'"

# In process (shipsim-run) the command is available at once: real time paces the run but the
# trajectory is the lock-step one, bit for bit.
"$BIN/shipsim-run" --config "$TMP/capsize.ini" --set integrator.t_end=2 --out "$TMP/inproc" > /dev/null
"$BIN/shipsim-run" --config "$TMP/capsize.ini" --set integrator.t_end=2 --set run.realtime_factor=5 \
  --out "$TMP/inproc-rt" > /dev/null
S=$TMP/inproc-rt/summary.json
check "in process x5: paced (wall $(field "$S" '.wall_s') s >= 0.95 x 1.9/5 s)" holds '.wall_s >= 0.361' "$S"
check "in process x5: command of the same instant" holds '.realtime.mean_command_age_intervals == 0' "$S"
"$BIN/shipsim-log" csv "$TMP/inproc/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/a.csv"
"$BIN/shipsim-log" csv "$TMP/inproc-rt/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/b.csv"
check "in process x5: trajectory bit-identical to lock-step" cmp -s "$TMP/a.csv" "$TMP/b.csv"

# (d) The autopilot dies mid-run in real-time mode: nothing waits for it, but a state unanswered
# for run.node_timeout_s (1 s here) ends the run with an error naming it.
cp "$TMP/capsize.ini" "$TMP/killed.ini"
"$LAUNCH" --scenario "$TMP/killed.ini" --realtime 1 --set integrator.t_end=60 \
  --set run.node_timeout_s=1 --out "$TMP/killed" > "$TMP/killed.out" 2> "$TMP/killed.err" &
launcher=$!
pilot=""
for _ in $(seq 1 100); do
  pilot=$(pgrep -f -- "shipsim-autopilot --config $TMP/killed.ini" || true)
  [ -n "$pilot" ] && grep -q "started" "$TMP/killed.out" 2>/dev/null && break
  sleep 0.1
done
sleep 1.5  # well into the run
check "killed: the autopilot process was found" [ -n "$pilot" ]
signal_and_wait KILL "$pilot" "$launcher"
check "killed: the launcher exits 1 (rc $rc)" [ "$rc" = 1 ]
# Real time looks for silence once per interval (output_dt / factor, the factor is 1 here), when
# it publishes a state: the first state left unanswered was published at most one interval before
# the kill or after it, and its deadline is seen at the first look past it.
interval=$(resolved integrator.output_dt "$TMP/killed/run.lcmlog")
check_detection killed "$TMP/killed/run.lcmlog" "$TMP/killed.out" "$interval" \
  "$(awk -v i="$interval" 'BEGIN { print 2 * i }')"
check "killed: the error names the autopilot" grep -q "autopilot silent for .* (real-time mode)" "$TMP/killed.err"
check "killed: the log's last event is the error from autopilot" \
  holds '.end.kind == "error" and .end.node == "autopilot"' "$TMP/killed/summary.json"

# Bad factors: one line, exit 2, nothing written.
for bad in 0 -1 abc 1e9; do
  "$LAUNCH" --scenario "$TMP/capsize.ini" --realtime "$bad" --out "$TMP/bad" > /dev/null 2> "$TMP/bad.err"
  rc=$?
  check "--realtime $bad: exit 2 (was $rc), one line" \
    bash -c "[ $rc = 2 ] && [ \$(wc -l < '$TMP/bad.err') = 1 ] && [ ! -e '$TMP/bad' ]"
done
"$BIN/shipsim-run" --config "$TMP/capsize.ini" --set run.realtime_factor=-1 --out "$TMP/bad" \
  > /dev/null 2> "$TMP/bad.err"
rc=$?
check "run.realtime_factor=-1: exit 2 (was $rc), names the key" \
  bash -c "[ $rc = 2 ] && grep -q 'run.realtime_factor' '$TMP/bad.err' && [ ! -e '$TMP/bad' ]"
sleep 0.2
check "no process left behind" [ -z "$(leftover_processes)" ]
finish
