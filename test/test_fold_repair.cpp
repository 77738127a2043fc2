// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/fold_repair.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/resizing_solver.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <set>
#include <utility>

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

// The unit cube meshed once (no model to refine towards), and its naive
// scaling by 1.5 x 1 x 1.2, which every test here then damages.
class Cube_mesh : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    CAR::Protective_mesh_options options;
    options.target_tets = 3000;
    const CAR::Axis_box cube{{0, 0, 0}, {1, 1, 1}};
    mesh = new CAR::Protective_mesh(
        CAR::make_protective_mesh(cube, cube.diagonal(), {{0.5, 0.5, 0.5}}, {0.0}, options));
  }
  static void TearDownTestSuite() { delete mesh; }

  static std::vector<CAR::Vec3> scaled() {
    std::vector<CAR::Vec3> x = mesh->points;
    for (CAR::Vec3& p : x) p = {1.5 * p[0], p[1], 1.2 * p[2]};
    return x;
  }
  static std::size_t inverted(const std::vector<CAR::Vec3>& x) {
    const auto dets = CAR::deformation_determinants(*mesh, x);
    return std::size_t(std::count_if(dets.begin(), dets.end(), [](double d) { return !(d > 0); }));
  }
  static bool on_box(std::size_t v) { return mesh->box_faces[v] != 0; }
  // the vertices within `rings` tetrahedron hops of `v`
  static std::set<std::size_t> rings_around(std::size_t v, int rings) {
    std::set<std::size_t> near{v};
    for (int r = 0; r < rings; ++r) {
      std::set<std::size_t> next = near;
      for (const auto& t : mesh->tets)
        if (std::any_of(t.begin(), t.end(), [&](std::size_t w) { return near.count(w) > 0; }))
          next.insert(t.begin(), t.end());
      near = std::move(next);
    }
    return near;
  }
  // the interior vertex nearest `p`, and a vertex sharing a tetrahedron with it
  static std::pair<std::size_t, std::size_t> interior_vertex_and_neighbour(const CAR::Vec3& p) {
    std::size_t best = 0;
    double best_d = 1e300;
    for (std::size_t v = 0; v < mesh->points.size(); ++v) {
      const CAR::Vec3& q = mesh->points[v];
      const double d = std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]);
      if (!on_box(v) && d < best_d) best = v, best_d = d;
    }
    for (const auto& t : mesh->tets)
      if (std::find(t.begin(), t.end(), best) != t.end())
        for (std::size_t w : t)
          if (w != best) return {best, w};
    return {best, best};
  }

  static CAR::Protective_mesh* mesh;
};
CAR::Protective_mesh* Cube_mesh::mesh = nullptr;

// The barbell with its spheres important, and resizing options so stiff
// (contrast 1e4 on 8000 tets) that the free tetrahedra beside the spheres
// turn over: the folds the resizer's repair and retries deal with.
struct Stiff_barbell {
  CAR::Scene scene = CAR::make_barbell();
  std::vector<std::array<std::size_t, 3>> triangles =
      CAR::triangulate_polygons(scene.soup).triangles;
  std::vector<double> importance = [this] {
    std::vector<double> values(scene.soup.points.size(), 0.0);
    for (std::size_t v : scene.important_vertices()) values[v] = 1;
    return values;
  }();
  CAR::Resizing_options options = [] {
    CAR::Resizing_options o;
    o.protective_mesh.target_tets = 8000;
    o.contrast = 1e4;
    return o;
  }();
  CAR::Model_resizer resizer() const {
    return CAR::Model_resizer(scene.soup.points, triangles, importance, options);
  }
};

}  // namespace

TEST_F(Cube_mesh, AFoldIsPutRightByMovingOnlyVerticesNearIt) {
  std::vector<CAR::Vec3> x = scaled();
  const auto [v, w] = interior_vertex_and_neighbour({0.5, 0.5, 0.5});
  // v pushed through its neighbour, 1.6 times as far as w: its tetrahedra
  // on w's side turn over
  for (int c = 0; c < 3; ++c) x[v][c] += 1.6 * (x[w][c] - x[v][c]);
  const std::vector<CAR::Vec3> damaged = x;
  ASSERT_GT(inverted(x), 0u);

  const CAR::Fold_repair_options options;
  const CAR::Fold_repair_result r = CAR::repair_folds(*mesh, x, options);
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(r.inverted_before, inverted(damaged));
  EXPECT_EQ(inverted(x), 0u);
  EXPECT_GE(r.moved_vertices, 1u);
  EXPECT_LE(r.moved_vertices, options.max_vertices);
  // the moves stay within the rings the set may grow by: each growth adds
  // up to two (the neighbours of the vertices of the tetrahedra still low)
  const std::set<std::size_t> near = rings_around(v, 2 * options.max_rings + 1);
  std::size_t moved = 0;
  for (std::size_t u = 0; u < x.size(); ++u) {
    if (x[u] == damaged[u]) continue;
    ++moved;
    EXPECT_TRUE(near.count(u)) << "vertex " << u << " moved, far from the fold";
  }
  EXPECT_EQ(moved, r.moved_vertices);
}

namespace {

// The cube grown to 5 x 5 x 1 around the column x, y in [0.35, 0.65],
// which is scaled by `column` in x and y, with a vertex in the middle of
// the column pushed through its neighbour: tetrahedra there turn over.
std::vector<CAR::Vec3> fold_in_a_grown_box(const CAR::Protective_mesh& mesh, double column,
                                           std::pair<std::size_t, std::size_t> pushed) {
  const double k = (5 - 0.3 * column) / 0.7;  // the slope outside the column
  const auto grown = [&](double t) {
    return t < 0.35 ? k * t : t < 0.65 ? 0.35 * k + column * (t - 0.35)
                                       : 0.35 * k + 0.3 * column + k * (t - 0.65);
  };
  std::vector<CAR::Vec3> x = mesh.points;
  for (CAR::Vec3& p : x) p = {grown(p[0]), grown(p[1]), p[2]};
  const auto [v, w] = pushed;
  for (int c = 0; c < 3; ++c) x[v][c] += 1.6 * (x[w][c] - x[v][c]);
  return x;
}

// the tetrahedra of `mesh` whose rest centroid has x and y in [lo, hi]
std::vector<std::size_t> tets_over(const CAR::Protective_mesh& mesh, double lo, double hi) {
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    CAR::Vec3 c{0, 0, 0};
    for (std::size_t v : mesh.tets[t])
      for (int a = 0; a < 3; ++a) c[a] += mesh.points[v][a] / 4;
    if (c[0] >= lo && c[0] <= hi && c[1] >= lo && c[1] <= hi) out.push_back(t);
  }
  return out;
}

}  // namespace

// The column kept at its rest size (det J 1, the mean 25), as a stiff part
// is in a stretched protective mesh: the fold is put right by moving a few
// vertices, not the column. A floor of a tenth of the mean det J, as the
// repair had, is above the column's det J: lifting it moves many more.
TEST_F(Cube_mesh, AFoldInAGrownBoxIsPutRightWithoutLiftingItsStiffPart) {
  const auto pushed = interior_vertex_and_neighbour({0.5, 0.5, 0.5});
  std::vector<CAR::Vec3> x = fold_in_a_grown_box(*mesh, 1, pushed);
  ASSERT_GT(inverted(x), 0u);
  const std::vector<CAR::Vec3> damaged = x;

  const CAR::Fold_repair_result r = CAR::repair_folds(*mesh, x);
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(inverted(x), 0u);
  EXPECT_LE(r.moved_vertices, 30u);  // 13 when written, 112 with the mean's floor

  std::vector<CAR::Vec3> lifted = damaged;
  CAR::Fold_repair_options mean_floor;
  mean_floor.det_floor = 0.1 * 25;  // the box's smallest scale is 1
  const CAR::Fold_repair_result high = CAR::repair_folds(*mesh, lifted, mean_floor);
  std::cout << "moved " << r.moved_vertices << " vertices; with a tenth of the mean det J as "
            << "the floor " << high.moved_vertices << "\n";
  EXPECT_TRUE(high.repaired);
  EXPECT_GT(high.moved_vertices, 4 * r.moved_vertices);
}

// A column scaled down to 0.25 in x and y (det J 0.0625), below the box's
// floor (0.1), as a region scaled down on request is: told the column as a
// part whose det J is the column's, the repair lifts its tetrahedra towards
// a tenth of that and moves fewer vertices.
TEST_F(Cube_mesh, AFoldInARegionScaledDownMovesFewerVerticesWhenToldItsScale) {
  const auto pushed = interior_vertex_and_neighbour({0.5, 0.5, 0.5});
  const std::vector<CAR::Vec3> damaged = fold_in_a_grown_box(*mesh, 0.25, pushed);
  ASSERT_GT(inverted(damaged), 0u);
  std::vector<CAR::Vec3> told = damaged, untold = damaged;
  CAR::Fold_repair_options region;
  region.parts.push_back({tets_over(*mesh, 0.35, 0.65), std::cbrt(0.25 * 0.25)});
  const CAR::Fold_repair_result r = CAR::repair_folds(*mesh, told, region);
  const CAR::Fold_repair_result box = CAR::repair_folds(*mesh, untold);
  std::cout << "moved " << r.moved_vertices << " vertices; with the box's floor "
            << box.moved_vertices << "\n";
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(inverted(told), 0u);
  EXPECT_LT(r.moved_vertices, box.moved_vertices);
}

// A part's floor is its own tetrahedra's: a part told a scale of 0.1 in a
// corner of the grown box leaves the repair of a fold in the middle as it
// was.
TEST_F(Cube_mesh, APartScaledDownLowersOnlyItsOwnFloor) {
  const auto pushed = interior_vertex_and_neighbour({0.5, 0.5, 0.5});
  std::vector<CAR::Vec3> with_part = fold_in_a_grown_box(*mesh, 1, pushed), without = with_part;
  CAR::Fold_repair_options corner;
  corner.parts.push_back({tets_over(*mesh, 0, 0.15), 0.1});
  ASSERT_FALSE(corner.parts[0].tets.empty());
  const CAR::Fold_repair_result r = CAR::repair_folds(*mesh, with_part, corner);
  const CAR::Fold_repair_result expected = CAR::repair_folds(*mesh, without);
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(r.moved_vertices, expected.moved_vertices);
  EXPECT_EQ(with_part, without);
}

// The box is measured on its face vertices: an interior vertex pushed far
// out of the box (a fold) does not widen it, so the floor stays 0.1 (y is
// the cube's smallest scale, 1), as when every tetrahedron is in a part at
// scale 1.
TEST_F(Cube_mesh, AVertexPushedOutOfTheBoxDoesNotRaiseTheFloor) {
  std::vector<CAR::Vec3> x = scaled();
  const auto [v, w] = interior_vertex_and_neighbour({0.5, 0.5, 0.5});
  x[v][1] = 3;
  ASSERT_GT(inverted(x), 0u);
  std::vector<CAR::Vec3> given = x;
  CAR::Fold_repair_options one;
  one.parts.push_back({tets_over(*mesh, -1, 2), 1});
  const CAR::Fold_repair_result r = CAR::repair_folds(*mesh, x);
  const CAR::Fold_repair_result expected = CAR::repair_folds(*mesh, given, one);
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(r.moved_vertices, expected.moved_vertices);
  EXPECT_EQ(x, given);
}

TEST_F(Cube_mesh, ABoxFaceVertexSlidesInItsFaceOnly) {
  std::vector<CAR::Vec3> x = scaled();
  // a vertex on the face x = 0 (on no other face), slid along y past its
  // neighbours on that face
  std::size_t v = mesh->points.size();
  for (std::size_t u = 0; u < mesh->points.size() && v == mesh->points.size(); ++u)
    if (mesh->box_faces[u] == 1 && std::abs(mesh->points[u][1] - 0.5) < 0.2 &&
        std::abs(mesh->points[u][2] - 0.5) < 0.2)
      v = u;
  ASSERT_LT(v, mesh->points.size());
  x[v][1] += 0.3;
  ASSERT_GT(inverted(x), 0u);
  const std::vector<CAR::Vec3> damaged = x;

  const CAR::Fold_repair_result r = CAR::repair_folds(*mesh, x);
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(inverted(x), 0u);
  // every vertex keeps the coordinates its box faces fix
  for (std::size_t u = 0; u < x.size(); ++u)
    for (int c = 0; c < 3; ++c)
      if (mesh->on_min_face(u, c) || mesh->on_max_face(u, c))
        EXPECT_EQ(x[u][c], damaged[u][c]) << "vertex " << u << " axis " << c;
}

TEST_F(Cube_mesh, AFoldTooLargeToRepairIsLeftAsItWas) {
  // the whole mesh mirrored: every tetrahedron inverted, and no move can
  // right the ones whose vertices the box faces fix
  std::vector<CAR::Vec3> x = scaled();
  for (CAR::Vec3& p : x) p[0] = 1.5 - p[0];
  const std::vector<CAR::Vec3> before = x;
  const CAR::Fold_repair_result r = CAR::repair_folds(*mesh, x);
  EXPECT_FALSE(r.repaired);
  EXPECT_EQ(r.inverted_before, mesh->tets.size());
  EXPECT_EQ(r.moved_vertices, 0u);
  EXPECT_EQ(x, before);
  // and a fold larger than the repair may touch is left without a try
  std::vector<CAR::Vec3> y = scaled();
  const auto [v, w] = interior_vertex_and_neighbour({0.5, 0.5, 0.5});
  for (int c = 0; c < 3; ++c) y[v][c] += 1.6 * (y[w][c] - y[v][c]);
  const std::vector<CAR::Vec3> damaged = y;
  CAR::Fold_repair_options tight;
  tight.max_vertices = 3;  // fewer than one tetrahedron's
  const CAR::Fold_repair_result none = CAR::repair_folds(*mesh, y, tight);
  EXPECT_FALSE(none.repaired);
  EXPECT_GT(none.inverted_before, 0u);
  EXPECT_EQ(y, damaged);
}

TEST_F(Cube_mesh, AFoldFreeDeformationIsNotTouched) {
  std::vector<CAR::Vec3> x = scaled();
  const std::vector<CAR::Vec3> before = x;
  const CAR::Fold_repair_result r = CAR::repair_folds(*mesh, x);
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(r.inverted_before, 0u);
  EXPECT_EQ(r.moved_vertices, 0u);
  EXPECT_EQ(x, before);
  std::vector<CAR::Vec3> too_few(3);
  EXPECT_THROW(CAR::repair_folds(*mesh, too_few), std::invalid_argument);
}

// A repairer made once serves every deformation of its mesh as a fresh
// repair_folds() does, to the bit, also where the set must grow beyond the
// inverted tetrahedra's vertices, and reports the smallest det J it leaves
// (of the input where it gives up; NaN where a position is not a number).
TEST_F(Cube_mesh, OneRepairerRepairsManyDeformationsAsFreshRepairsDo) {
  const CAR::Fold_repairer repairer(*mesh);
  const auto smallest_det = [](const std::vector<CAR::Vec3>& x) {
    const auto dets = CAR::deformation_determinants(*mesh, x);
    return *std::min_element(dets.begin(), dets.end());
  };
  const auto [v, w] = interior_vertex_and_neighbour({0.5, 0.5, 0.5});
  const auto [u, z] = interior_vertex_and_neighbour({0.3, 0.6, 0.4});
  bool grew = false;
  // a floor above the scaled cube's det J (1.8), which the inverted
  // tetrahedra's own vertices cannot lift their neighbours to: the set grows
  CAR::Fold_repair_options high_floor;
  high_floor.det_floor = 3;
  for (const auto& [push, options] : {std::pair{1.3, CAR::Fold_repair_options{}},
                                      {1.6, CAR::Fold_repair_options{}},
                                      {2.0, CAR::Fold_repair_options{}}, {1.6, high_floor}}) {
    std::vector<CAR::Vec3> x = scaled();
    for (int c = 0; c < 3; ++c) {
      x[v][c] += push * (x[w][c] - x[v][c]);
      x[u][c] += push * (x[z][c] - x[u][c]);
    }
    ASSERT_GT(inverted(x), 0u);
    // the vertices of the inverted tetrahedra: the set a repair starts from
    std::set<std::size_t> start;
    const auto dets = CAR::deformation_determinants(*mesh, x);
    for (std::size_t t = 0; t < mesh->tets.size(); ++t)
      if (!(dets[t] > 0)) start.insert(mesh->tets[t].begin(), mesh->tets[t].end());
    const std::vector<CAR::Vec3> damaged = x;
    std::vector<CAR::Vec3> fresh = x;
    const CAR::Fold_repair_result expected = CAR::repair_folds(*mesh, fresh, options);
    const CAR::Fold_repair_result r = repairer.repair(x, options);
    EXPECT_EQ(x, fresh) << "push " << push;
    EXPECT_EQ(r.repaired, expected.repaired);
    EXPECT_EQ(r.inverted_before, expected.inverted_before);
    EXPECT_EQ(r.moved_vertices, expected.moved_vertices);
    EXPECT_TRUE(r.repaired) << "push " << push;
    EXPECT_EQ(r.min_det_J, smallest_det(x));
    EXPECT_GT(r.min_det_J, 0);
    for (std::size_t k = 0; k < x.size(); ++k) grew |= x[k] != damaged[k] && !start.count(k);
  }
  EXPECT_TRUE(grew) << "no push made the set grow: the rings are not exercised";
  std::vector<CAR::Vec3> mirrored = scaled();  // beyond repair, as above
  for (CAR::Vec3& p : mirrored) p[0] = 1.5 - p[0];
  const CAR::Fold_repair_result r = repairer.repair(mirrored);
  EXPECT_FALSE(r.repaired);
  EXPECT_EQ(r.min_det_J, smallest_det(mirrored));
  std::vector<CAR::Vec3> untouched = scaled();
  EXPECT_EQ(repairer.repair(untouched).min_det_J, smallest_det(untouched));
  std::vector<CAR::Vec3> not_a_number = scaled();
  not_a_number[v][0] = std::nan("");
  const std::vector<CAR::Vec3> kept = not_a_number;
  const CAR::Fold_repair_result given_up = repairer.repair(not_a_number);
  EXPECT_FALSE(given_up.repaired);
  EXPECT_TRUE(std::isnan(given_up.min_det_J));
  EXPECT_EQ(given_up.moved_vertices, 0u);
  EXPECT_TRUE(std::equal(not_a_number.begin(), not_a_number.end(), kept.begin(),
                         [](const CAR::Vec3& a, const CAR::Vec3& b) {
                           return std::memcmp(&a, &b, sizeof a) == 0;
                         }));
  std::vector<CAR::Vec3> infinite = scaled();
  infinite[v][1] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(repairer.repair(infinite).repaired);
  EXPECT_EQ(infinite[v][1], std::numeric_limits<double>::infinity());
}

// Options and meshes the repair cannot use are refused, not half used.
TEST_F(Cube_mesh, ARepairRefusesAFloorOrPartItCannotUseAndAMeshWithoutFaceMarks) {
  std::vector<CAR::Vec3> x = scaled();
  for (const auto& [floor, part] :
       {std::pair{0.0, 1.0}, {-0.1, 1.0}, {std::nan(""), 1.0}, {0.1, 0.0}, {0.1, std::nan("")}}) {
    CAR::Fold_repair_options o;
    o.det_floor = floor;
    o.parts.push_back({{0}, part});
    EXPECT_THROW(CAR::repair_folds(*mesh, x, o), std::invalid_argument) << floor << " " << part;
  }
  CAR::Fold_repair_options elsewhere;
  elsewhere.parts.push_back({{mesh->tets.size()}, 0.5});
  EXPECT_THROW(CAR::repair_folds(*mesh, x, elsewhere), std::invalid_argument);
  CAR::Protective_mesh unmarked = *mesh;
  unmarked.box_faces.clear();
  EXPECT_THROW(CAR::Fold_repairer{unmarked}, std::invalid_argument);
}

// In the resizer: where a repair acts, the result is fold-free, a fresh
// resizer's to the bit (from the second repaired target on, this one repairs
// with the repairer an earlier target made), and the same solves without it
// fail or end elsewhere; where none acts, the
// result is the same to the bit. (The repairs are told through the log: a
// repaired correction step may be followed by solves that need none.)
TEST(Fold_repair_in_resizing, ARepairReplacesAFailureAndChangesNothingElse) {
  Stiff_barbell barbell;
  std::size_t repairs = 0;
  CAR::Resizing_options& options = barbell.options;
  options.retries = 0;
  options.log = [&](const std::string& message) {
    repairs += message.rfind("fold repair", 0) == 0;
  };
  CAR::Model_resizer resizer = barbell.resizer();
  CAR::Resizing_options without = options;
  without.repair_folds = false;
  std::size_t repaired_targets = 0;
  for (const CAR::Vec3& scale : {CAR::Vec3{1.5, 1, 1.8}, CAR::Vec3{2, 1, 1.5}, CAR::Vec3{1, 1, 2.5},
                                 CAR::Vec3{2.5, 1.2, 1}}) {
    ASSERT_EQ(resizer.set_options(options), CAR::Update_cost::re_solve);
    repairs = 0;
    const CAR::Resizing_result r = resizer.resize(scale);
    EXPECT_EQ(r.mesh.inverted_tets, 0u);
    EXPECT_GT(r.mesh.min_det_J, 0);
    ASSERT_EQ(resizer.set_options(without), CAR::Update_cost::re_solve);
    if (repairs == 0) {
      EXPECT_EQ(resizer.resize(scale).points, r.points);
      continue;
    }
    ++repaired_targets;
    EXPECT_EQ(barbell.resizer().resize(scale).points, r.points) << "not a fresh resizer's";
    try {
      EXPECT_NE(resizer.resize(scale).points, r.points);
    } catch (const CAR::Resizing_failure&) {  // the fold, unrepaired
    }
  }
  std::cout << repaired_targets << " of 4 targets repaired\n";
  EXPECT_GT(repaired_targets, 0u);  // 3 of 4 when written
}

// A retry's system is factorised by the first target that needs it and kept:
// the next targets reuse it, giving what a fresh resizer gives bit for bit,
// until a setter sends it away.
TEST(Retry_solvers, AreFactorisedOnceAndGiveWhatAFreshResizerGives) {
  Stiff_barbell barbell;
  CAR::Resizing_options& options = barbell.options;
  options.repair_folds = false;  // so that the folds go to the retries
  int factorised = 0;
  options.log = [&](const std::string& message) {
    factorised += message.rfind("retry ", 0) == 0 &&
                  message.find(": factorisation") != std::string::npos;
  };
  CAR::Model_resizer resizer = barbell.resizer();
  const CAR::Vec3 first{2, 1, 1.5}, second{1, 1, 2.5};  // both retry once
  const CAR::Resizing_result a = resizer.resize(first);
  ASSERT_GT(a.retries_used, 0);
  EXPECT_EQ(factorised, a.retries_used);
  factorised = 0;
  const CAR::Resizing_result b = resizer.resize(second);
  EXPECT_EQ(factorised, std::max(0, b.retries_used - a.retries_used));
  factorised = 0;
  EXPECT_EQ(resizer.resize(first).points, a.points);
  EXPECT_EQ(factorised, 0);

  EXPECT_EQ(barbell.resizer().resize(second).points, b.points);  // a fresh resizer

  ASSERT_EQ(resizer.set_options(options), CAR::Update_cost::re_solve);
  factorised = 0;
  EXPECT_EQ(resizer.resize(first).points, a.points);
  EXPECT_EQ(factorised, a.retries_used);
}
