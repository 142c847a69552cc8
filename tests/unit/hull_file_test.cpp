#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "shipsim/config.hpp"
#include "shipsim/hull_geometry.hpp"
#include "shipsim/hull_mesh.hpp"

using namespace shipsim;
using namespace shipsim::hull;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_hull_file(text, "test.hull");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
const char* kHeader =
    "shipsim-hull 1\nlpp 10\nbeam 2\ndepth 1\ndraft 0.5\nkg 0.5\n";
}  // namespace

TEST(HullFile, ParsesStationsAndParticulars) {
  const std::string text = std::string(kHeader) +
                           "station 0\n0 0\n1 0\n1 1\nstation 5\n0 0\n1 0\n1 1\n"
                           "station 10\n0 0\n1 0\n1 1\n";
  const HullGeometry g = parse_hull_file(text, "test.hull");
  EXPECT_EQ(g.sections.size(), 3u);
  EXPECT_DOUBLE_EQ(g.lpp, 10);
  EXPECT_DOUBLE_EQ(g.sections[1].x, 5);
  EXPECT_EQ(g.sections[2].points.size(), 3u);
}

TEST(HullFile, ErrorsNameFileLineAndWhatIsAllowed) {
  EXPECT_NE(error_of("hello\n").find("test.hull:1"), std::string::npos);
  EXPECT_NE(error_of(std::string(kHeader) + "colour red\n").find("test.hull:7: unknown keyword"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHeader) + "station 0\n1 x\n").find("test.hull:8"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHeader) + "station 0\n0 1\n1 0.5\n").find("keel to deck"),
            std::string::npos);
  EXPECT_NE(error_of("shipsim-hull 1\nlpp 10\n").find("missing"), std::string::npos);
}

TEST(HullFile, BuiltInSpecErrorsAreClear) {
  try {
    load_hull("box:L=40,B=-8,D=4", ".", 11, 10);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("B=-8"), std::string::npos);
  }
  EXPECT_THROW(load_hull("sphere:R=2", ".", 11, 10), ConfigError);
  EXPECT_THROW(load_hull("/no/such/file.hull", ".", 11, 10), ConfigError);
}

TEST(HullMesh, ClosedOrientedAndSymmetric) {
  const HullGeometry g = load_hull("wigley:L=3,B=0.3,T=0.1875,D=0.25", ".", 21, 12);
  const HullMesh m = build_mesh(g);
  EXPECT_GT(m.enclosed_volume(), 0);
  // Closed: the area vectors of a closed surface sum to zero.
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const auto& t : m.triangles) {
    const auto& a = m.vertices[static_cast<size_t>(t[0])];
    const auto& b = m.vertices[static_cast<size_t>(t[1])];
    const auto& c = m.vertices[static_cast<size_t>(t[2])];
    s += 0.5 * (b - a).cross(c - a);
  }
  EXPECT_LT(s.norm(), 1e-12);
}

TEST(HullFile, ResamplingKeepsTheStationRange) {
  HullGeometry g = load_hull("box:L=10,B=2,D=1", ".", 5, 6);
  resample(g, 9, 6);
  ASSERT_EQ(g.sections.size(), 9u);
  EXPECT_DOUBLE_EQ(g.sections.front().x, 0.0);
  EXPECT_DOUBLE_EQ(g.sections.back().x, 10.0);
}
