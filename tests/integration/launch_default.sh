# The default launch: four processes and lcm-logger on a private URL; the log holds every channel
# and its summary is the launcher's summary.json.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/default.ini"
"$LAUNCH" --scenario "$TMP/default.ini" --out "$TMP/run" > "$TMP/stdout" 2> "$TMP/stderr"
rc=$?
check "launcher exit status 0 (was $rc; $(tail -n 3 "$TMP/stderr"))" [ "$rc" = 0 ]
check "the log exists" [ -s "$TMP/run/run.lcmlog" ]
check "summary.json exists" [ -s "$TMP/run/summary.json" ]
"$BIN/shipsim-log" summary "$TMP/run/run.lcmlog" --json > "$TMP/summary_again.json"
check "summary.json equals the log's summary" cmp -s "$TMP/run/summary.json" "$TMP/summary_again.json"
for ch in WAVE_FIELD HULL_PROPERTIES FORCE_REQUEST FORCE_REPLY STATE RUDDER_CMD SOLVER_STATS EVENT RUN_INFO; do
  check "the log holds SHIPSIM_$ch" grep -q "\"SHIPSIM_$ch\":[1-9]" "$TMP/run/summary.json"
done
check "the run reached t_end = 60 s" grep -q '"final_state":{"t_s":60,' "$TMP/run/summary.json"
check "no seq gaps" bash -c "! grep -o '\"seq_gaps\":{[^}]*}' '$TMP/run/summary.json' | grep -q ':[1-9]'"
check "transport is lcm" grep -q '"transport":"lcm"' "$TMP/run/summary.json"
check "every force call went over LCM" bash -c \
  "grep -o '\"force_round_trips\":[0-9]*' '$TMP/run/summary.json' | grep -q ':4800$'"
check "one progress line" [ "$(grep -c '^shipsim-launch: default.ini on udpm://' "$TMP/stdout")" = 1 ]
sleep 0.2
check "no process left behind" [ -z "$(leftover_processes)" ]
finish
