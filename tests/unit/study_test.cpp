// shipsim-study: the paper's Table 1 measure against closed forms, the capsize scenario's capsize
// time under step refinement, and the tool's handling of bad input.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "run_tool.hpp"
#include "shipsim/json_writer.hpp"
#include "shipsim/study.hpp"

namespace fs = std::filesystem;
using shipsim::study::Trajectory;

namespace {

Trajectory sampled(double t_end, double dt, double shift, double amplitude) {
  Trajectory tr;
  for (int k = 0; k * dt <= t_end + 1e-12; ++k) {
    const double t = k * dt;
    tr.t.push_back(t);
    std::array<double, shipsim::study::kNumSignals> y{};
    y[3] = amplitude * std::sin(t + shift);  // roll
    y[11] = 0.0;                             // an identically zero signal
    tr.y.push_back(y);
  }
  return tr;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("shipsim_study_" + name + "_" +
                                                      std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

shipsim::testing::ToolRun study(const std::string& args) {
  return shipsim::testing::run_tool(std::string(SHIPSIM_STUDY_TOOL) + " " + args);
}

}  // namespace

// mean |sin(t + e) - sin t| over whole periods = |2 sin(e/2)| * mean|cos| = |2 sin(e/2)| 2/pi.
TEST(TableOneMeasure, MatchesTheClosedFormForAPhaseShift) {
  const double e = 0.01, amp = 0.3;
  const Trajectory ref = sampled(200 * M_PI, 0.001, 0.0, amp);
  const Trajectory a = sampled(200 * M_PI, 0.001, e, amp);
  const auto d = shipsim::study::mean_abs_difference_percent(a, ref, 3);
  ASSERT_TRUE(d.has_value());
  const double expected = 100.0 * 2.0 * std::sin(e / 2) * 2.0 / M_PI;
  EXPECT_NEAR(*d, expected, 1e-3 * expected);
  // Identical runs differ by nothing; a zero reference signal has no percentage.
  EXPECT_EQ(*shipsim::study::mean_abs_difference_percent(ref, ref, 3), 0.0);
  EXPECT_FALSE(shipsim::study::mean_abs_difference_percent(a, ref, 11).has_value());
}

// A run on a coarser grid is interpolated onto the reference times, over the common interval only
// (a capsized run stops early).
TEST(TableOneMeasure, InterpolatesAndUsesTheCommonInterval) {
  Trajectory ref, a;
  for (int k = 0; k <= 100; ++k) {
    ref.t.push_back(0.1 * k);
    ref.y.push_back({});
    ref.y.back()[0] = 1.0 + 0.1 * k;  // x = 1 + t
  }
  for (int k = 0; k <= 25; ++k) {  // stops at t = 5, a coarser grid, offset by 0.5
    a.t.push_back(0.2 * k);
    a.y.push_back({});
    a.y.back()[0] = 1.5 + 0.2 * k;
  }
  const auto d = shipsim::study::mean_abs_difference_percent(a, ref, 0);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, 100.0 * 0.5 / 6.0, 1e-9);  // |diff| 0.5 everywhere, max |ref| on [0, 5] is 6
}

// Issue 6: halving h changes the capsize time by less than 1 % for the methods that converge.
TEST(CapsizeStudy, CapsizeTimeIsStableUnderStepRefinement) {
  const fs::path out = fresh_dir("refine");
  const std::string methods = "rk4,merson,higham-hall,gauss-legendre-2,radau-iia-3,sdirk4,"
                              "kaps-rentrop,scraton";
  const auto r = study("--scenario " SHIPSIM_SOURCE_DIR "/scenarios/capsize.ini --methods " +
                       methods + " --repeats 1 --refine --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::stringstream ms(methods);
  int checked = 0;
  for (std::string m; std::getline(ms, m, ',');) {
    const auto full = shipsim::study::read_trajectory((out / "runs" / (m + ".inproc") / "run.lcmlog").string());
    const auto half =
        shipsim::study::read_trajectory((out / "runs" / (m + "-half-h.inproc") / "run.lcmlog").string());
    ASSERT_TRUE(full.summary.capsized) << m << " did not capsize";
    ASSERT_TRUE(half.summary.capsized) << m << " at h/2 did not capsize";
    const double t1 = *full.summary.capsize_time_s, t2 = *half.summary.capsize_time_s;
    EXPECT_LT(t1, 90.0) << m;
    EXPECT_LT(std::abs(t2 - t1) / t1, 0.01) << m << ": " << t1 << " s at h, " << t2 << " s at h/2";
    ++checked;
  }
  EXPECT_EQ(checked, 8);
  // The tables and study.json name every method and its capsize time.
  const std::string js = read(out / "study.json");
  EXPECT_NE(js.find("\"reference\":\"radau-iia-3 h=0.00625\""), std::string::npos) << js.substr(0, 300);
  EXPECT_EQ(js.find("\"capsize_time_s\":null"), std::string::npos);
  const std::string md = read(out / "study.md");
  for (const char* part : {"Table 1", "Table 2", "Time consumption", "Against the paper"})
    EXPECT_NE(md.find(part), std::string::npos) << part;
  fs::remove_all(out);
}

TEST(StudyTool, BadInputIsOneLineExitTwoAndWritesNothing) {
  const fs::path out = fresh_dir("bad");
  const std::string scen = "--scenario " SHIPSIM_SOURCE_DIR "/scenarios/capsize.ini";
  struct Case {
    std::string args, expect;
  };
  for (const Case& c : {Case{scen + " --methods rk4,nosuch", "nosuch"},
                        Case{scen + " --transport udp", "udp"},
                        Case{scen + " --h=-1", "--h"},
                        Case{scen + " --repeats 0", "--repeats"},
                        Case{scen + " --set integrator.h=fast", "integrator.h"},
                        Case{"--scenario /nonexistent.ini", "/nonexistent.ini"},
                        // --sweep: the key named, before any run (issue 13)
                        Case{scen + " --sweep nosuch.key=1,2", "nosuch.key"},
                        Case{scen + " --sweep rudder.time_constant_s=0.1,abc", "rudder.time_constant_s"},
                        Case{scen + " --sweep forces.added_mass_form=mass-matrix,lagged",
                             "forces.added_mass_form"},
                        Case{scen + " --sweep h=0.05,0.2", "integrator.h=0.2"},  // output_dt 0.1
                        Case{scen + " --sweep h=", "integrator.h"},
                        Case{scen + " --sweep integrator.method=rk4", "integrator.method"},
                        Case{scen + " --sweep h=0.05 --h 0.05", "integrator.h"},
                        Case{scen + " --sweep h=0.05 --transport lcm", "--sweep"}}) {
    const auto r = study(c.args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

namespace {

// The text JsonWriter makes of a value (shortest round trip), to find it in sweep.json.
template <class T>
std::string json_text(const T& v) {
  std::ostringstream o;
  shipsim::JsonWriter(o).value(v);
  return o.str();
}

}  // namespace

// Issue 13: a sweep's runs are the separate runs (bit for bit: the same settings reach each
// shipsim-run), reported in grid order whatever the worker pool finishes first. A short capsize
// case with a fast steering gear (T = 0.01 s: h|lambda| = h / T, so the eigenvalue test fires for
// rk4 at h = 0.05 s, bound 2.785, and not at 0.025 s).
TEST(StudySweep, MatchesSeparateRunsInGridOrder) {
  const fs::path out = fresh_dir("sweep");
  const std::string scen = SHIPSIM_SOURCE_DIR "/scenarios/capsize.ini";
  const std::string common = " --set integrator.t_end=3 --set rudder.time_constant_s=0.01";
  const auto r = study("--scenario " + scen + common +
                       " --methods rk4,radau-iia-3 --sweep h=0.025,0.05 --sweep rudder.max_rate_degps=5,50"
                       " --jobs 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string js = read(out / "sweep.json");
  const std::string run_tool_path = (fs::path(SHIPSIM_STUDY_TOOL).parent_path() / "shipsim-run").string();
  std::size_t at = 0;
  int checked = 0, fired = 0;
  for (const char* h : {"0.025", "0.05"}) {
    for (const char* rate : {"5", "50"}) {
      for (const std::string m : {"rk4", "radau-iia-3"}) {
        // The next run object of sweep.json is this point and method (grid order).
        const std::string head = "{\"point\":{\"integrator.h\":\"" + std::string(h) +
                                 "\",\"rudder.max_rate_degps\":\"" + rate + "\"},\"method\":\"" + m + "\"";
        const auto pos = js.find("{\"point\":", at);
        ASSERT_NE(pos, std::string::npos) << head;
        ASSERT_EQ(js.compare(pos, head.size(), head), 0) << "expected " << head << " at " << js.substr(pos, 200);
        const auto end = js.find("{\"point\":", pos + 1);
        const std::string obj = js.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
        at = pos + 1;
        // The same case run alone.
        const fs::path dir = out / ("alone_" + std::string(h) + "_" + rate + "_" + m);
        const auto alone = shipsim::testing::run_tool(
            run_tool_path + " --config " + scen + common + " --set integrator.method=" + m +
            " --set integrator.mode=fixed --set integrator.h=" + h + " --set rudder.max_rate_degps=" +
            rate + " --out " + dir.string() + " > /dev/null");
        ASSERT_EQ(alone.status, 0) << alone.err;
        const auto res = shipsim::study::result_from(
            shipsim::study::read_trajectory((dir / "run.lcmlog").string()), m, "inproc", std::stod(h), false);
        EXPECT_NE(obj.find("\"max_h_lambda\":" + json_text(res.max_h_lambda)), std::string::npos) << obj;
        EXPECT_NE(obj.find("\"steps\":" + json_text(res.steps) + ","), std::string::npos) << obj;
        EXPECT_NE(obj.find("\"stiff_eigen_steps\":" + json_text(res.stiff_eigen_steps) + ","), std::string::npos) << obj;
        EXPECT_NE(obj.find("\"sim_time_s\":" + json_text(res.sim_time_s)), std::string::npos) << obj;
        EXPECT_NE(obj.find("\"stiff_detected_eigen\":" + json_text(res.stiff_eigen)), std::string::npos) << obj;
        // h|lambda| of the servo mode, h / T, is what the sweep varies: 2.5 and 5 (the servo
        // pole dominates the ship's, about 0.2 1/s in this scenario).
        EXPECT_NEAR(res.max_h_lambda, std::stod(h) / 0.01, 0.05 * std::stod(h) / 0.01) << m << " h " << h;
        fired += res.stiff_eigen ? 1 : 0;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 8);
  EXPECT_GE(fired, 2);  // rk4 at h = 0.05 s, both rates
  EXPECT_EQ(js.find("{\"point\":", at), std::string::npos) << "more runs than the grid";
  const std::string md = read(out / "sweep.md");
  for (const char* part : {"### rk4", "### radau-iia-3", "| 0.05 | 50 |"})
    EXPECT_NE(md.find(part), std::string::npos) << part;
  fs::remove_all(out);
}
