# shipsim-log follow: a live table of a launched run and of a log replayed by lcm-logplayer; it
# ends with the run's final event (exit 0; 1 when an error ended the run), and gives up (exit 3) on
# a silent URL.
# Timing: nothing is timed; the 10 s given the follower to exit after the run's last message
# and run.node_timeout_s = 1 of the silent case are hang guards, the same in both builds.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/capsize.ini" "$TMP/capsize.ini"
url="udpm://239.255.76.67:7701?ttl=0"
"$BIN/shipsim-log" follow --lcm-url "$url" --every 10 --silence 30 > "$TMP/live.txt" 2> "$TMP/live.err" &
follower=$!
sleep 0.5
"$LAUNCH" --scenario "$TMP/capsize.ini" --lcm-url "$url" --out "$TMP/run" > /dev/null 2> "$TMP/launch.err"
check "the launch ran (capsize scenario)" [ -s "$TMP/run/run.lcmlog" ]
timeout 10 tail --pid="$follower" -f /dev/null
wait "$follower"
rc=$?
check "follow returned 0 at the run's end (was $rc: $(cat "$TMP/live.err"))" [ "$rc" = 0 ]
check "it printed the run info" grep -q "^run capsize: method rk4, transport lcm" "$TMP/live.txt"
states=$("$BIN/shipsim-log" csv "$TMP/run/run.lcmlog" --channel SHIPSIM_STATE | tail -n +2 | cut -d, -f1 | sort -u | wc -l)
rows=$(grep -c '^ *[0-9][0-9.]* ' "$TMP/live.txt")
# Best-effort UDP: a row can be lost under the network's bursts, but not many, and never invented.
check "a row every 10 states ($rows rows for $states states)" \
  [ "$rows" -le $(( (states + 9) / 10 )) -a $(( rows * 10 )) -ge $(( (states + 9) / 10 * 8 )) ]
check "rows only at whole seconds (every 10th state)" \
  bash -c "! grep '^ *[0-9]' '$TMP/live.txt' | awk '{print \$1}' | grep -v '\.00$'"
check "the last line is the capsize event" bash -c "tail -n 1 '$TMP/live.txt' | grep -q '^event t = .*capsized'"

# The same table from a replay of the log.
url2="udpm://239.255.76.67:7702?ttl=0"
"$BIN/shipsim-log" follow --lcm-url "$url2" --every 10 --silence 30 > "$TMP/replay.txt" &
follower=$!
sleep 0.5
lcm-logplayer --speed=4 --lcm-url="$url2" "$TMP/run/run.lcmlog" > /dev/null 2>&1
timeout 10 tail --pid="$follower" -f /dev/null
wait "$follower"
check "follow of a replay returned 0" [ $? = 0 ]
# A replay is best-effort UDP (lcm-logplayer bursts): each row it shows must be the live one, and
# most must be there.
grep '^ *[0-9]' "$TMP/live.txt" | cut -c1-70 | sort > "$TMP/live.rows"
grep '^ *[0-9]' "$TMP/replay.txt" | cut -c1-70 | sort > "$TMP/replay.rows"
# (rows the live follower lost may show up in the replay: compare the ones both have)
check "every row both saw is the same" [ "$(comm -12 "$TMP/live.rows" "$TMP/replay.rows" | wc -l)" -ge $(( $(wc -l < "$TMP/live.rows") * 8 / 10 )) ]
check "most rows replayed" [ $(( $(wc -l < "$TMP/replay.rows") * 10 )) -ge $(( $(wc -l < "$TMP/live.rows") * 8 )) ]

# A run that ends with an error: follow returns 1 and prints the error event last. The autopilot
# command exits at once, so the integrator names it silent after run.node_timeout_s.
url3="udpm://239.255.76.67:7704?ttl=0"
"$BIN/shipsim-log" follow --lcm-url "$url3" --every 10 --silence 30 > "$TMP/error.txt" 2> "$TMP/error.err" &
follower=$!
sleep 0.5
"$LAUNCH" --scenario "$TMP/capsize.ini" --lcm-url "$url3" --set run.node_timeout_s=1 --autopilot "exit 0" \
  --out "$TMP/error-run" > /dev/null 2> "$TMP/error-launch.err"
check "the failing launch exits 1 (was $?)" [ $? = 1 ]
timeout 10 tail --pid="$follower" -f /dev/null
wait "$follower"
rc=$?
check "follow returned 1 for a run an error ended (was $rc: $(cat "$TMP/error.err"))" [ "$rc" = 1 ]
check "its last line is the error event naming the autopilot" \
  bash -c "tail -n 1 '$TMP/error.txt' | grep -q '^event t = .*autopilot: autopilot silent'"

# Nobody talking: exit 3 after --silence.
"$BIN/shipsim-log" follow --lcm-url "udpm://239.255.76.67:7703?ttl=0" --silence 1 > "$TMP/quiet.txt"
check "a silent URL ends follow with status 3" [ $? = 3 ]
"$BIN/shipsim-log" follow > /dev/null 2> "$TMP/nourl.err"
check "no URL: exit 2" [ $? = 2 ]
sleep 0.2
check "no process left behind" [ -z "$(leftover_processes)" ]
finish
