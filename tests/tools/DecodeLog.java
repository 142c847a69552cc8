// Decodes every event of a shipsim log with the generated Java types, the way lcm-spy does (it
// finds LCMEncodable classes on the classpath and matches each message's leading fingerprint to a
// class's LCM_FINGERPRINT). Prints "CHANNEL decoded undecoded" per channel, sorted, so a test can
// hold it against `shipsim-log summary`.
//   java -cp lcm.jar:shipsim_types.jar:DIR DecodeLog LOG
import java.io.DataInputStream;
import java.io.ByteArrayInputStream;
import java.util.Map;
import java.util.TreeMap;

public class DecodeLog {
  public static void main(String[] args) throws Exception {
    String[] names = {"event_t", "force_reply_t", "force_request_t", "hull_geometry_t", "hull_properties_t",
                      "run_info_t", "rudder_cmd_t", "ship_state_t", "solver_stats_t", "wave_field_t"};
    Map<Long, Class<?>> byFingerprint = new TreeMap<>();
    for (String n : names) {
      Class<?> c = Class.forName("shipsim." + n);
      byFingerprint.put(c.getField("LCM_FINGERPRINT").getLong(null), c);
    }
    Map<String, int[]> counts = new TreeMap<>();
    lcm.logging.Log log = new lcm.logging.Log(args[0], "r");
    while (true) {
      lcm.logging.Log.Event e;
      try {
        e = log.readNext();
      } catch (java.io.EOFException eof) {
        break;
      }
      int[] c = counts.computeIfAbsent(e.channel, k -> new int[2]);
      long fp = e.data.length >= 8 ? new DataInputStream(new ByteArrayInputStream(e.data)).readLong() : 0;
      Class<?> type = byFingerprint.get(fp);
      boolean ok = false;
      if (type != null) {
        try {
          type.getConstructor(byte[].class).newInstance((Object) e.data);
          ok = true;
        } catch (Exception ex) {
          ok = false;
        }
      }
      c[ok ? 0 : 1]++;
    }
    for (Map.Entry<String, int[]> en : counts.entrySet())
      System.out.println(en.getKey() + " " + en.getValue()[0] + " " + en.getValue()[1]);
  }
}
