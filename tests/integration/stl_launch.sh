# A mesh hull through the process network: scenarios/modified_wigley_stl.ini (an STL hull with
# the user's mass, G and radii of gyration) launched over LCM gives the states shipsim-run gives
# in one process, bit for bit, and the launch with the user's coefficient keys too.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/modified_wigley_stl.ini" "$TMP/stl.ini"
for variant in computed user; do
  sets=(--set integrator.t_end=4)
  if [ "$variant" = user ]; then
    sets+=(--set ship.added_mass=5,20,30,0.05,0.5,0.5 --set ship.damping_linear=1,2,20,0.05,0.5,0.5
           --set ship.damping_quadratic=0,0,0,0.25,0,0)
  fi
  "$BIN/shipsim-run" --scenario "$TMP/stl.ini" "${sets[@]}" --out "$TMP/inproc-$variant" > /dev/null 2> "$TMP/run.err"
  rc=$?
  check "$variant: shipsim-run exit status 0 (was $rc: $(tail -n 1 "$TMP/run.err"))" [ "$rc" = 0 ]
  "$LAUNCH" --scenario "$TMP/stl.ini" "${sets[@]}" --out "$TMP/lcm-$variant" > /dev/null 2> "$TMP/launch.err"
  rc=$?
  check "$variant: shipsim-launch exit status 0 (was $rc: $(tail -n 1 "$TMP/launch.err"))" [ "$rc" = 0 ]
  "$BIN/shipsim-log" csv "$TMP/inproc-$variant/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/a.csv"
  "$BIN/shipsim-log" csv "$TMP/lcm-$variant/run.lcmlog" --channel SHIPSIM_STATE | awk -F, '!seen[$1]++' > "$TMP/b.csv"
  check "$variant: 81 states" [ "$(wc -l < "$TMP/a.csv")" = 82 ]
  check "$variant: network and one process bit-identical" cmp -s "$TMP/a.csv" "$TMP/b.csv"
  "$BIN/shipsim-log" summary "$TMP/lcm-$variant" --json > "$TMP/s.json"
  check "$variant: the network's summary names no seq gap" holds '[.seq_gaps[]] | add == 0' "$TMP/s.json"
done
finish
