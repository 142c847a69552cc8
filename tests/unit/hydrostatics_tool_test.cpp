// shipsim-hydrostatics as a user runs it: its JSON against the wall-sided box-barge formulas and
// the Wigley closed forms (docs/references/ship_physics.md §2.1 and §4.1), the long-wave limit of GZ on a crest or
// trough, the loss of stability on a crest, and one-line errors with exit status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "run_tool.hpp"
#include "shipsim/config.hpp"

namespace {

using shipsim::testing::ToolRun;

ToolRun run(const std::string& args) {
  return shipsim::testing::run_tool(std::string(SHIPSIM_HYDROSTATICS_TOOL) + " " + args);
}

// The number after "key": in the tool's JSON (plain scanning: GCC 12 warns falsely inside <regex>
// in the sanitizer build).
double number_at(const std::string& json, size_t pos) { return std::stod(json.substr(pos)); }

double number(const std::string& json, const std::string& key) {
  const std::string needle = "\"" + key + "\":";
  const size_t at = json.find(needle);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << json;
    return NAN;
  }
  return number_at(json, at + needle.size());
}

// heel [deg] -> GZ [m], from the list of {"heel_deg":..,"gz_m":..} objects (NaN for a null).
std::map<double, double> gz_curve(const std::string& json) {
  std::map<double, double> gz;
  const std::string heel = "{\"heel_deg\":", arm = ",\"gz_m\":";
  for (size_t at = json.find(heel); at != std::string::npos; at = json.find(heel, at + 1)) {
    const size_t g = json.find(arm, at);
    if (g == std::string::npos) break;
    gz[number_at(json, at + heel.size())] = json.compare(g + arm.size(), 4, "null") == 0
                                                ? NAN
                                                : number_at(json, g + arm.size());
  }
  return gz;
}

const char* kBox = "--hull box:L=40,B=8,D=4 --kg 2.5 --json";

}  // namespace

TEST(HydrostaticsTool, BoxBargeMatchesTheWallSidedFormulas) {
  const ToolRun r = run(std::string(kBox) + " --draft 2 --heel 0,2,5,10,15,20,25,26,90");
  ASSERT_EQ(r.status, 0) << r.err;
  const double B = 8, D = 4, T = 2, KG = 2.5, BM = B * B / (12 * T), GM = T / 2 + BM - KG;
  EXPECT_NEAR(number(r.out, "displacement_m3"), 640.0, 1e-9);
  EXPECT_NEAR(number(r.out, "draft_m"), 2.0, 1e-12);
  EXPECT_NEAR(number(r.out, "waterplane_area_m2"), 320.0, 1e-6);
  EXPECT_NEAR(number(r.out, "KB_m"), 1.0, 1e-12);
  EXPECT_NEAR(number(r.out, "BM_m"), BM, 1e-6);
  EXPECT_NEAR(number(r.out, "BML_m"), 1600.0 / 24.0, 1e-4);
  EXPECT_NEAR(number(r.out, "GM_m"), GM, 1e-6);
  EXPECT_NEAR(number(r.out, "LCB_m"), 20.0, 1e-9);
  const auto gz = gz_curve(r.out);
  ASSERT_EQ(gz.size(), 9u);
  // GZ = sin(phi) (GM + BM tan^2(phi) / 2) until the deck edge immerses at atan(2(D - T)/B) = 26.6
  // deg; on its side the box floats on half its beam, B at D/2 above the base.
  for (const auto& [deg, arm] : gz) {
    const double phi = shipsim::deg2rad(deg);
    const double exact =
        deg == 90 ? D / 2 - KG : std::sin(phi) * (GM + 0.5 * BM * std::pow(std::tan(phi), 2));
    EXPECT_NEAR(arm, exact, 1e-3) << deg << " deg";
  }
  // Symmetric fore and aft: free trim changes nothing.
  const ToolRun f = run(std::string(kBox) + " --draft 2 --heel 10,20 --free-trim");
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NEAR(gz_curve(f.out)[20], gz.at(20), 1e-9);
}

TEST(HydrostaticsTool, DisplacementGivesTheDraft) {
  const ToolRun r = run(std::string(kBox) + " --displacement 640 --heel 0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(number(r.out, "draft_m"), 2.0, 1e-9);
  EXPECT_NEAR(number(r.out, "displacement_m3"), 640.0, 1e-7);
}

TEST(HydrostaticsTool, WigleyMatchesClosedFormsWithinOnePerMille) {
  // L 3, B 0.3, T 0.1875: V = 4LBT/9, KB = 5T/8, BM = 3B^2/35T, BML = 3L^2/40T, Aw = 2LB/3.
  const double L = 3, B = 0.3, T = 0.1875, KG = 0.13;
  const ToolRun r = run("--hull wigley:L=3,B=0.3,T=0.1875,D=0.25 --draft 0.1875 --kg 0.13 "
                    "--stations 161 --points-per-side 80 --heel 0,2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(number(r.out, "displacement_m3") / (4 * L * B * T / 9), 1.0, 1e-3);
  EXPECT_NEAR(number(r.out, "KB_m") / (5 * T / 8), 1.0, 1e-3);
  EXPECT_NEAR(number(r.out, "BM_m") / (3 * B * B / (35 * T)), 1.0, 1e-3);
  EXPECT_NEAR(number(r.out, "BML_m") / (3 * L * L / (40 * T)), 1.0, 1e-3);
  EXPECT_NEAR(number(r.out, "waterplane_area_m2") / (2 * L * B / 3), 1.0, 1e-3);
  EXPECT_NEAR(number(r.out, "LCB_m") / L, 0.5, 1e-4);
  const double GM = 5 * T / 8 + 3 * B * B / (35 * T) - KG;  // 0.02833 m (docs/references/ship_physics.md §4.1)
  EXPECT_NEAR(number(r.out, "GM_m") / GM, 1.0, 5e-3);
  // Small heel: GZ = GM sin(phi) to first order.
  EXPECT_NEAR(gz_curve(r.out)[2] / (GM * std::sin(shipsim::deg2rad(2))), 1.0, 1e-2);
}

TEST(HydrostaticsTool, GzOnAVeryLongWaveIsTheCalmWaterGz) {
  // 4 km long: the box rides the crest (or trough) as if in calm water, but for the Smith factor
  // exp(-k d) = 0.995 at the keel.
  const ToolRun calm = run(std::string(kBox) + " --draft 2 --heel 10,20,40");
  ASSERT_EQ(calm.status, 0) << calm.err;
  for (const char* where : {"--crest-at-midship", "--trough-at-midship"}) {
    const ToolRun w = run(std::string(kBox) + " --draft 2 --heel 10,20,40 --wave-height 2 "
                                          "--wave-length 4000 " + where);
    ASSERT_EQ(w.status, 0) << w.err;
    const auto a = gz_curve(calm.out), b = gz_curve(w.out);
    for (double deg : {10.0, 20.0, 40.0}) EXPECT_NEAR(b.at(deg), a.at(deg), 3e-3) << where << deg;
  }
}

TEST(HydrostaticsTool, CrestReducesAndTroughRaisesStabilityOnAShipLengthWave) {
  // The A-2 fishing vessel on a wave as long as the ship: the classic loss of stability on the
  // crest (IMO SGISC "pure loss" check), and the gain in the trough.
  const std::string ship = "--hull " + std::string(SHIPSIM_SOURCE_DIR) +
                           "/hulls/fishing_vessel.hull --draft 2.65 --kg 2.65 --heel 10 --json";
  const std::string wave = " --wave-height 1.15 --wave-length 34.5";
  const ToolRun calm = run(ship), crest = run(ship + wave + " --crest-at-midship"),
                trough = run(ship + wave + " --trough-at-midship");
  ASSERT_EQ(calm.status, 0) << calm.err;
  ASSERT_EQ(crest.status, 0) << crest.err;
  ASSERT_EQ(trough.status, 0) << trough.err;
  EXPECT_LT(gz_curve(crest.out)[10], 0.8 * gz_curve(calm.out)[10]);
  EXPECT_GT(gz_curve(trough.out)[10], gz_curve(calm.out)[10]);
}

TEST(HydrostaticsTool, BadInputIsOneLineAndExitStatus2) {
  const struct {
    const char* args;
    const char* names;
  } cases[] = {
      {"--hull box:L=40,B=8,D=4 --draft -1 --kg 2.5", "--draft"},
      {"--hull box:L=40,B=8,D=4 --draft 5 --kg 2.5", "--draft"},
      {"--hull box:L=40,B=8,D=4 --draft 2 --displacement 640 --kg 2.5", "--displacement"},
      {"--hull box:L=40,B=8,D=4 --draft 2", "--kg"},
      {"--hull box:L=40,B=8,D=4 --displacement 5000 --kg 2.5", "--displacement"},
      {"--hull box:L=40,B=8,D=4 --draft 2 --kg 2.5 --heel 0,x", "--heel"},
      {"--hull box:L=40,B=8,D=4 --draft 2 --kg 2.5 --wave-height 1", "--wave-length"},
      {"--hull box:L=40,B=8,D=4 --draft 2 --kg 2.5 --wave-height 1 --wave-length 40",
       "--crest-at-midship"},
      {"--hull box:L=40,B=8,D=4 --draft 2 --kg 2.5 --stations 1", "--stations"},
      {"--hull box:L=40,B=8,D=4 --draft 2 --kg 2.5 --no-such-option", "--no-such-option"},
      {"--hull sphere:R=3 --draft 2 --kg 2.5", "sphere"},
  };
  for (const auto& c : cases) {
    const ToolRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_TRUE(r.out.empty()) << c.args;
    ASSERT_FALSE(r.err.empty()) << c.args;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << r.err;
  }
}

TEST(HydrostaticsTool, GzWithoutAnEquilibriumIsMarkedNotZero) {
  // The box with G 50 m above its keel: GM = T/2 + B^2/(12 T) - KG = -46.33 m. Each heel either
  // has the wall-sided GZ = sin(phi) (GM + BM tan^2(phi) / 2) (below the deck-edge angle 26.6
  // deg) or is marked failed with no number; never a 0 that is no GZ at all.
  const double B = 8, T = 2, KG = 50, BM = B * B / (12 * T), GM = T / 2 + BM - KG;
  const ToolRun r = run("--hull box:L=40,B=8,D=4 --draft 2 --kg 50 --heel 0,5,10,15,20,25,30,60,90 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto gz = gz_curve(r.out);
  ASSERT_EQ(gz.size(), 9u) << r.out;
  int failed = 0;
  for (const auto& [deg, arm] : gz) {
    const std::string entry = "{\"heel_deg\":" + std::to_string(static_cast<int>(deg)) + ",";
    const size_t at = r.out.find(entry);
    ASSERT_NE(at, std::string::npos) << entry;
    const std::string obj = r.out.substr(at, r.out.find('}', at) - at);
    if (std::isnan(arm)) {
      ++failed;
      EXPECT_NE(obj.find("\"failed\":true"), std::string::npos) << obj;
      continue;
    }
    EXPECT_NE(obj.find("\"failed\":false"), std::string::npos) << obj;
    if (deg < 26) {
      const double phi = shipsim::deg2rad(deg);
      EXPECT_NEAR(arm, std::sin(phi) * (GM + 0.5 * BM * std::pow(std::tan(phi), 2)), 1e-3) << deg;
    } else {
      EXPECT_GT(std::abs(arm), 1.0) << deg << " deg: a box this top-heavy has no GZ near 0";
    }
  }
  ASSERT_GT(failed, 0) << "expected the solver to fail somewhere in 25-90 deg: " << r.out;
  // The criteria that need a failed heel say so instead of judging a curve with holes (2.2.2
  // needs 30-90 deg); GM0 needs none.
  const size_t c222 = r.out.find("\"clause\":\"2.2.2\"");
  ASSERT_NE(c222, std::string::npos);
  const std::string crit = r.out.substr(c222, r.out.find('}', c222) - c222);
  EXPECT_NE(crit.find("\"value\":null"), std::string::npos) << crit;
  EXPECT_NE(crit.find("\"undetermined\":true"), std::string::npos) << crit;
  EXPECT_NE(crit.find("\"note\":\"no equilibrium found at "), std::string::npos) << crit;
  const size_t c224 = r.out.find("\"clause\":\"2.2.4\"");
  EXPECT_NE(r.out.find("\"undetermined\":false", c224), std::string::npos);
  // The text: the row blank, and a note below the table.
  const ToolRun t = run("--hull box:L=40,B=8,D=4 --draft 2 --kg 50 --heel 20,90");
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("     90.00            no equilibrium found\n"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("note: no equilibrium found (free sinkage, constant displacement) at heel 90 "
                       "deg: GZ is unknown there (left blank), not 0"),
            std::string::npos)
      << t.out;
  EXPECT_NE(t.out.find("undetermined (no equilibrium found at "), std::string::npos) << t.out;
}
