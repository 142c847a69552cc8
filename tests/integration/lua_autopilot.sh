# A swapped autopilot written in Lua (autopilot/examples/lua, Debian's liblcm-lua) steers the ship
# through the process network: the launch succeeds, every RUDDER_CMD in the log is the Lua
# autopilot's, the summary names it, the ship holds its course in the beam swell, and the trajectory
# is bit-identical to the built-in pd law's in one process (the Lua law computes the same numbers).
# A swapped autopilot that never answers is named as the silent node within the node timeout.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/default.ini"
LUA_AP="$ROOT/autopilot/examples/lua/shipsim-autopilot-lua"
name="lua-test $TMP"
"$LAUNCH" --scenario "$TMP/default.ini" --set integrator.t_end=30 --out "$TMP/lua" \
  --autopilot "'$LUA_AP' --name '$name'" > "$TMP/stdout" 2> "$TMP/stderr"
rc=$?
check "launch with the Lua autopilot: exit status 0 (was $rc; $(tail -n 3 "$TMP/stderr"))" [ "$rc" = 0 ]
check "the run reached t_end = 30 s" grep -q '"final_state":{"t_s":30,' "$TMP/lua/summary.json"
check "the summary names the Lua autopilot" grep -qF "\"autopilot\":\"$name\"" "$TMP/lua/summary.json"
"$BIN/shipsim-log" csv "$TMP/lua/run.lcmlog" --channel SHIPSIM_RUDDER_CMD > "$TMP/cmd.csv"
answers=$(tail -n +2 "$TMP/cmd.csv" | cut -d, -f1 | sort -un | wc -l)
check "one answer per state, t = 0 to 30 s (301, got $answers)" [ "$answers" = 301 ]
check "every RUDDER_CMD is the Lua autopilot's" \
  [ "$(tail -n +2 "$TMP/cmd.csv" | grep -cvF ",\"$name\"")" = 0 ]
check "no seq gaps" bash -c "! grep -o '\"seq_gaps\":{[^}]*}' '$TMP/lua/summary.json' | grep -q ':[1-9]'"
# (A state re-sent after run.rpc_retry_s, e.g. seq 0 before the autopilot had subscribed, is
# logged twice: keep each seq once.)
"$BIN/shipsim-log" csv "$TMP/lua/run.lcmlog" --channel SHIPSIM_STATE | awk -F, '!seen[$1]++' > "$TMP/lua.csv"
max_yaw=$(awk -F, 'NR > 1 { a = $8 < 0 ? -$8 : $8; if (a > m) m = a } END { printf "%.3f", m * 57.29577951 }' "$TMP/lua.csv")
check "the ship holds its course: max |yaw| $max_yaw deg < 3 deg" awk -v m="$max_yaw" 'BEGIN { exit !(m < 3) }'
"$BIN/shipsim-run" --config "$TMP/default.ini" --set integrator.t_end=30 --out "$TMP/inproc" > /dev/null
"$BIN/shipsim-log" csv "$TMP/inproc/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/inproc.csv"
check "states bit-identical to the built-in pd law (17 digits)" cmp -s "$TMP/lua.csv" "$TMP/inproc.csv"
"$BIN/shipsim-log" compare "$TMP/lua/run.lcmlog" "$TMP/inproc/run.lcmlog" --signals roll,yaw_rate --json > "$TMP/compare.json"
check "shipsim-log compare: 0 % for roll and yaw rate" \
  [ "$(grep -o '"percent":0[,}]' "$TMP/compare.json" | wc -l)" = 2 ]
sleep 0.2
check "no process left behind ($(leftover_processes | tr '\n' ' '))" [ -z "$(leftover_processes)" ]

# An autopilot command that exits at once: the integrator names the silent autopilot
# run.node_timeout_s after it first published the state (seq 0) that nobody answers; the time
# the other nodes take to start (the hull's tables) is not part of it.
"$LAUNCH" --scenario "$TMP/default.ini" --set run.node_timeout_s=1 --out "$TMP/silent" \
  --autopilot "exit 0" > "$TMP/stdout2" 2> "$TMP/stderr2"
rc=$?
check "silent autopilot: exit status 1 (was $rc)" [ "$rc" = 1 ]
check "silent autopilot: the error names it ($(tail -n 1 "$TMP/stderr2"))" grep -q "autopilot silent" "$TMP/stderr2"
t_signal=$(log_time "$TMP/silent/run.lcmlog" SHIPSIM_STATE "$TMP/stderr2" first)
check_detection "silent autopilot" "$TMP/silent/run.lcmlog" "$TMP/stdout2" 0 0 \
  "$TMP/silent/run.lcmlog" SHIPSIM_STATE "$TMP/stderr2"
check "silent autopilot: the log ends with the error event" \
  grep -q '"end":{"kind":"error","t_s":[^,]*,"node":"autopilot"' "$TMP/silent/summary.json"
sleep 0.2
check "no process left behind ($(leftover_processes | tr '\n' ' '))" [ -z "$(leftover_processes)" ]
finish
