# shipsim-log summary's manoeuvre and mechanism lines on real runs (in process): the zig-zag
# overshoots equal the autopilot test's (tests/unit/autopilot_test.cpp, same detection of the
# reversals and the same zigzag_overshoots), the turning circle gives an advance and a tactical
# diameter, and the capsize scenario reports surf-riding, then broaching, then capsize.
. "$(dirname "$0")/lib.sh"
LOG="$BIN/shipsim-log"
"$BIN/shipsim-run" --config "$ROOT/scenarios/zigzag.ini" --out "$TMP/zz" > /dev/null
"$LOG" summary "$TMP/zz/run.lcmlog" > "$TMP/zz.txt"
# 4.05 5.14 5.10: ZigZagShip.Imo10And20ManoeuvresInProcess prints the same first three.
check "zig-zag 10/10: overshoots and the IMO comparison ($(grep zig-zag "$TMP/zz.txt"))" \
  grep -q '^zig-zag     10/10 overshoots 4.05 5.14 5.10 deg (L/V 11.5 s; IMO first <= 10.8: pass' "$TMP/zz.txt"
"$BIN/shipsim-run" --config "$ROOT/scenarios/turning_circle.ini" --out "$TMP/tc" > /dev/null
"$LOG" summary "$TMP/tc/run.lcmlog" --json > "$TMP/tc.json"
check "turning circle: advance and tactical diameter in the JSON" \
  python3 -c "import json,sys; t=json.load(open('$TMP/tc.json'))['turning_circle']; sys.exit(not (t['advance_m'] > 34.5 and t['tactical_diameter_m'] > 34.5 and t['imo_advance_ok'] is not None))"
check "turning circle: no mechanism line in calm water" bash -c "! '$LOG' summary '$TMP/tc/run.lcmlog' | grep -q '^mechanism'"
"$BIN/shipsim-run" --config "$ROOT/scenarios/capsize.ini" --out "$TMP/cap" > /dev/null
"$LOG" summary "$TMP/cap/run.lcmlog" --json > "$TMP/cap.json"
check "capsize: surf-riding, then broaching, then capsize" \
  python3 -c "import json,sys; m=json.load(open('$TMP/cap.json'))['mechanism']; sys.exit(not (m['surf_riding'] and m['broaching'] and m['capsize'] and m['surf_riding_time_s'] < m['broaching_time_s'] <= m['capsize_time_s']))"
finish
