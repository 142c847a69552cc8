// shipsim-hydrostatics with an STL hull and a scenario: the loading from the scenario, the mesh
// data and the IS Code criteria in its JSON, the built-in box exported with --write-stl reading
// back to the same particulars, and a broken STL as one line with exit status 2.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "run_tool.hpp"

namespace {

using shipsim::testing::ToolRun;

ToolRun run(const std::string& args) {
  return shipsim::testing::run_tool(std::string(SHIPSIM_HYDROSTATICS_TOOL) + " " + args);
}

double number(const std::string& json, const std::string& key) {
  const std::string needle = "\"" + key + "\":";
  const size_t at = json.find(needle);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << json;
    return NAN;
  }
  return std::stod(json.substr(at + needle.size()));
}

const std::string kScenario = std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/modified_wigley_stl.ini";

}  // namespace

TEST(HydrostaticsStl, ScenarioGivesHullMassAndG) {
  const ToolRun r = run("--config " + kScenario + " --heel 0,10 --free-trim --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(number(r.out, "mass_kg"), 43.10, 1e-9);
  EXPECT_NEAR(number(r.out, "displacement_m3") * 1025, 43.10, 1e-9);
  EXPECT_NEAR(number(r.out, "KG_m"), 0.1015, 1e-12);
  EXPECT_NEAR(number(r.out, "LCG_m"), 1.0, 1e-9);
  EXPECT_NEAR(number(r.out, "LCB_m"), 1.0, 1e-9);  // free trim: B under G
  EXPECT_GT(number(r.out, "facets_in_file"), 5000);
  EXPECT_NE(r.out.find("\"bbox_max_m\":[2,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"clause\":\"2.2.4\""), std::string::npos);
  EXPECT_NE(r.out.find("\"all_pass\":false"), std::string::npos);  // a 2 m model is not a ship
  // The command line overrides the scenario's loading.
  const ToolRun d = run("--config " + kScenario + " --draft 0.1 --heel 0 --json");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_NEAR(number(d.out, "draft_m"), 0.1, 1e-6);
}

TEST(HydrostaticsStl, WrittenBoxReadsBackToTheSameParticulars) {
  const std::string stl = ::testing::TempDir() + "/tool_box.stl";
  const ToolRun a = run("--hull box:L=40,B=8,D=4 --draft 2 --kg 2.5 --heel 0,30 --json --write-stl " + stl);
  ASSERT_EQ(a.status, 0) << a.err;
  const ToolRun b = run("--hull " + stl + " --draft 2 --kg 2.5 --heel 0,30 --json");
  ASSERT_EQ(b.status, 0) << b.err;
  for (const char* k : {"displacement_m3", "KB_m", "BM_m", "GM_m", "GML_m", "LCB_m"}) {
    EXPECT_NEAR(number(b.out, k), number(a.out, k), 1e-9 * std::max(1.0, std::abs(number(a.out, k)))) << k;
  }
}

TEST(HydrostaticsStl, BrokenStlIsOneLineAndExitStatus2) {
  const std::string stl = ::testing::TempDir() + "/truncated.stl";
  {
    std::string bytes(84 + 50 * 10, '\0');
    bytes[80] = 12;  // says 12 facets, holds 10
    std::ofstream(stl, std::ios::binary) << bytes;
  }
  const ToolRun r = run("--hull " + stl + " --draft 0.1 --kg 0.1");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("truncated.stl: binary STL truncated"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  // Both forms of the draft: an error naming the key.
  const ToolRun both = run("--config " + kScenario + " --set ship.draft_m=0.1 --heel 0");
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("not both"), std::string::npos) << both.err;
}

TEST(Rao, LongBeamWavesAreFollowed) {
  // A 2 m model in a 25 m long beam wave (T 4 s) rides it: heave per wave amplitude and roll per
  // wave slope tend to 1 (the long-wave limit of the RAO; the model's natural periods are 1.1 s,
  // so the dynamic amplification (T_n/T)^2 is 8 %: 0.85..1.15 covers it).
  const std::string out = ::testing::TempDir() + "/rao_long";
  const ToolRun r = shipsim::testing::run_tool(std::string(SHIPSIM_RAO_TOOL) + " --config " +
                                               kScenario + " --periods 4:4:1 --heights 0.01 --out " +
                                               out + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rao = [&](const std::string& motion) {
    const size_t at = r.out.find("\"" + motion + "\":{");
    EXPECT_NE(at, std::string::npos) << r.out;
    return number(r.out.substr(at), "rao");
  };
  EXPECT_NEAR(rao("heave"), 1.0, 0.15);
  // Heave (positive up) in phase with the elevation at G; roll a quarter period after it (it
  // follows the slope; measured 89 deg).
  const size_t h = r.out.find("\"heave\":{");
  EXPECT_NEAR(number(r.out.substr(h), "phase_deg"), 0.0, 15.0);
  const size_t ro = r.out.find("\"roll\":{");
  EXPECT_NEAR(std::abs(number(r.out.substr(ro), "phase_deg")), 90.0, 15.0);
  EXPECT_NEAR(rao("roll"), 1.0, 0.15);
  EXPECT_NE(r.out.find("\"converged\":true"), std::string::npos) << r.out;
  EXPECT_TRUE(std::ifstream(out + "/rao.csv").good());
  EXPECT_TRUE(std::ifstream(out + "/rao_heave.png").good());
}
