# shipsim-run (one process) and shipsim-launch (the process network) give bit-identical
# trajectories for the same scenario.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/default.ini"
"$BIN/shipsim-run" --config "$TMP/default.ini" --out "$TMP/inproc" > /dev/null
check "shipsim-run exit status 0" [ $? = 0 ]
"$LAUNCH" --scenario "$TMP/default.ini" --out "$TMP/lcm" > /dev/null
check "shipsim-launch exit status 0" [ $? = 0 ]
"$BIN/shipsim-log" csv "$TMP/inproc/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/inproc.csv"
"$BIN/shipsim-log" csv "$TMP/lcm/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/lcm.csv"
check "601 states in process" [ "$(wc -l < "$TMP/inproc.csv")" = 602 ]
check "STATE trajectories bit-identical (17 digits)" cmp -s "$TMP/inproc.csv" "$TMP/lcm.csv"
# The same scenario with another method and a changed sea, to show it is not one lucky case.
for m in merson higham-hall; do
  "$BIN/shipsim-run" --config "$TMP/default.ini" --method $m --set integrator.t_end=20 \
    --set wave.height_m=3 --out "$TMP/inproc-$m" > /dev/null
  "$LAUNCH" --scenario "$TMP/default.ini" --method $m --set integrator.t_end=20 \
    --set wave.height_m=3 --out "$TMP/lcm-$m" > /dev/null
  "$BIN/shipsim-log" csv "$TMP/inproc-$m/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/a.csv"
  "$BIN/shipsim-log" csv "$TMP/lcm-$m/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/b.csv"
  check "$m: bit-identical" cmp -s "$TMP/a.csv" "$TMP/b.csv"
done
finish
