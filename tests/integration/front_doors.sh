# The front doors as a newcomer meets them (issue 17): one option family (--scenario, its alias
# --config, or a positional scenario) in every tool; defaults that work from any directory; bad
# output directories, non-logs and absurd step counts refused in one line with exit status 2;
# warnings where the physics leaves the model; Ctrl-C keeping a readable log and a summary marked
# interrupted (shipsim-run and shipsim-launch); help that lists the methods and has an example;
# summary JSON with units in its names, kinds as words; CSV with shortest numbers and empty nulls.
. "$(dirname "$0")/lib.sh"
RUN="$BIN/shipsim-run"
LOG="$BIN/shipsim-log"
S="$ROOT/scenarios"

# 1. One option family.
expect_error "run: a positional scenario that does not exist" "/does/not/exist.ini" "$RUN" /does/not/exist.ini --check
for opt in --scenario --config; do
  "$RUN" $opt "$S/zigzag.ini" --check > /dev/null 2>&1
  check "run $opt FILE --check: exit 0" [ $? = 0 ]
done
"$RUN" "$S/zigzag.ini" --check > /dev/null 2>&1
check "run FILE (positional) --check: exit 0" [ $? = 0 ]
expect_error "run: two different scenarios" "two scenarios given" "$RUN" "$S/zigzag.ini" --scenario "$S/capsize.ini" --check
(cd / && "$RUN" --check) > "$TMP/nocfg.out" 2>&1
rc=$?
check "run without a scenario from / finds the default hull ($(head -c 300 "$TMP/nocfg.out"))" [ $rc = 0 ]
(cd / && "$BIN/shipsim-hull" --check) > "$TMP/nocfg.out" 2>&1
check "shipsim-hull without a scenario from / finds the default hull" [ $? = 0 ]
expect_error "launch --config of a missing file" "/does/not/exist.ini: no such scenario file" "$LAUNCH" --config /does/not/exist.ini
expect_error "launch positional missing file" "/does/not/exist.ini: no such scenario file" "$LAUNCH" /does/not/exist.ini
"$BIN/shipsim-study" --config "$S/zigzag.ini" --out "$TMP/study" --methods rk4 --check > "$TMP/study.out" 2>&1
rc=$?
check "study --config FILE --check: exit 0 ($(head -c 200 "$TMP/study.out"))" [ $rc = 0 ]
"$BIN/shipsim-study" "$S/zigzag.ini" --out "$TMP/study" --methods rk4 --check > /dev/null 2>&1
check "study FILE (positional) --check: exit 0" [ $? = 0 ]
# shipsim-hydrostatics --scenario: the scenario's hull at its draft and KG (the hull file's here).
"$BIN/shipsim-hydrostatics" --scenario "$S/capsize.ini" --heel 0,20,40 --json > "$TMP/hs_scn.json" 2> "$TMP/hs.err"
rc=$?
check "hydrostatics --scenario: exit 0 ($(cat "$TMP/hs.err"))" [ $rc = 0 ]
"$BIN/shipsim-hydrostatics" --hull "$ROOT/hulls/fishing_vessel.hull" --draft 2.65 --kg 2.65 --heel 0,20,40 \
  --json > "$TMP/hs_hull.json"
check "hydrostatics --scenario capsize.ini = --hull fishing_vessel.hull --draft 2.65 --kg 2.65" \
  bash -c "[ \"\$(jq -c 'del(.source)' '$TMP/hs_scn.json')\" = \"\$(jq -c 'del(.source)' '$TMP/hs_hull.json')\" ]"
"$BIN/shipsim-hydrostatics" --scenario "$S/capsize.ini" --set ship.kg_m=3.0 --heel 20 --json > "$TMP/hs_kg.json"
check "hydrostatics --scenario --set ship.kg_m=3.0: KG 3" holds '.KG_m == 3' "$TMP/hs_kg.json"

# 2. Bad output directory, a file that is not a log, help.
expect_error "run --out /proc/x" "--out /proc/x: cannot create" "$RUN" "$S/zigzag.ini" --out /proc/x
expect_error "summary of a hull file" "not an LCM log" "$LOG" summary "$ROOT/hulls/fishing_vessel.hull"
expect_error "csv of a hull file" "not an LCM log" "$LOG" csv "$ROOT/hulls/fishing_vessel.hull" --channel SHIPSIM_STATE
"$RUN" --help > "$TMP/run.help"
check "run --help lists the methods" bash -c "grep -q 'radau-iia-3' '$TMP/run.help' && grep -q 'rk4' '$TMP/run.help'"
check "run --help has an example" grep -q '^Example: shipsim-run ' "$TMP/run.help"
"$LAUNCH" --help > "$TMP/launch.help"
check "launch --help lists the methods" grep -q 'radau-iia-3' "$TMP/launch.help"
check "launch --help has an example" grep -q '^Example: shipsim-launch ' "$TMP/launch.help"
"$LOG" --help > "$TMP/log.help"
check "log --help: one Usage line" [ "$(grep -c 'Usage:' "$TMP/log.help")" = 1 ]
check "log --help lists follow" grep -q '^  follow' "$TMP/log.help"
check "log --help has an example" grep -q 'shipsim-log summary ' "$TMP/log.help"
check "log --help offers no scenario options" bash -c "! grep -qE -- '--(config|set|check|list-keys|command|log) ' '$TMP/log.help'"
for tool in shipsim-study shipsim-hydrostatics; do
  "$BIN/$tool" --help > "$TMP/tool.help"
  check "$tool --help has an example" grep -q "^Example: $tool " "$TMP/tool.help"
done

# 3. Absurd step counts (10^18 steps) are refused in --check too, by every tool that runs.
for tool in shipsim-run shipsim-integrator; do
  expect_error "$tool: 1e18 fixed steps" "integrator.h = '1e-9': t_end / h = 1e+18 fixed steps; at most 1e+08" \
    "$BIN/$tool" "$S/default.ini" --set integrator.t_end=1e9 --set integrator.h=1e-9 --check
done
expect_error "run: 1e9 logged states" "integrator.output_dt = '10': t_end / output_dt = 1e+08 logged states" \
  "$RUN" "$S/default.ini" --set integrator.t_end=1e9 --set integrator.h=10 --set integrator.output_dt=10 --check

# 3. Ctrl-C: shipsim-run keeps run.lcmlog and a summary marked interrupted, exit 130.
"$RUN" "$S/default.ini" --set integrator.t_end=36000 --out "$TMP/int-run" > "$TMP/int.out" 2> "$TMP/int.err" &
pid=$!
sleep 3
kill -INT $pid
wait $pid
rc=$?
check "run interrupted: exit 130 (was $rc; $(cat "$TMP/int.err"))" [ $rc = 130 ]
check "run interrupted: one line saying so" grep -q 'interrupted by a signal at t = ' "$TMP/int.err"
check "run interrupted: run.lcmlog kept, no .partial" bash -c "[ -s '$TMP/int-run/run.lcmlog' ] && [ ! -e '$TMP/int-run/.run.lcmlog.partial' ]"
check "run interrupted: summary says so" holds '.interrupted == true and .end.kind == "interrupted" and .final_state.t_s > 0 and .final_state.t_s < 36000' "$TMP/int-run/summary.json"
"$LOG" summary "$TMP/int-run/run.lcmlog" > "$TMP/int.txt"
check "run interrupted: the log reads (summary text names the end)" grep -q '^end         interrupted, integrator' "$TMP/int.txt"
# The launcher: the signal goes to the integrator, which ends the run; the summary follows.
# (A background job of a script starts with SIGINT ignored, which bash cannot undo: restore it, as
# an interactive shell's foreground job has it.)
env --default-signal=INT "$LAUNCH" "$S/default.ini" --set integrator.t_end=36000 --out "$TMP/int-launch" > "$TMP/intl.out" 2> "$TMP/intl.err" &
pid=$!
for _ in $(seq 1 100); do grep -q 'integrator started' "$TMP/intl.out" 2>/dev/null && break; sleep 0.1; done
sleep 3
kill -INT $pid
wait $pid
rc=$?
check "launch interrupted: exit 130 (was $rc; $(tail -n 3 "$TMP/intl.err"))" [ $rc = 130 ]
check "launch interrupted: at once (within 30 s of simulated time at 100x+ real time)" \
  holds '.final_state.t_s < 3000' "$TMP/int-launch/summary.json"
check "launch interrupted: summary marked interrupted" holds '.interrupted == true and .end.kind == "interrupted" and .final_state.t_s > 0' "$TMP/int-launch/summary.json"
check "launch interrupted: says so" grep -q 'integrator exited 130 (interrupted)' "$TMP/intl.out"
sleep 0.3
check "launch interrupted: no process left behind" [ -z "$(pgrep -f -- "$TMP/int-launch" || true)" ]

# 4. Warnings where the physics leaves the model: one line naming the key and the limit.
"$RUN" "$S/default.ini" --set wave.height_m=50 --set wave.period_s=9 --check 2> "$TMP/w.err"
check "steep wave: still runs (--check exit 0)" [ $? = 0 ]
check "steep wave: one warning line" [ "$(wc -l < "$TMP/w.err")" = 1 ]
check "steep wave: names the key and the limit ($(cat "$TMP/w.err"))" \
  bash -c "grep -q 'wave.height_m = 50: steepness H/lambda = 0.39' '$TMP/w.err' && grep -q '1/7' '$TMP/w.err'"
"$RUN" "$S/capsize.ini" --check 2> "$TMP/w.err"
check "capsize.ini (H/lambda 1/15): no warning" [ ! -s "$TMP/w.err" ]
sed 's/^lpp 34.5/lpp 345/' "$ROOT/hulls/fishing_vessel.hull" > "$TMP/long.hull"
"$RUN" "$S/default.ini" --set ship.hull="$TMP/long.hull" --check 2> "$TMP/w.err"
check "lpp 10x the stations: one warning naming lpp ($(cat "$TMP/w.err"))" \
  bash -c "[ \$(wc -l < '$TMP/w.err') = 1 ] && grep -q 'long.hull: lpp = 345 m but the stations span' '$TMP/w.err'"
"$LAUNCH" "$S/default.ini" --set wave.height_m=50 --set wave.period_s=9 --set integrator.t_end=0.2 \
  --out "$TMP/w-launch" > /dev/null 2> "$TMP/wl.err"
check "launch: the same warning" grep -q 'shipsim-launch: warning: .*wave.height_m = 50' "$TMP/wl.err"

# 6. Summary and CSV formats; 8. no noise after a launch.
"$LAUNCH" "$S/zigzag.ini" --set integrator.t_end=2 --out "$TMP/short" > "$TMP/short.out" 2> "$TMP/short.err"
rc=$?
check "short launch: exit 0 ($(cat "$TMP/short.err"))" [ $rc = 0 ]
check "summary: end.kind a word, final state with units" \
  holds '.end.kind == "end" and .final_state.t_s == 2 and (.final_state | has("roll_deg") and has("yaw_rate_degps") and has("rudder_deg"))' "$TMP/short/summary.json"
check "launch: no lcm-logger chatter" bash -c "! grep -q 'Logger exiting' '$TMP/short.out' '$TMP/short.err'"
"$LOG" summary "$TMP/short/run.lcmlog" > "$TMP/short.txt"
check "summary: LCM's self-test is not 'unreadable'" bash -c "! grep -q unreadable '$TMP/short.txt'"
"$LOG" csv "$TMP/short/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/st.csv"
check "csv: shortest numbers (t_s 0.1, not 0.10000000000000001)" bash -c "grep -q '^1,0.1,' '$TMP/st.csv' && ! grep -q '0\.10000000000000001' '$TMP/st.csv'"
"$LOG" csv "$TMP/short/run.lcmlog" --channel SHIPSIM_SOLVER_STATS > "$TMP/ss.csv"
check "csv: solver stats times on the output grid (0.1, not 0.09999999999999999)" grep -q '^0,0.1,rk4,' "$TMP/ss.csv"
# rk4 has no Newton iteration and never switches: those fields do not exist (-1 in the message).
for name in mean_convergence_rate last_switch_t_s last_switch_to; do
  col=$(head -n 1 "$TMP/ss.csv" | tr ',' '\n' | grep -n "^$name\$" | cut -d: -f1)
  check "csv: $name of rk4 is an empty field, not -1" \
    bash -c "[ -n '$col' ] && [ -z \"\$(tail -n +2 '$TMP/ss.csv' | cut -d, -f$col | sort -u)\" ]"
done

# 6. Zig-zag overshoots in the summary: the IMO 10/10 of scenarios/zigzag.ini (L/V = 34.5 / 3 =
# 11.5 s, so the limits are 5 + 11.5 / 2 = 10.75 deg and 17.5 + 0.75 * 11.5 = 26.125 deg), the
# overshoots checked against the heading and rudder history of the CSV (awk: after each rudder
# reversal, the largest deviation on its side before the next, minus 10 deg).
"$RUN" "$S/zigzag.ini" --out "$TMP/zz" > /dev/null
"$LOG" csv "$TMP/zz/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/zz-st.csv"
"$LOG" csv "$TMP/zz/run.lcmlog" --channel SHIPSIM_RUDDER_CMD > "$TMP/zz-rc.csv"
read -r os1 os2 < <(awk -F, '
  FNR == 1 { delete c; for (i = 1; i <= NF; i++) c[$i] = i; next }
  FILENAME ~ /rc.csv$/ { cmd[$1] = $c["rudder_cmd_rad"]; next }
  { t = $c["t_s"]; d = $c["psi_rad"] * 57.29577951308232
    if (($1 in cmd) && cmd[$1] * prev < 0) { r++; side = d >= 0 ? 1 : -1 }
    if (($1 in cmd) && cmd[$1] != 0) prev = cmd[$1]
    if (r > 0 && side * d - 10 > peak[r]) peak[r] = side * d - 10 }
  END { printf "%.9f %.9f\n", peak[1], peak[2] }' "$TMP/zz-rc.csv" "$TMP/zz-st.csv")
check "zig-zag: overshoots $os1, $os2 deg from the CSV equal the summary's, IMO limits for L/V 11.5 s" \
  holds "(.zigzag.first_overshoot_deg - $os1 | fabs) < 1e-6 and (.zigzag.second_overshoot_deg - $os2 | fabs) < 1e-6
         and .zigzag.first_overshoot_deg > 1 and .zigzag.l_over_v_s == 11.5 and .zigzag.imo_first_limit_deg == 10.75
         and .zigzag.imo_second_limit_deg == 26.125 and .zigzag.first_execute_t_s == 5
         and .zigzag.first_overshoot_t_s < .zigzag.second_overshoot_t_s" "$TMP/zz/summary.json"
check "summary text: the zig-zag line" grep -q '^zig-zag     10/10, L/V 11.5 s: first overshoot' <("$LOG" summary "$TMP/zz/run.lcmlog")
check "not a zig-zag: zigzag is null" holds '.zigzag == null' "$TMP/int-run/summary.json"

# 8. Plots: the sea state, speed and heading in the titles; the wave at G, the surge speed and the
# track, with the capsize marked at the summary's capsize time (the title's H from capsize.ini).
"$RUN" "$S/capsize.ini" --out "$TMP/cap" > /dev/null
"$LOG" plot "$TMP/cap/run.lcmlog" --out "$TMP/cap/plots" > "$TMP/plot.out" 2> "$TMP/plot.err"
check "plot: exit 0 and nothing on stderr ($(cat "$TMP/plot.err"))" bash -c "[ ! -s '$TMP/plot.err' ]"
for f in ship track; do
  check "plot: $f.png is a PNG" bash -c "[ \"\$(head -c 8 '$TMP/cap/plots/$f.png' | od -An -tx1 | tr -d ' ')\" = 89504e470d0a1a0a ]"
done
cap_h=$(printf '%g' "$(sed -n 's/^height_m *= *\([0-9.]*\).*/\1/p' "$S/capsize.ini")")
cap_rel=$(printf '%g' "$(sed -n 's/^relative_heading_deg *= *\([0-9.]*\).*/\1/p' "$S/capsize.ini")")
check "plot titles: sea state, speed, heading (H $cap_h m, $cap_rel deg)" \
  grep -q "title 'capsize, rk4 (inproc): regular H $cap_h m lambda 34.5 m, waves at $cap_rel deg relative, 7 m/s, heading 0 deg'" "$TMP/cap/plots/plots.gp"
check "plots: wave elevation, surge speed, track" bash -c "grep -q \"'wave_elevation_m' with lines\" '$TMP/cap/plots/plots.gp' &&
  grep -q \"'u_mps' with lines\" '$TMP/cap/plots/plots.gp' && grep -q \"'y_m':'x_m' with lines\" '$TMP/cap/plots/plots.gp'"
cap_t=$(jq -r '.capsize_time_s' "$TMP/cap/summary.json")
check "plots: the capsize marked at t = $cap_t s" bash -c "grep -q \"title 'capsize'\" '$TMP/cap/plots/plots.gp' &&
  grep -q \"^set arrow 1 from \$(printf '%g' '$cap_t'), graph 0\" '$TMP/cap/plots/plots.gp'"

# 8. shipsim-study counts the runs it makes (2 references + 2 methods x 2 repeats = 6), and with
# explicit methods only draws no empty convergence figure (and gnuplot has nothing to complain of).
"$BIN/shipsim-study" "$S/capsize.ini" --set integrator.t_end=5 --methods rk4,merson --repeats 2 \
  --out "$TMP/study-x" > "$TMP/study-x.out" 2> "$TMP/study-x.err"
check "study: says 2 methods, 6 runs ($(cat "$TMP/study-x.out"))" grep -q ': 2 methods, 6 runs (2 references, 2 timed repeats each)' "$TMP/study-x.out"
check "study explicit only: no convergence figure, none referenced" \
  bash -c "[ ! -e '$TMP/study-x/figures/capsize_convergence.png' ] && ! grep -q convergence.png '$TMP/study-x/study.md' && [ -e '$TMP/study-x/figures/capsize_motions.png' ]"
check "study: gnuplot quiet ($(grep -v '^shipsim-study: ' "$TMP/study-x.err" | head -c 200))" \
  bash -c "! grep -qv '^shipsim-study: ' '$TMP/study-x.err'"

# 8. lcm-spy without a display: one line saying so (where lcm-spy can run at all).
jar=${SHIPSIM_TYPES_JAR:-$(dirname "$BIN")/lcmtypes/shipsim_types.jar}
if command -v java > /dev/null && [ -f /usr/share/java/lcm.jar ] && [ -f "$jar" ]; then
  expect_error "lcm-spy without a display" "needs a display" \
    env -u DISPLAY -u WAYLAND_DISPLAY SHIPSIM_TYPES_JAR="$jar" "$ROOT/scripts/lcm-spy"
fi

# 5. The wave elevation at G in every state, both transports, against the Airy formula of the
# regular beam wave (wave_field.hpp: zeta = a cos(k (x cos chi + y sin chi) - omega t + eps); here
# a = 1 m, T = 9 s deep water, chi = 0 + 90 deg, eps = 0, no ramp).
wave_sets=(--set wave.ramp_s=0 --set integrator.t_end=20)
"$RUN" "$S/default.ini" "${wave_sets[@]}" --out "$TMP/wave-run" > /dev/null
"$LAUNCH" "$S/default.ini" "${wave_sets[@]}" --out "$TMP/wave-launch" > /dev/null 2>&1
for t in run launch; do
  "$LOG" csv "$TMP/wave-$t/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/wave-$t.csv"
  check "wave elevation ($t): the CSV has the column" grep -qE ',wave_elevation_m(,|$)' <(head -n 1 "$TMP/wave-$t.csv")
  check "wave elevation ($t): a cos(k y - omega t) at G within 1e-9 m, peak near 1 m" awk -F, '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { w = 2 * 3.141592653589793 / 9; k = w * w / 9.80665
      z = cos(k * $c["y_m"] - w * $c["t_s"]); e = $c["wave_elevation_m"] - z
      if (e < 0) e = -e; if (e > worst) worst = e
      a = $c["wave_elevation_m"]; if (a < 0) a = -a; if (a > peak) peak = a; n++ }
    END { exit !(n > 100 && worst < 1e-9 && peak > 0.95) }' "$TMP/wave-$t.csv"
done
"$LOG" compare "$TMP/wave-launch/run.lcmlog" "$TMP/wave-run/run.lcmlog" --signals wave_elevation,roll --json > "$TMP/wave-cmp.json" 2> "$TMP/wave-cmp.err"
check "compare --signals wave_elevation works ($(cat "$TMP/wave-cmp.err")), 0 % between transports" \
  holds '.signals.wave_elevation.percent == 0 and .signals.wave_elevation.ref_peak > 0.95' "$TMP/wave-cmp.json"
# 9. Issue 26. A binary file given as the scenario: one error line with its bytes escaped (\x01,
# not the raw control characters that split it on a terminal), the long line cut with "...".
printf '\001\002\033[2J\013\014\r\377' > "$TMP/binary.ini"
head -c 400 /dev/zero | tr '\0' 'A' >> "$TMP/binary.ini"
expect_error "a binary file as the scenario" "binary.ini:1: malformed line" "$RUN" "$TMP/binary.ini" --check
check "binary scenario: its bytes escaped ($(cat -v "$TMP/err"))" grep -qF "'\\x01\\x02\\x1b[2J\\x0b\\x0c\\x0d\\xff" "$TMP/err"
check "binary scenario: no raw control byte in the line" bash -c "! LC_ALL=C grep -q '[[:cntrl:]]' '$TMP/err'"
check "binary scenario: the 400-byte line cut ($(wc -c < "$TMP/err") bytes)" \
  bash -c "grep -qF \"AAA...' (expected\" '$TMP/err' && [ \$(wc -c < '$TMP/err') -lt 400 ]"
expect_error "a 5000-character --set value" "wave.type = 'xxxx" \
  "$RUN" --set "wave.type=$(head -c 5000 /dev/zero | tr '\0' x)" --check
check "a 5000-character --set value: cut ($(wc -c < "$TMP/err") bytes)" \
  bash -c "grep -qF \"xxx...'\" '$TMP/err' && [ \$(wc -c < '$TMP/err') -lt 1000 ]"

# 10. Issue 26. Campaign output: a complete campaign run again (nothing to run, 16 cases recorded
# before) ends with a table of the failure probability and its 95 % interval per condition, and
# its last progress line counts the failures as its final line and campaign.json do.
CAMPAIGN="$BIN/shipsim-campaign"
"$CAMPAIGN" --plan "$ROOT/tests/campaign/small.ini" --out "$TMP/camp" --no-plots --quiet > /dev/null 2>&1
check "campaign small.ini: exit 0" [ $? = 0 ]
"$CAMPAIGN" --plan "$ROOT/tests/campaign/small.ini" --out "$TMP/camp" --no-plots > "$TMP/camp.out" 2> "$TMP/camp.err"
progress_f=$(tail -n 1 "$TMP/camp.err" | sed -n 's/.* \([0-9][0-9]*\) failures, .*/\1/p')
final_f=$(tail -n 1 "$TMP/camp.out" | sed -n 's/.* \([0-9][0-9]*\) failures, .*/\1/p')
json_f=$(jq '.failures' "$TMP/camp/campaign.json")
check "campaign rerun: failures in the last progress line ($progress_f), the final line ($final_f), campaign.json ($json_f) agree" \
  bash -c "[ -n '$final_f' ] && [ '$progress_f' = '$final_f' ] && [ '$final_f' = '$json_f' ] && [ '$json_f' -gt 0 ]"
check "campaign: a table header" grep -q '^condition  *runs  *failures  *errors  *probability  *95 % interval$' "$TMP/camp.out"
# Each condition's row: runs, failures, p = k/n, and the Clopper-Pearson interval, exact at k = 0
# ([0, 1 - 0.025^(1/n)]) and k = n ([0.025^(1/n), 1]), else as campaign.json gives it.
jq -r '.conditions[] | [.runs, .failures, .probability_ci95[0], .probability_ci95[1]] | @tsv' \
  "$TMP/camp/campaign.json" > "$TMP/camp.expect"
check "campaign: one row per condition (4) with k/n and its 95 % interval" awk '
  FNR == NR { n[NR] = $1; k[NR] = $2; lo[NR] = $3; hi[NR] = $4; next }
  /^condition / { on = 1; next }
  on && /\[/ { i++; gsub(/[\[\],]/, " "); p = k[i] / n[i]
    l = k[i] == 0 ? 0 : k[i] == n[i] ? 0.025 ^ (1 / n[i]) : lo[i]
    h = k[i] == n[i] ? 1 : k[i] == 0 ? 1 - 0.025 ^ (1 / n[i]) : hi[i]
    if ($2 != n[i] || $3 != k[i] || sprintf("%.4f", p) != $5 || sprintf("%.4f", l) != $6 ||
        sprintf("%.4f", h) != $7) bad++ }
  END { exit !(i == 4 && bad == 0) }' "$TMP/camp.expect" "$TMP/camp.out"
example=$("$CAMPAIGN" --help | sed -n 's/^Example: shipsim-campaign --plan \([^ ]*\) .*/\1/p')
check "campaign --help: the example plan '$example' exists" bash -c "[ -n '$example' ] && [ -f '$ROOT/$example' ]"

sleep 0.2
check "no process left behind" [ -z "$(leftover_processes)" ]
finish
