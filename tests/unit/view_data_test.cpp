// The browser view's data (viewer/): the hull mesh it shows is the hull library's mesh about G, a
// log's states are kept once per seq and its wave field once per realisation, a log without
// RUN_INFO is refused, and no text in the data can close the page's script element.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "shipsim/config.hpp"
#include "shipsim/hull_geometry_message.hpp"
#include "shipsim/hull_mesh.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/log_reader.hpp"
#include "shipsim/page_html.hpp"
#include "shipsim/view_data.hpp"

using namespace shipsim;

namespace {

template <class Msg>
std::vector<std::uint8_t> encode(const Msg& m) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

// The numbers of the JSON array that follows `key` (flat arrays only).
std::vector<double> numbers_after(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":[");
  EXPECT_NE(at, std::string::npos) << key;
  std::vector<double> out;
  std::size_t p = json.find('[', at) + 1;
  const std::size_t end = json.find(']', p);
  while (p < end) {
    std::size_t used = 0;
    out.push_back(std::stod(json.substr(p, end - p), &used));
    p += used + 1;
  }
  return out;
}

run_info_t default_run_info() {
  const Config c = Config::load(std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini", {});
  run_info_t r{};
  r.scenario = c.str("scenario.name");
  r.method = "rk4";
  r.transport = "inproc";
  r.config_ini = c.to_ini();
  return r;
}

std::string temp_log(const char* name) {
  return (std::filesystem::temp_directory_path() /
          (std::string(name) + "_" + std::to_string(getpid()) + ".lcmlog")).string();
}

}  // namespace

TEST(ViewData, HullIsTheHullLibrarysMeshAboutG) {
  const run_info_t info = default_run_info();
  const std::string json = view::run_json(info, std::nullopt, std::nullopt);
  const Config c = Config::from_ini_text(info.config_ini, "test");
  hull::HullModel model(c);
  const hull::HullMesh& mesh = model.hydrostatics().mesh();
  const std::vector<double> v = numbers_after(json, "vertices");
  const std::vector<double> t = numbers_after(json, "triangles");
  ASSERT_EQ(v.size(), 3 * mesh.vertices.size());
  ASSERT_EQ(t.size(), 3 * mesh.triangles.size());
  double max_err = 0, keel = -1e9;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      max_err = std::max(max_err, std::abs(v[3 * i + static_cast<std::size_t>(k)] - mesh.vertices[i][k]));
    }
    keel = std::max(keel, v[3 * i + 2]);
  }
  EXPECT_LT(max_err, 1e-3);  // 5 significant digits of metres on a 35 m hull
  // Body z is down from G: the keel (baseline, z_hull = 0) is KG below G.
  EXPECT_NEAR(keel, model.hydrostatics().cg().z(), 1e-3);
  // Every index of every triangle, in order.
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      ASSERT_EQ(static_cast<long>(t[3 * i + k]), static_cast<long>(mesh.triangles[i][k]))
          << "triangle " << i << " corner " << k;
    }
  }
}

// The logged geometry gives the same mesh as the hull library, so a log alone is enough: here the
// configuration names a hull file that does not exist, and the view still has the hull.
TEST(ViewData, LoggedGeometryIsEnoughAndGivesTheSameMesh) {
  run_info_t info = default_run_info();
  const Config c = Config::from_ini_text(info.config_ini, "test");
  hull::HullModel model(c);
  const hull_geometry_t msg = hull::geometry_message(model, c);
  hull::HullGeometry g;
  Eigen::Vector3d cg;
  ASSERT_TRUE(hull::from_message(msg, g, cg));
  hull::HullMesh mesh = hull::build_mesh(g);
  mesh.translate(Eigen::Vector3d(cg.x(), 0.0, -cg.z()));
  const hull::HullMesh& used = model.hydrostatics().mesh();
  ASSERT_EQ(mesh.vertices.size(), used.vertices.size());
  for (std::size_t i = 0; i < used.vertices.size(); ++i) EXPECT_EQ(mesh.vertices[i], used.vertices[i]) << i;
  EXPECT_EQ(mesh.triangles, used.triangles);
  EXPECT_LT(msg.getEncodedSize(), 60 * 1024);  // a routine message (docs/references/architecture.md §4)

  const std::string missing = "/nonexistent/shipsim_view_test.hull";
  const std::string key = "hull = ";
  const std::size_t at = info.config_ini.find("\n" + key);
  ASSERT_NE(at, std::string::npos);
  const std::size_t eol = info.config_ini.find('\n', at + 1);
  info.config_ini.replace(at + 1, eol - at - 1, key + missing);
  EXPECT_THROW(view::run_json(info, std::nullopt, std::nullopt), ConfigError);  // the file is needed
  const std::string json = view::run_json(info, std::nullopt, msg);              // the log is enough
  EXPECT_EQ(numbers_after(json, "vertices").size(), 3 * used.vertices.size());
  EXPECT_NE(json.find("\"source\":\"SHIPSIM_HULL_GEOMETRY\""), std::string::npos);
}

TEST(ViewData, LogStatesOncePerSeqAndWaveOncePerField) {
  const std::string path = temp_log("view_data_test");
  {
    logs::LogWriter w(path);
    w.write("SHIPSIM_RUN_INFO", encode(default_run_info()));
    wave_field_t wf{};
    wf.field_id = 7;
    wf.description = "regular </script> test";
    wf.num_components = 1;
    wf.amplitude_m = {1.0};
    wf.omega_radps = {0.7};
    wf.wavenumber_radpm = {0.05};
    wf.direction_rad = {1.5};
    wf.phase_rad = {0.0};
    w.write("SHIPSIM_WAVE_FIELD", encode(wf));
    w.write("SHIPSIM_WAVE_FIELD", encode(wf));  // latched: the same realisation again
    for (int seq : {0, 1, 1, 2}) {              // seq 1 re-sent
      ship_state_t s{};
      s.seq = seq;
      s.t_s = 0.1 * seq;
      s.eta[3] = 0.01 * seq;
      w.write("SHIPSIM_STATE", encode(s));
    }
  }
  const view::LogView v = view::read_log_view(path);
  EXPECT_EQ(v.states, 3u);
  EXPECT_EQ(v.wave_components, 1u);
  EXPECT_EQ(numbers_after(v.json, "phi"), (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(numbers_after(v.json, "a").size(), 1u);  // one wave field, one component
  std::size_t fields = 0;
  for (std::size_t p = v.json.find("\"field_id\""); p != std::string::npos; p = v.json.find("\"field_id\"", p + 1)) ++fields;
  EXPECT_EQ(fields, 1u);
  // The page: nothing in the data closes its script element.
  const std::string page = view::page_with_data(view::page_html(), v.json);
  EXPECT_EQ(page.find("__SHIPSIM_VIEW_DATA__"), std::string::npos);
  EXPECT_NE(page.find("regular \\u003c/script> test"), std::string::npos);
  std::size_t closes = 0;
  for (std::size_t p = page.find("</script>"); p != std::string::npos; p = page.find("</script>", p + 1)) ++closes;
  EXPECT_EQ(closes, 2u);  // the data's and the code's, no more
  std::filesystem::remove(path);
}

TEST(ViewData, LogWithoutRunInfoIsRefused) {
  const std::string path = temp_log("view_data_no_info");
  {
    logs::LogWriter w(path);
    ship_state_t s{};
    w.write("SHIPSIM_STATE", encode(s));
  }
  try {
    view::read_log_view(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no SHIPSIM_RUN_INFO"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(ViewData, PageHasThreeInlinedAndOneDataSlot) {
  const std::string_view page = view::page_html();
  EXPECT_NE(page.find("const THREE={"), std::string_view::npos);
  EXPECT_NE(page.find("WebGLRenderer:"), std::string_view::npos);  // an export, rewritten
  EXPECT_EQ(page.find("export{"), std::string_view::npos);
  const std::size_t slot = page.find("__SHIPSIM_VIEW_DATA__");
  ASSERT_NE(slot, std::string_view::npos);
  EXPECT_EQ(page.find("__SHIPSIM_VIEW_DATA__", slot + 1), std::string_view::npos);
  EXPECT_THROW(view::page_with_data("<html></html>", "{}"), std::logic_error);
}
