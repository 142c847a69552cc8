# shipsim-log summary's manoeuvre and mechanism lines on real runs (in process): the zig-zag
# overshoots equal the autopilot test's (tests/unit/autopilot_test.cpp, same detection of the
# reversals and the same zigzag_overshoots), the turning circle gives an advance and a tactical
# diameter, and the capsize scenario reports surf-riding, then broaching, then capsize.
. "$(dirname "$0")/lib.sh"
LOG="$BIN/shipsim-log"
"$BIN/shipsim-run" --config "$ROOT/scenarios/zigzag.ini" --out "$TMP/zz" > /dev/null
"$LOG" summary "$TMP/zz/run.lcmlog" > "$TMP/zz.txt"
# 4.14 and 5.11 deg: ZigZagShip.Imo10And20ManoeuvresInProcess measures the same first two.
check "zig-zag 10/10: overshoots and the IMO limits ($(grep zig-zag "$TMP/zz.txt"))" \
  grep -q '^zig-zag     10/10, L/V 11.5 s: first overshoot 4.14 deg .*(IMO limit 10.8), second 5.11 deg .*(IMO limit 26.1)' "$TMP/zz.txt"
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
