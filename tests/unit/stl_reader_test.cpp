// STL hulls: the reader's format detection, repair and rejection (stl_reader.cpp), and a built-in
// hull written as STL reading back to the same ship (mesh_hull.cpp): hydrostatics and GZ.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "shipsim/config.hpp"
#include "shipsim/hydrostatics.hpp"
#include "shipsim/mesh_hull.hpp"
#include "shipsim/stl_reader.hpp"

using namespace shipsim;
using namespace shipsim::hull;

namespace {

struct Surface {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> t;
};

Surface surface_of(const std::string& spec, int stations = 41, int pps = 16) {
  Surface s;
  hull_surface(load_hull(spec, ".", stations, pps), s.v, s.t);
  return s;
}

std::string ascii(const Surface& s) { return write_stl_ascii(s.v, s.t, "test"); }

Particulars particulars(const HullGeometry& g, double draft, double kg) {
  LoadingCondition lc;
  lc.draft = draft;
  lc.kg = kg;
  Hydrostatics h(g, lc);
  return h.particulars();
}

std::string error_of(const std::string& bytes) {
  try {
    read_stl(bytes, "bad.stl");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kWigley = "wigley:L=3,B=0.3,T=0.1875,D=0.25";

}  // namespace

TEST(StlReader, AsciiAndBinaryOfTheSameMeshAreIdentical) {
  // float32 coordinates (the binary format's), printed exactly in the ASCII file.
  Surface s = surface_of(kWigley);
  for (auto& p : s.v) p = p.cast<float>().cast<double>();
  const std::string a = ascii(s), b = write_stl_binary(s.v, s.t, "test");
  ASSERT_TRUE(looks_like_stl(a));
  ASSERT_TRUE(looks_like_stl(b));
  const StlMesh ma = read_stl(a, "a.stl"), mb = read_stl(b, "b.stl");
  EXPECT_FALSE(ma.binary);
  EXPECT_TRUE(mb.binary);
  ASSERT_EQ(ma.vertices.size(), mb.vertices.size());
  ASSERT_EQ(ma.triangles, mb.triangles);
  for (std::size_t i = 0; i < ma.vertices.size(); ++i) EXPECT_EQ(ma.vertices[i], mb.vertices[i]);
  EXPECT_EQ(ma.volume, mb.volume);
}

TEST(StlReader, BinaryWhoseHeaderSaysSolidIsStillBinary) {
  const Surface s = surface_of("box:L=4,B=1,D=1", 5, 6);
  std::string b = write_stl_binary(s.v, s.t, "x");
  std::memcpy(b.data(), "solid made by a CAD tool", 24);
  EXPECT_TRUE(read_stl(b, "b.stl").binary);
}

TEST(StlReader, WindingIsRepairedAndOrientedByVolume) {
  // The box: no collapsed end sections (a mixed winding would hide their cancelling pairs).
  const Surface s = surface_of("box:L=40,B=8,D=4", 21, 10);
  const double v0 = read_stl(ascii(s), "a.stl").volume;
  Surface inward = s, mixed = s;
  for (auto& t : inward.t) std::swap(t[1], t[2]);
  for (std::size_t i = 0; i < mixed.t.size(); i += 3) std::swap(mixed.t[i][1], mixed.t[i][2]);
  const StlMesh mi = read_stl(ascii(inward), "i.stl"), mm = read_stl(ascii(mixed), "m.stl");
  EXPECT_TRUE(mi.flipped);
  EXPECT_NEAR(mi.volume, v0, 1e-12 * v0);
  EXPECT_NEAR(mm.volume, v0, 1e-12 * v0);
  EXPECT_GT(v0, 0.0);
}

TEST(StlReader, DuplicateAndDegenerateFacetsAreDroppedWithAWarning) {
  Surface s = surface_of(kWigley, 21, 10);
  const StlMesh m0 = read_stl(ascii(s), "a.stl");
  const double v0 = m0.volume;
  s.t.push_back(s.t[5]);
  s.t.push_back({s.t[7][1], s.t[7][2], s.t[7][0]});  // the same facet, rotated
  s.t.push_back({s.t[9][0], s.t[9][0], s.t[9][1]});  // zero area
  const StlMesh m = read_stl(ascii(s), "d.stl");
  // The Wigley's collapsed end sections hold pairs wound oppositely (dropped in m0 too).
  EXPECT_EQ(m.duplicates_dropped, m0.duplicates_dropped + 2);
  EXPECT_GE(m.degenerate_dropped, 1);
  EXPECT_NEAR(m.volume, v0, 1e-12 * v0);
  EXPECT_FALSE(m.warnings.empty());
}

TEST(StlReader, ASliverGapIsClosedAndARealHoleIsRejected) {
  Surface s = surface_of(kWigley, 41, 16);
  const double v0 = read_stl(ascii(s), "a.stl").volume;
  // One facet of ~5600 on the bottom: 2e-4 of the surface, closed by a fan with one warning.
  Surface one = s;
  one.t.erase(one.t.begin() + 40);
  const StlMesh m = read_stl(ascii(one), "gap.stl");
  EXPECT_EQ(m.gaps_closed, 1);
  EXPECT_GT(m.gap_area, 0.0);
  EXPECT_NEAR(m.volume, v0, 1e-4 * v0);
  // Twenty facets: more than 1e-3 of the surface, a hole.
  Surface many = s;
  for (int i = 0; i < 20; ++i) many.t.erase(many.t.begin() + 40 + 7 * i);
  const std::string e = error_of(ascii(many));
  EXPECT_NE(e.find("bad.stl: a hole below the deck"), std::string::npos) << e;
}

TEST(StlReader, AMeshOpenAtTheDeckIsClosedThere) {
  Surface s = surface_of(kWigley, 21, 10);
  const double v0 = read_stl(ascii(s), "a.stl").volume;
  Surface open;
  open.v = s.v;
  for (const auto& t : s.t) {
    bool deck = true;
    for (int i : t) deck = deck && std::abs(s.v[static_cast<std::size_t>(i)].z() - 0.25) < 1e-12;
    if (!deck) open.t.push_back(t);
  }
  ASSERT_LT(open.t.size(), s.t.size());
  const StlMesh m = read_stl(ascii(open), "open.stl");
  EXPECT_TRUE(m.deck_closed);
  EXPECT_NEAR(m.volume, v0, 1e-9 * v0);  // the deck is flat: the fan is exact
}

TEST(StlReader, FilesThatCannotBeAHullAreOneLineNamingTheProblem) {
  const Surface s = surface_of("box:L=4,B=1,D=1", 5, 6);
  const std::string b = write_stl_binary(s.v, s.t, "x");
  EXPECT_NE(error_of(b.substr(0, b.size() - 10)).find("truncated"), std::string::npos);
  EXPECT_NE(error_of(b + std::string(50, '\0')).find("too long"), std::string::npos);
  EXPECT_NE(error_of(b.substr(0, 60)).find("truncated binary STL"), std::string::npos);
  std::string nan = b;
  const float q = std::nanf("");
  std::memcpy(nan.data() + 84 + 50 * 3 + 12, &q, 4);
  EXPECT_NE(error_of(nan).find("NaN"), std::string::npos);
  std::string text = ascii(s);
  const auto at = text.find("vertex ") + 7;
  EXPECT_NE(error_of(text.substr(0, at) + "inf" + text.substr(text.find(' ', at))).find("NaN"),
            std::string::npos);
  const std::string half = text.substr(0, text.find('\n', text.size() / 2) + 1);
  EXPECT_NE(error_of(half).find("truncated ASCII"), std::string::npos) << error_of(half);
  // A fin on an existing edge: three facets on one edge.
  Surface fin = s;
  fin.v.emplace_back(2, 5, 5);
  fin.t.push_back({fin.t[0][0], fin.t[0][1], static_cast<int>(fin.v.size()) - 1});
  EXPECT_NE(error_of(ascii(fin)).find("non-manifold edge"), std::string::npos);
  // A tetrahedron flattened into a plane: every facet has zero area.
  Surface flat;
  flat.v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0}};
  flat.t = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  EXPECT_NE(error_of(ascii(flat)).find("volume"), std::string::npos) << error_of(ascii(flat));
  for (const std::string& e : {error_of(b.substr(0, 100)), error_of(nan), error_of(ascii(fin))}) {
    EXPECT_EQ(e.rfind("bad.stl: ", 0), 0u) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(MeshHull, BuiltInHullsWrittenAsStlReadBackToTheSameShip) {
  // ASCII at 17 digits carries the doubles exactly, so the mesh is the same set of triangles;
  // only the summation order (vertex welding renumbers, the ring fast path of the built-in mesh
  // is not used) and the zero-area facets the reader drops can change the last bits.
  struct Case {
    const char* spec;
    double draft, kg;
  } cases[] = {{"box:L=40,B=8,D=4", 2.0, 2.5}, {kWigley, 0.1875, 0.13}};
  const std::string dir = ::testing::TempDir();
  for (const auto& c : cases) {
    const HullGeometry g = load_hull(c.spec, ".", 41, 16);
    Surface s;
    hull_surface(g, s.v, s.t);
    const std::string file = dir + "/roundtrip.stl";
    std::ofstream(file, std::ios::binary) << ascii(s);
    const HullGeometry m = load_hull(file, ".", 41, 16);
    ASSERT_TRUE(m.surface);
    EXPECT_NEAR(m.lpp, g.lpp, 1e-12);
    // The mesh's beam is its bounding box: the Wigley's offsets just below the waterline stand
    // 0.16 % proud of B/2 (they carry the area the chords miss), the box's are B/2.
    double half = 0;
    for (const auto& p : s.v) half = std::max(half, std::abs(p.y()));
    EXPECT_NEAR(m.beam, 2 * half, 1e-12);
    EXPECT_NEAR(m.beam / g.beam, 1.0, 2e-3);
    EXPECT_NEAR(m.depth, g.depth, 1e-12);
    LoadingCondition lc;
    lc.draft = c.draft;
    lc.kg = c.kg;
    Hydrostatics a(g, lc), b(m, lc);
    const Particulars pa = a.particulars(), pb = b.particulars();
    EXPECT_NEAR(pb.displacement_m3 / pa.displacement_m3, 1.0, 1e-12) << c.spec;
    EXPECT_NEAR(pb.gm_m, pa.gm_m, 1e-9 * g.beam) << c.spec;
    EXPECT_NEAR(pb.gml_m / pa.gml_m, 1.0, 1e-9) << c.spec;
    EXPECT_NEAR(pb.kb_m, pa.kb_m, 1e-12 * g.depth) << c.spec;
    EXPECT_NEAR(pb.lcb_m, pa.lcb_m, 1e-9 * g.lpp) << c.spec;
    for (double deg : {10.0, 30.0, 60.0}) {
      for (bool free_trim : {false, true}) {
        EXPECT_NEAR(b.gz(deg2rad(deg), free_trim), a.gz(deg2rad(deg), free_trim), 1e-9 * g.beam)
            << c.spec << " " << deg;
      }
    }
  }
}

TEST(MeshHull, FrameKeysXAftZDownMillimetresGiveTheSameShip) {
  const Surface s = surface_of(kWigley, 41, 16);
  Surface mm = s;
  // The file's frame (x forward, y port, z up) turned to x aft, z down (y stays port: right-handed)
  // and written in millimetres.
  for (auto& p : mm.v) p = Eigen::Vector3d(-p.x(), p.y(), -p.z()) * 1000.0;
  MeshFrame f;
  f.x_aft = true;
  f.z_down = true;
  f.scale = 1e-3;
  const HullGeometry a = mesh_hull(ascii(s), "m.stl", MeshFrame{}, 41, 16);
  const HullGeometry b = mesh_hull(ascii(mm), "mm.stl", f, 41, 16);
  const Particulars pa = particulars(a, 0.1875, 0.13), pb = particulars(b, 0.1875, 0.13);
  EXPECT_NEAR(pb.displacement_m3 / pa.displacement_m3, 1.0, 1e-12);
  EXPECT_NEAR(pb.gm_m, pa.gm_m, 1e-10);
  EXPECT_NEAR(pb.lcb_m, pa.lcb_m, 1e-10);
  EXPECT_NEAR(pb.waterplane_area_m2 / pa.waterplane_area_m2, 1.0, 1e-10);
  // A point given in the file's frame lands where the same point of the other file does.
  const Eigen::Vector3d g_file(1.2, 0.0, 0.13);
  const Eigen::Vector3d ha = mesh_to_hull(*a.surface, g_file);
  const Eigen::Vector3d hb = mesh_to_hull(*b.surface, Eigen::Vector3d(-1200, 0, -130));
  EXPECT_NEAR((ha - hb).norm(), 0.0, 1e-12);
  EXPECT_NEAR((hull_to_mesh(*b.surface, hb) - Eigen::Vector3d(-1200, 0, -130)).norm(), 0, 1e-9);
  // Sections cut from the mesh match the hull's own sections (same stations).
  const HullGeometry w = load_hull(kWigley, ".", 41, 16);
  EXPECT_NEAR(b.sections[20].x, w.sections[20].x, 1e-9);
  double maxy = 0;
  for (const auto& p : b.sections[20].points) maxy = std::max(maxy, p.y);
  EXPECT_NEAR(maxy, 0.15, 1e-9);
}

TEST(BuiltInWigley, DisplacementWithinOnePerMilleAtTheDefaultResolution) {
  // 4LBT/9 = 0.075 m^3 for L 3, B 0.3, T 0.1875 (docs/references/ship_physics.md §2.1). At 41 stations and 16
  // points the chords alone gave 0.35 % low (GM 0.5 % high); the interior offsets now carry the
  // sections' exact area and what is left is the trapezoid along x, -h^2/4 = -0.0625 %.
  const double L = 3, B = 0.3, T = 0.1875, KG = 0.13;
  const Particulars p = particulars(load_hull(kWigley, ".", 41, 16), T, KG);
  EXPECT_NEAR(p.displacement_m3 / (4 * L * B * T / 9), 1.0, 1e-3);
  EXPECT_NEAR(p.kb_m / (5 * T / 8), 1.0, 1e-4);
  EXPECT_NEAR(p.waterplane_area_m2 / (2 * L * B / 3), 1.0, 1e-3);
  // GM = KB + BM - KG: BM from the faceted waterline, 0.08 % low; measured -0.12 % on GM.
  const double GM = 5 * T / 8 + 3 * B * B / (35 * T) - KG;
  EXPECT_NEAR(p.gm_m / GM, 1.0, 1.5e-3);
}
