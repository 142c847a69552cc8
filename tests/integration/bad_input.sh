# A malformed scenario, an unknown key, a bad value, an unknown method and a broken hull file each
# give one line naming the file (and line) or the override, and exit status 2; nothing is written.
. "$(dirname "$0")/lib.sh"
printf '[integrator]\nh = 0.05\nthis line is wrong\n' > "$TMP/malformed.ini"
printf '[integrator]\nmethod = rk4\nstep = 0.1\n' > "$TMP/unknown.ini"
printf 'shipsim-hull 1\nlpp 10\nbeam 2\ndepth 1\ndraft 0.5\nkg 0.5\nstation 0\n0 0\n1 oops\n' > "$TMP/broken.hull"
printf '[ship]\nhull = broken.hull\n' > "$TMP/broken_hull.ini"
for tool in launch run; do
  if [ $tool = launch ]; then cmd=("$LAUNCH" --out "$TMP/out-$tool"); flag=--scenario
  else cmd=("$BIN/shipsim-run" --out "$TMP/out-$tool"); flag=--config; fi
  expect_error "$tool malformed" "$TMP/malformed.ini:3: malformed line" "${cmd[@]}" $flag "$TMP/malformed.ini"
  expect_error "$tool unknown key" "$TMP/unknown.ini:3: unknown key 'integrator.step'" \
    "${cmd[@]}" $flag "$TMP/unknown.ini"
  expect_error "$tool bad value" "--set integrator.h=-0.1: integrator.h = '-0.1': expected a number > 0" \
    "${cmd[@]}" $flag "$ROOT/scenarios/default.ini" --set integrator.h=-0.1
  expect_error "$tool unknown method" "integrator.method = 'euler': unknown method (allowed: rk4" \
    "${cmd[@]}" $flag "$ROOT/scenarios/default.ini" --set integrator.method=euler
  expect_error "$tool broken hull file" "$TMP/broken.hull:9: expected an offset" \
    "${cmd[@]}" $flag "$TMP/broken_hull.ini"
  # [station_keeping] and ship.blocked_dofs (issue 23)
  expect_error "$tool two periods" "station_keeping.period_s = '30,30': expected 3 comma-separated numbers > 0" \
    "${cmd[@]}" $flag "$ROOT/scenarios/default.ini" --set station_keeping.period_s=30,30
  expect_error "$tool negative period" "station_keeping.period_s = '30,-1,30': expected 3 comma-separated numbers > 0" \
    "${cmd[@]}" $flag "$ROOT/scenarios/default.ini" --set station_keeping.period_s=30,-1,30
  expect_error "$tool unknown dof" "ship.blocked_dofs = 'roll,twist': expected a comma list of: surge, sway, heave, roll, pitch, yaw" \
    "${cmd[@]}" $flag "$ROOT/scenarios/default.ini" --set ship.blocked_dofs=roll,twist
  expect_error "$tool blocked surge under way" "ship.blocked_dofs = 'surge': surge is blocked" \
    "${cmd[@]}" $flag "$ROOT/scenarios/default.ini" --set ship.blocked_dofs=surge
  expect_error "$tool off-grid autopilot sample" "autopilot.sample_s = '0.15': must be a whole multiple of integrator.output_dt = 0.1" \
    "${cmd[@]}" $flag "$ROOT/scenarios/default.ini" --set autopilot.sample_s=0.15
  check "$tool: no output directory was written" [ ! -e "$TMP/out-$tool" ]
done
expect_error "launch unknown option" "unknown option '--frobnicate'" "$LAUNCH" --frobnicate
expect_error "integrator off-grid output" "integrator.output_dt = '0.125'" \
  "$BIN/shipsim-integrator" --config "$ROOT/scenarios/default.ini" --set integrator.output_dt=0.125 --check
finish
