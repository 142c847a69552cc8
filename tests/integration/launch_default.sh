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
# Two buses (docs/PROTOCOL.md): the main bus's recorder, a node on the main bus like the wave and
# autopilot processes, receives no force message; the force bus's recorder gets them all; the
# summary of either log or of the run directory merges both.
check "the force bus has its own log" [ -s "$TMP/run/force.lcmlog" ]
check "no force message reached the main bus" bash -c "! grep -aq SHIPSIM_FORCE_ '$TMP/run/run.lcmlog'"
check "the force bus carries force messages only" bash -c \
  "! grep -ao 'SHIPSIM_[A-Z_]*' '$TMP/run/force.lcmlog' | grep -vq '^SHIPSIM_FORCE_RE'"
"$BIN/shipsim-log" summary "$TMP/run/force.lcmlog" --json > "$TMP/summary_force.json"
check "the summary of force.lcmlog is the run's" cmp -s "$TMP/run/summary.json" "$TMP/summary_force.json"
"$BIN/shipsim-log" summary "$TMP/run" --json > "$TMP/summary_dir.json"
check "the summary of the run directory is the run's" cmp -s "$TMP/run/summary.json" "$TMP/summary_dir.json"
check "no seq gaps" bash -c "! grep -o '\"seq_gaps\":{[^}]*}' '$TMP/run/summary.json' | grep -q ':[1-9]'"
check "transport is lcm" grep -q '"transport":"lcm"' "$TMP/run/summary.json"
check "every force call went over LCM" bash -c \
  "grep -o '\"force_round_trips\":[0-9]*' '$TMP/run/summary.json' | grep -q ':4800$'"
check "one progress line" [ "$(grep -c '^shipsim-launch: default.ini on udpm://' "$TMP/stdout")" = 1 ]
sleep 0.2
check "no process left behind" [ -z "$(leftover_processes)" ]
finish
