#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include "crewsim/physics/hgv_fit.h"
#include "crewsim/physics/mesh_hull.h"
#include "crewsim/physics/paraboloid_hull.h"
#include "crewsim/util/check.h"
#include "crewsim_test_util.h"

namespace crewsim::physics {
namespace {

using test::RelNear;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("crewsim_h2_" + std::to_string(::getpid()) + "_" + name)).string();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshHull, UnitCubeHalfImmersed) {
  // Unit cube centred on H: at y_H = 0, level, the lower half is wet.
  const MeshHull cube = MeshHull::LoadStl(test::SourcePath("tests/data/unit_cube.stl"));
  EXPECT_NEAR(cube.TotalVolume(), 1.0, 1e-14);
  EXPECT_NEAR(cube.LengthOverall(), 1.0, 1e-14);
  const HullGeometry g = cube.Compute(0.0, 0.0);
  EXPECT_NEAR(g.V_imm, 0.5, 1e-14);
  EXPECT_NEAR(g.p_HB_H.x(), 0.0, 1e-14);
  EXPECT_NEAR(g.p_HB_H.y(), -0.25, 1e-14);
  EXPECT_NEAR(g.Gamma_s, 1.0 + 4 * 0.5, 1e-14);  // bottom + four half sides
  EXPECT_NEAR(g.Gamma_w, 1.0, 1e-14);
  EXPECT_NEAR(g.l_wl, 1.0, 1e-14);
  // Raised by 0.2 m: 0.3 m immersed; fully sunk: the whole cube, B at H.
  EXPECT_NEAR(cube.Compute(0.2, 0.0).V_imm, 0.3, 1e-14);
  const HullGeometry sunk = cube.Compute(-2.0, 0.05);
  EXPECT_NEAR(sunk.V_imm, 1.0, 1e-13);
  EXPECT_NEAR(sunk.p_HB_H.norm(), 0.0, 1e-13);
  EXPECT_NEAR(sunk.Gamma_s, 6.0, 1e-13);
  EXPECT_EQ(cube.Compute(2.0, 0.0).V_imm, 0.0);
}

TEST(MeshHull, PitchedCubeMatchesTrapezoidClosedForm) {
  // Water through H, hull pitched by psi: the wet part of the unit square
  // section is the trapezoid y < -x tan(psi), area 1/2, centroid
  // (-t/6, t^2/12 - 1/4) with t = tan(psi); wetted area stays 3 m^2.
  const MeshHull cube = MeshHull::LoadStl(test::SourcePath("tests/data/unit_cube.stl"));
  for (double psi : {-0.4, 0.1, 0.3}) {
    const double t = std::tan(psi);
    const HullGeometry g = cube.Compute(0.0, psi);
    EXPECT_NEAR(g.V_imm, 0.5, 1e-14);
    EXPECT_TRUE(test::MatricesNear(g.p_HB_H, Vector2(-t / 6.0, t * t / 12.0 - 0.25), 1e-14));
    EXPECT_NEAR(g.Gamma_s, 3.0, 1e-14);
    EXPECT_NEAR(g.l_wl, 1.0, 1e-14);
    EXPECT_NEAR(g.Gamma_w, 1.0, 1e-14);
  }
}

TEST(MeshHull, ParaboloidMeshAgreesWithExactToMeshResolution) {
  const ParaboloidHullParams p = DefaultParaboloidHull(BoatClass::k1x);
  const ParaboloidHull exact(p);
  const std::string path = TempPath("paraboloid.stl");
  WriteAsciiStl(path, TriangulateParaboloid(p, 60, 240));
  const MeshHull mesh = MeshHull::LoadStl(path);
  std::remove(path.c_str());
  // Whole mesh: paraboloid volume up to the gunwale, pi a b D^2/2, a b = L B/(4T).
  EXPECT_TRUE(RelNear(mesh.TotalVolume(), kPi * p.L * p.B / (4.0 * p.T) * p.D * p.D / 2.0, 2e-3));
  for (double y_H : {0.0, 0.03}) {
    for (double psi : {-0.01, 0.0, 0.015}) {
      const HullGeometry e = exact.Compute(y_H, psi), m = mesh.Compute(y_H, psi);
      SCOPED_TRACE(::testing::Message() << "y_H " << y_H << " psi " << psi);
      // Inscribed polyhedron: errors O(h^2), measured about 2e-4 relative.
      EXPECT_TRUE(RelNear(m.V_imm, e.V_imm, 2e-3));
      EXPECT_TRUE(RelNear(m.Gamma_s, e.Gamma_s, 2e-3));
      EXPECT_TRUE(RelNear(m.Gamma_w, e.Gamma_w, 3e-3));
      EXPECT_TRUE(RelNear(m.l_wl, e.l_wl, 2e-3));
      EXPECT_NEAR(m.p_HB_H.x(), e.p_HB_H.x(), 2e-3);
      EXPECT_NEAR(m.p_HB_H.y(), e.p_HB_H.y(), 2e-4);
    }
  }
}

TEST(MeshHull, HgvFitOfTheMeshMatchesTheFitOfTheExactHull) {
  // The online model does not care where chi comes from (SPRINT section IV-A):
  // a fit of the triangulated paraboloid agrees with a fit of the exact one.
  const ParaboloidHullParams p = DefaultParaboloidHull(BoatClass::k1x);
  const ParaboloidHull exact(p);
  const MeshHull mesh(TriangulateParaboloid(p, 60, 240), "paraboloid");
  const HgvFit::Grid grid = HgvFit::DefaultGrid(exact, BoatClass::k1x);
  const HgvFit f_exact = HgvFit::Fit(exact, grid), f_mesh = HgvFit::Fit(mesh, grid);
  EXPECT_LT(f_mesh.max_rel_residual(), 1e-2);
  for (double y : {grid.y_min + 0.011, 0.5 * (grid.y_min + grid.y_max), grid.y_max - 0.013}) {
    for (double psi : {-0.013, 0.004}) {
      const HullGeometry e = f_exact.Evaluate(y, psi), m = f_mesh.Evaluate(y, psi);
      EXPECT_TRUE(RelNear(m.V_imm, e.V_imm, 3e-3));
      EXPECT_TRUE(RelNear(m.Gamma_s, e.Gamma_s, 3e-3));
      EXPECT_NEAR(m.p_HB_H.x(), e.p_HB_H.x(), 3e-3);
    }
  }
}

TEST(MeshHull, BinaryStlAndInwardNormalsGiveTheSameHull) {
  const MeshHull ascii = MeshHull::LoadStl(test::SourcePath("tests/data/unit_cube.stl"));
  // Binary copy with every triangle reversed (inward normals): flipped on load.
  const std::string path = TempPath("cube.bin.stl");
  {
    std::ofstream out(path, std::ios::binary);
    const char header[80] = "binary cube";
    out.write(header, 80);
    const auto n = static_cast<std::uint32_t>(ascii.triangles().size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const Triangle& t : ascii.triangles()) {
      float rec[12] = {0, 0, 0};
      const Triangle r{t[0], t[2], t[1]};
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) rec[3 + 3 * k + i] = static_cast<float>(r[static_cast<std::size_t>(k)](i));
      out.write(reinterpret_cast<const char*>(rec), sizeof rec);
      const std::uint16_t attr = 0;
      out.write(reinterpret_cast<const char*>(&attr), 2);
    }
  }
  const MeshHull binary = MeshHull::LoadStl(path);
  std::remove(path.c_str());
  EXPECT_NEAR(binary.TotalVolume(), 1.0, 1e-14);
  const HullGeometry a = ascii.Compute(0.1, 0.02), b = binary.Compute(0.1, 0.02);
  EXPECT_NEAR(a.V_imm, b.V_imm, 1e-14);
  EXPECT_TRUE(test::MatricesNear(a.p_HB_H, b.p_HB_H, 1e-14));
}

TEST(MeshHull, RejectsOpenAndInconsistentMeshes) {
  const MeshHull cube = MeshHull::LoadStl(test::SourcePath("tests/data/unit_cube.stl"));
  std::vector<Triangle> open = cube.triangles();
  open.pop_back();
  EXPECT_NE(ErrorOf([&] { MeshHull(open, "open_cube"); }).find("'open_cube' is not closed"),
            std::string::npos);
  std::vector<Triangle> flipped = cube.triangles();
  std::swap(flipped[0][1], flipped[0][2]);
  EXPECT_NE(ErrorOf([&] { MeshHull(flipped, "bad"); }).find("consistently oriented"),
            std::string::npos);
  std::vector<Triangle> degenerate = cube.triangles();
  degenerate[0][1] = degenerate[0][0];
  EXPECT_NE(ErrorOf([&] { MeshHull(degenerate, "bad"); }).find("degenerate"), std::string::npos);
  EXPECT_THROW(MeshHull({}, "empty"), Error);
}

TEST(MeshHull, StlParseErrorsNameFileAndLine) {
  const std::string path = TempPath("broken.stl");
  WriteText(path,
            "solid broken\n"
            "  facet normal 0 0 1\n"
            "    outer loop\n"
            "      vertex 0 0 0\n"
            "      vertex 1 zero 0\n");
  std::string what = ErrorOf([&] { MeshHull::LoadStl(path); });
  EXPECT_NE(what.find(path + ":5:"), std::string::npos) << what;
  EXPECT_NE(what.find("'zero'"), std::string::npos) << what;

  WriteText(path, "solid s\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n");
  what = ErrorOf([&] { MeshHull::LoadStl(path); });
  EXPECT_NE(what.find("unexpected end of file"), std::string::npos) << what;
  EXPECT_NE(what.find(path + ":4:"), std::string::npos) << what;

  WriteText(path, "solid s\n facet normal 0 0 1\n outer lop\n");
  what = ErrorOf([&] { MeshHull::LoadStl(path); });
  EXPECT_NE(what.find(path + ":3: expected 'loop', got 'lop'"), std::string::npos) << what;

  WriteText(path, "hello world\n");
  what = ErrorOf([&] { MeshHull::LoadStl(path); });
  EXPECT_NE(what.find("neither ASCII"), std::string::npos) << what;
  std::remove(path.c_str());

  what = ErrorOf([&] { MeshHull::LoadStl("/nonexistent/hull.stl"); });
  EXPECT_NE(what.find("cannot open STL file /nonexistent/hull.stl"), std::string::npos) << what;
}

}  // namespace
}  // namespace crewsim::physics
