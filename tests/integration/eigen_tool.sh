# shipsim-log eigen on a roll-decay log (scenarios/roll_decay.ini, 60 s, steering-gear T = 0.37 s):
# the roll pair's |lambda| is the roll frequency the run shows, the servo mode is -1/T, a second
# difference step gives the same spectrum, a PNG is drawn, and bad input is one line, exit 2.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/roll_decay.ini" "$TMP/roll_decay.ini"
LOG="$BIN/shipsim-log"
"$BIN/shipsim-run" --scenario "$TMP/roll_decay.ini" --set rudder.time_constant_s=0.37 \
  --out "$TMP/rd" -q > /dev/null 2> "$TMP/stderr"
check "run exit status 0 ($(tail -n 2 "$TMP/stderr"))" [ $? = 0 ]
RUN="$TMP/rd/run.lcmlog"

"$LOG" eigen "$RUN" --at 50,55 --json > "$TMP/a.json"
check "eigen --json: exit status 0" [ $? = 0 ]
"$LOG" eigen "$RUN" --at 50,55 --json --fd-step 1e-5 > "$TMP/b.json"
"$LOG" csv "$RUN" --channel SHIPSIM_STATE > "$TMP/states.csv"

python3 - "$TMP/a.json" "$TMP/b.json" "$TMP/states.csv" > "$TMP/checks.txt" 2>&1 <<'PY'
import csv, json, math, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
rows = list(csv.DictReader(open(sys.argv[3])))
t = [float(r["t_s"]) for r in rows]
phi = [float(r["phi_rad"]) for r in rows]
# The roll period from the last two full cycles' zero crossings (amplitude < 0.1 rad there).
z = [t[i - 1] + (t[i] - t[i - 1]) * phi[i - 1] / (phi[i - 1] - phi[i])
     for i in range(1, len(t)) if (phi[i - 1] > 0) != (phi[i] > 0)]
omega_run = 2 * math.pi / (z[-1] - z[-5]) * 2
def ok(what, cond):
    print(("ok " if cond else "FAILED ") + what)
for spec in a["times"]:
    roll = [m for m in spec["modes"] if m["dof"] == "roll"]
    ok("t = %g: one roll mode, a complex pair (%s)" % (spec["t"], roll), len(roll) == 1 and roll[0]["im"] > 0)
    # Regression pin (no independent value: both sides are the code's): measured 1.3 % (|lambda|
    # 0.8915 against 0.880 from the run, whose period still grows a little with the shrinking
    # amplitude); 3 % is just outside. It guards that the linearised spectrum describes the run.
    ok("t = %g: roll |lambda| %.4f vs 2 pi / T of the run %.4f" % (spec["t"], roll[0]["abs"], omega_run),
       abs(roll[0]["abs"] / omega_run - 1) < 0.03)
    # Regression pin: the hydrostatic sqrt(m g GM / (Ixx + A44)) is the closed form, but it leaves
    # out the sway-yaw coupling and the large-angle restoring, which have no closed form here:
    # measured 4.5 % below; 6 % bounds it. It guards the roll mode's mass and stiffness.
    w0 = a["roll_natural_frequency"]
    ok("t = %g: roll |lambda| %.4f vs hydrostatic %.4f" % (spec["t"], roll[0]["abs"], w0),
       abs(roll[0]["abs"] / w0 - 1) < 0.06)
    servo = [m for m in spec["modes"] if m["dof"] == "rudder"]
    want = -1 / a["rudder_time_constant"]
    ok("t = %g: servo mode %r vs -1/T = %r" % (spec["t"], servo, want),
       abs(a["rudder_time_constant"] - 0.37) < 1e-12 and len(servo) == 1
       and servo[0]["im"] == 0 and abs(servo[0]["re"] / want - 1) < 1e-6)
# Consistency: the spectrum with a 10x larger difference step (central differences: the largest
# modes agree to ~1e-8 relative; 1e-5 bounds it). Modes above 1e-3 1/s (the rest are the
# neutral position modes, numerically zero).
for sa, sb in zip(a["times"], b["times"]):
    ma = [m for m in sa["modes"] if m["abs"] > 1e-3]
    mb = [m for m in sb["modes"] if m["abs"] > 1e-3]
    same = len(ma) == len(mb) and all(
        abs(complex(x["re"], x["im"]) - complex(y["re"], y["im"])) < 1e-5 * x["abs"] and x["dof"] == y["dof"]
        for x, y in zip(ma, mb))
    ok("t = %g: the same %d modes with --fd-step 1e-5" % (sa["t"], len(ma)), same and len(ma) >= 5)
PY
check "spectrum checks ($(grep FAILED "$TMP/checks.txt"))" bash -c "! grep -q FAILED '$TMP/checks.txt' && [ \$(grep -c '^ok' '$TMP/checks.txt') = 10 ]"

# The text table and the PNG.
"$LOG" eigen "$RUN" --every 20 --png "$TMP/eigen.png" > "$TMP/table.txt" 2> /dev/null
check "eigen --every 20: exit status 0" [ $? = 0 ]
check "eigen --every 20: four times (0, 20, 40, 60 s)" [ "$(grep -c '^t = ' "$TMP/table.txt")" = 4 ]
check "eigen: the table names the rk4 bound 2.785/0.05" grep -q 'R/h = 55.7' "$TMP/table.txt"
check "eigen: a PNG" bash -c "[ -s '$TMP/eigen.png' ] && head -c 4 '$TMP/eigen.png' | grep -q PNG"

# An adaptive run draws no bound (integrator.h is only its first step); fixed-step dopri5 does.
"$BIN/shipsim-run" --scenario "$TMP/roll_decay.ini" --method dopri5 --set integrator.mode=adaptive \
  --set integrator.t_end=2 --out "$TMP/adaptive" -q > /dev/null 2>&1
check "adaptive dopri5: no bound" bash -c "'$LOG' eigen '$TMP/adaptive/run.lcmlog' --at 1 --json | grep -q '\"stability_bound\":null'"
"$BIN/shipsim-run" --scenario "$TMP/roll_decay.ini" --method dopri5 --set integrator.h=0.1 \
  --set integrator.t_end=2 --out "$TMP/fixed" -q > /dev/null 2>&1
check "fixed dopri5, h = 0.1: bound 3.3066/0.1" bash -c "'$LOG' eigen '$TMP/fixed/run.lcmlog' --at 1 --json | grep -q '\"stability_bound\":33.06'"
# auto steps with higham-hall while not stiff: its bound 4.3950/h (issue 13: the chosen method's).
"$BIN/shipsim-run" --scenario "$TMP/roll_decay.ini" --method auto --set integrator.h=0.1 \
  --set integrator.t_end=2 --out "$TMP/auto" -q > /dev/null 2>&1
check "fixed auto, h = 0.1: higham-hall's bound 4.395/0.1" bash -c "'$LOG' eigen '$TMP/auto/run.lcmlog' --at 1 --json | grep -q '\"stability_bound\":43.9[45]'"

# Bad input: one line, exit status 2, nothing on stdout.
echo "not a log" > "$TMP/notalog.txt"
expect_error "a file that is not a log" "notalog.txt" "$LOG" eigen "$TMP/notalog.txt"
check "a file that is not a log: nothing on stdout" [ ! -s "$TMP/out" ]
expect_error "--at out of range" "--at 99: outside the log's states [0, 60] s" "$LOG" eigen "$RUN" --at 10,99
check "--at out of range: nothing on stdout" [ ! -s "$TMP/out" ]
expect_error "--at not a number" "--at 10,x" "$LOG" eigen "$RUN" --at 10,x
expect_error "--every 0" "--every 0" "$LOG" eigen "$RUN" --every 0
finish
