# shipsim-run (one process) and shipsim-launch (the process network) give bit-identical
# trajectories for the same scenario: the default scenario in full, then every method of the
# registry (the list shipsim-run gives for an unknown method, so a new method is tested without
# editing this file) and one of each prefix, in fixed step and adaptive, over a short run.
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

# Every method, fixed and adaptive, in a changed sea (H 3 m reached after a 1 s ramp), 3 s.
"$BIN/shipsim-run" --config "$TMP/default.ini" --method no-such-method > /dev/null 2> "$TMP/methods.err"
methods=$(sed -n 's/.*unknown method (allowed: \(.*\)).*/\1/p' "$TMP/methods.err" | tr -d ',' |
  sed 's/arkode:<[A-Z]*>/arkode:ARKODE_DORMAND_PRINCE_7_4_5 arkode:ARKODE_SDIRK_5_3_4/; s|auto:<[A-Z]*>/<[A-Z]*>|auto:dopri5/kaps-rentrop|')
check "the registry's method list ($(echo $methods | wc -w) names: $methods)" [ "$(echo $methods | wc -w)" -ge 16 ]
tested=0
for m in $methods; do
  for mode in fixed adaptive; do
    sets=(--method "$m" --set integrator.mode=$mode --set integrator.t_end=3 --set wave.height_m=3
          --set wave.ramp_s=1 --set integrator.rtol=1e-6 --set integrator.atol=1e-8)
    tag=$(echo "$m-$mode" | tr ':/' '__')
    "$BIN/shipsim-run" --config "$TMP/default.ini" "${sets[@]}" --out "$TMP/inproc-$tag" > /dev/null 2> "$TMP/run.err"
    rc=$?
    if [ "$rc" = 2 ] && grep -qE "integrator.mode.*(chooses its own steps|has no error estimate)" "$TMP/run.err"; then
      # A mode the method does not have: the network must refuse it the same way, nothing run.
      "$LAUNCH" --scenario "$TMP/default.ini" "${sets[@]}" --out "$TMP/lcm-$tag" > /dev/null 2> "$TMP/launch.err"
      check "$m $mode: not offered, the launcher refuses it too (exit $?)" [ $? = 2 ]
      continue
    fi
    check "$m $mode: shipsim-run exit status 0 (was $rc: $(tail -n 1 "$TMP/run.err"))" [ "$rc" = 0 ]
    "$LAUNCH" --scenario "$TMP/default.ini" "${sets[@]}" --out "$TMP/lcm-$tag" > /dev/null 2> "$TMP/launch.err"
    rc=$?
    check "$m $mode: shipsim-launch exit status 0 (was $rc: $(tail -n 1 "$TMP/launch.err"))" [ "$rc" = 0 ]
    "$BIN/shipsim-log" csv "$TMP/inproc-$tag/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/a.csv"
    # (each seq once: a state re-sent after run.rpc_retry_s is logged twice)
    "$BIN/shipsim-log" csv "$TMP/lcm-$tag/run.lcmlog" --channel SHIPSIM_STATE | awk -F, '!seen[$1]++' > "$TMP/b.csv"
    check "$m $mode: 31 states" [ "$(wc -l < "$TMP/a.csv")" = 32 ]
    check "$m $mode: bit-identical" cmp -s "$TMP/a.csv" "$TMP/b.csv"
    tested=$((tested + 1))
  done
done
# fixed: all but the CVODE pair; adaptive: all but rk4 and kaps-rentrop-paper
check "both modes of nearly every method compared ($tested runs)" [ "$tested" -ge 26 ]

# Holding the ship as a tank does (issue 23): the beam sea at zero speed with the soft restraint
# and roll and pitch blocked, 20 s, in process and over the network; the same restraint summary.
scenario_copy "$ROOT/scenarios/beam_sea.ini" "$TMP/beam_sea.ini"
sets=(--set initial.speed_mps=0 --set autopilot.law=fixed --set integrator.t_end=20
      --set station_keeping.period_s=30,25,40 --set station_keeping.damping_ratio=0.2,0.1,0.3
      --set ship.blocked_dofs=pitch,roll)
"$BIN/shipsim-run" --config "$TMP/beam_sea.ini" "${sets[@]}" --out "$TMP/inproc-sk" > /dev/null
check "station keeping: shipsim-run exit status 0" [ $? = 0 ]
"$LAUNCH" --scenario "$TMP/beam_sea.ini" "${sets[@]}" --out "$TMP/lcm-sk" > /dev/null
check "station keeping: shipsim-launch exit status 0" [ $? = 0 ]
"$BIN/shipsim-log" csv "$TMP/inproc-sk/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/a.csv"
"$BIN/shipsim-log" csv "$TMP/lcm-sk/run.lcmlog" --channel SHIPSIM_STATE | awk -F, '!seen[$1]++' > "$TMP/b.csv"
check "station keeping: 201 states" [ "$(wc -l < "$TMP/a.csv")" = 202 ]
check "station keeping and blocked dofs: bit-identical" cmp -s "$TMP/a.csv" "$TMP/b.csv"
check "station keeping: the roll column never moves" \
  [ "$(awk -F, 'NR > 1 { print $6 }' "$TMP/a.csv" | sort -u | wc -l)" = 1 ]
"$BIN/shipsim-log" summary "$TMP/inproc-sk/run.lcmlog" | grep '^restraint' > "$TMP/sk-a.txt"
"$BIN/shipsim-log" summary "$TMP/lcm-sk/run.lcmlog" | grep '^restraint' > "$TMP/sk-b.txt"
check "station keeping: the summary reports the restraint ($(cat "$TMP/sk-a.txt"))" [ -s "$TMP/sk-a.txt" ]
check "station keeping: the same restraint summary both ways" cmp -s "$TMP/sk-a.txt" "$TMP/sk-b.txt"

# autopilot.sample_s (issue 25): the autopilot samples every 0.4 s, the states are logged every
# 0.1 s; the beam sea's PD autopilot steering, 10 s, both ways, and no RUDDER_CMD counted missing.
sets=(--set integrator.t_end=10 --set autopilot.sample_s=0.4 --set integrator.output_dt=0.1)
"$BIN/shipsim-run" --config "$TMP/beam_sea.ini" "${sets[@]}" --out "$TMP/inproc-ap" > /dev/null
check "sample_s: shipsim-run exit status 0" [ $? = 0 ]
"$LAUNCH" --scenario "$TMP/beam_sea.ini" "${sets[@]}" --out "$TMP/lcm-ap" > /dev/null
check "sample_s: shipsim-launch exit status 0" [ $? = 0 ]
"$BIN/shipsim-log" csv "$TMP/inproc-ap/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/a.csv"
"$BIN/shipsim-log" csv "$TMP/lcm-ap/run.lcmlog" --channel SHIPSIM_STATE | awk -F, '!seen[$1]++' > "$TMP/b.csv"
check "sample_s: 101 states" [ "$(wc -l < "$TMP/a.csv")" = 102 ]
check "sample_s: bit-identical" cmp -s "$TMP/a.csv" "$TMP/b.csv"
"$BIN/shipsim-log" gaps "$TMP/lcm-ap/run.lcmlog" > "$TMP/gaps.txt"
rc=$?
check "sample_s: no gaps over the network (exit $rc: $(tr '\n' ' ' < "$TMP/gaps.txt"))" [ "$rc" = 0 ]
finish
