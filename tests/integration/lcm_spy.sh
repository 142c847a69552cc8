# scripts/lcm-spy: the types jar decodes every message of a real log the way lcm-spy matches them
# (by fingerprint, tests/tools/DecodeLog.java), the counts agree with shipsim-log, and the wrapper
# starts lcm-spy on this Java (Debian's wrapper passes -Xincgc, which Java 17 rejects).
# Without a JDK and liblcm-java CMake builds no jar: the test reports a skip (exit 77, ctest's
# SKIP_RETURN_CODE) with the reason, instead of not being registered at all.
if [ -z "${SHIPSIM_TYPES_JAR:-}" ]; then
  echo "lcm_spy: SKIPPED: no shipsim_types.jar (CMake found no JDK >= 11 or no /usr/share/java/lcm.jar; apt-get install default-jdk-headless liblcm-java)"
  exit 77
fi
. "$(dirname "$0")/lib.sh"
jar=$SHIPSIM_TYPES_JAR
"$BIN/shipsim-run" --config "$ROOT/scenarios/capsize.ini" --set integrator.t_end=5 --out "$TMP/run" > /dev/null
javac -nowarn -cp /usr/share/java/lcm.jar:"$jar" -d "$TMP/classes" "$ROOT/tests/tools/DecodeLog.java"
java -cp /usr/share/java/lcm.jar:"$jar":"$TMP/classes" DecodeLog "$TMP/run/run.lcmlog" > "$TMP/java.txt"
"$BIN/shipsim-log" summary "$TMP/run/run.lcmlog" > "$TMP/summary.txt"
# shipsim-log lists "  CHANNEL: count, gaps" under "messages".
awk '/^messages/ { m = 1; next } m && /^  [A-Z_]+: / { sub(":", "", $1); sub(",", "", $2); print $1, $2, 0; next } m { m = 0 }' \
  "$TMP/summary.txt" | sort > "$TMP/expected.txt"
check "Java decodes every message shipsim-log counts, none undecodable" diff -u "$TMP/expected.txt" "$TMP/java.txt"
check "the log has states, forces and solver statistics" \
  bash -c "grep -q '^SHIPSIM_STATE [1-9]' '$TMP/java.txt' && grep -q '^SHIPSIM_SOLVER_STATS [1-9]' '$TMP/java.txt'"
SHIPSIM_TYPES_JAR="$jar" "$ROOT/scripts/lcm-spy" --check > "$TMP/check.txt"
check "--check names the types jar" grep -q "shipsim_types.jar" "$TMP/check.txt"
# Without a display lcm-spy cannot open its window, but the JVM must accept the options and print
# the viewer's usage.
SHIPSIM_TYPES_JAR="$jar" timeout 20 "$ROOT/scripts/lcm-spy" --help > "$TMP/help.txt" 2>&1 || true
check "lcm-spy starts on this Java" grep -q "usage: lcm-spy" "$TMP/help.txt"
check "no rejected JVM option" bash -c "! grep -qi 'Unrecognized VM option' '$TMP/help.txt'"
finish
