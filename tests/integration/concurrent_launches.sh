# Two launches at the same time on one machine give the same results as each alone: every run has
# its own private LCM URL, so neither sees the other's traffic.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/a.ini"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/b.ini"
A=(--scenario "$TMP/a.ini" --set integrator.t_end=20)
B=(--scenario "$TMP/b.ini" --set integrator.t_end=20 --set wave.height_m=3 --set initial.heading_deg=30)
"$LAUNCH" "${A[@]}" --out "$TMP/a-alone" > /dev/null
"$LAUNCH" "${B[@]}" --out "$TMP/b-alone" > /dev/null
"$LAUNCH" "${A[@]}" --out "$TMP/a-together" > "$TMP/a.out" &
pa=$!
"$LAUNCH" "${B[@]}" --out "$TMP/b-together" > "$TMP/b.out" &
pb=$!
wait $pa; ra=$?
wait $pb; rb=$?
check "both concurrent launches succeed ($ra, $rb)" [ "$ra$rb" = 00 ]
url_a=$(grep -o 'udpm://[^:]*:[0-9]*' "$TMP/a.out"); url_b=$(grep -o 'udpm://[^:]*:[0-9]*' "$TMP/b.out")
check "different private URLs ($url_a, $url_b)" [ "$url_a" != "$url_b" ]
for r in a b; do
  "$BIN/shipsim-log" csv "$TMP/$r-alone/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/$r-alone.csv"
  "$BIN/shipsim-log" csv "$TMP/$r-together/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/$r-together.csv"
  check "run $r: together = alone" cmp -s "$TMP/$r-alone.csv" "$TMP/$r-together.csv"
  check "run $r: only its own messages (no doubled states)" \
    [ "$(wc -l < "$TMP/$r-together.csv")" = 202 ]
done
check "the two runs differ" bash -c "! cmp -s '$TMP/a-alone.csv' '$TMP/b-alone.csv'"
finish
