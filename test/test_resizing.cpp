// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The resizing against known answers: synthetic scenes whose important parts
// are known, the literal paper energy, uniform targets, re-solves, and real
// models from Debian's CGAL sample data.
#include <CGAL/Content_aware_resizing_3/internal/bytes.h>
#include <CGAL/Content_aware_resizing_3/internal/space_beside_detection.h>
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/resize.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>

#include "cgal_sample_data.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

struct Measured {
  double important_mean, naive_important_mean;
  std::size_t flipped;
  CAR::Vec3 extent_error;
};

Measured measure(const std::vector<CAR::Vec3>& before, const std::vector<CAR::Vec3>& after,
                 const std::vector<std::array<std::size_t, 3>>& triangles,
                 const std::vector<double>& importance, const CAR::Vec3& scale) {
  std::vector<bool> important(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    important[t] = importance[triangles[t][0]] > 0.5 && importance[triangles[t][1]] > 0.5 &&
                   importance[triangles[t][2]] > 0.5;
  const auto naive = CAR::naive_scaling(before, scale);
  Measured m;
  m.important_mean =
      CAR::summarize_anisotropy(before, triangles, CAR::face_anisotropy(before, after, triangles),
                                important)
          .mean;
  m.naive_important_mean =
      CAR::summarize_anisotropy(before, triangles, CAR::face_anisotropy(before, naive, triangles),
                                important)
          .mean;
  m.flipped = CAR::flipped_faces(naive, after, triangles);
  m.extent_error = CAR::extent_error(after, CAR::bounding_box(before).scaled(scale));
  return m;
}

// The barbell with both spheres marked and a coarse protective mesh, for
// the tests that build several resizers of it.
struct Coarse_barbell {
  CAR::Scene scene = CAR::make_barbell();
  std::vector<std::array<std::size_t, 3>> triangles =
      CAR::triangulate_polygons(scene.soup).triangles;
  std::vector<double> importance;
  CAR::Resizing_options options;
  Coarse_barbell() : importance(scene.soup.points.size(), 0.0) {
    for (std::size_t v : scene.important_vertices()) importance[v] = 1;
    options.protective_mesh.target_tets = 3000;
  }
};

// The barbell with both spheres marked, prepared once (mesh + factorisation).
class Barbell : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene = new CAR::Scene(CAR::make_barbell());
    importance = new std::vector<double>(scene->soup.points.size(), 0.0);
    for (std::size_t v : scene->important_vertices()) (*importance)[v] = 1;
    triangles = new std::vector<std::array<std::size_t, 3>>(
        CAR::triangulate_polygons(scene->soup).triangles);
    resizer = new CAR::Model_resizer(scene->soup.points, *triangles, *importance);
  }
  static void TearDownTestSuite() {
    delete resizer;
    delete triangles;
    delete importance;
    delete scene;
  }
  Measured resize_and_measure(const CAR::Vec3& scale) const {
    const CAR::Resizing_result r = resizer->resize(scale);
    EXPECT_EQ(r.mesh.inverted_tets, 0u);
    EXPECT_GT(r.mesh.min_det_J, 0);
    return measure(scene->soup.points, r.points, *triangles, *importance, scale);
  }
  // the mirror about x = 0, paired at the left half's points
  static CAR::Symmetry_constraint mirror() {
    const CAR::Protective_mesh& mesh = resizer->protective_mesh();
    CAR::Symmetry_constraint mirror;
    std::vector<CAR::Vec3> ends;
    for (const CAR::Vec3& p : scene->soup.points)
      if (p[0] < -0.5) {
        ends.push_back(p);
        ends.push_back({-p[0], p[1], p[2]});
      }
    const CAR::Embedding e = CAR::embed_points(mesh, CAR::tet_neighbors(mesh.tets), ends);
    for (std::size_t i = 0; i < ends.size(); i += 2)
      mirror.pairs.push_back({CAR::Embedded_point{mesh.tets[e.tet[i]], e.weights[i]},
                              CAR::Embedded_point{mesh.tets[e.tet[i + 1]], e.weights[i + 1]}});
    return mirror;
  }
  static double largest_difference(const CAR::Solve_result& a, const CAR::Solve_result& b) {
    double difference = 0;
    for (std::size_t v = 0; v < a.positions.size(); ++v)
      for (int c = 0; c < 3; ++c)
        difference = std::max(difference, std::abs(a.positions[v][c] - b.positions[v][c]));
    return difference;
  }
  static CAR::Scene* scene;
  static std::vector<double>* importance;
  static std::vector<std::array<std::size_t, 3>>* triangles;
  static CAR::Model_resizer* resizer;
};
CAR::Scene* Barbell::scene = nullptr;
std::vector<double>* Barbell::importance = nullptr;
std::vector<std::array<std::size_t, 3>>* Barbell::triangles = nullptr;
CAR::Model_resizer* Barbell::resizer = nullptr;

}  // namespace

TEST_F(Barbell, StretchAlongTheBarKeepsTheSpheresRound) {
  const Measured m = resize_and_measure({1.5, 1, 1});
  RecordProperty("sphere_anisotropy", std::to_string(m.important_mean));
  RecordProperty("naive_sphere_anisotropy", std::to_string(m.naive_important_mean));
  EXPECT_LE(m.important_mean, m.naive_important_mean / 30);
  EXPECT_EQ(m.flipped, 0u);
  for (int a = 0; a < 3; ++a) EXPECT_LE(m.extent_error[a], 0.01) << "axis " << a;
}

TEST_F(Barbell, StretchAcrossAndCombinedStretchAreFiveTimesBetterThanNaive) {
  for (const CAR::Vec3 scale : {CAR::Vec3{1, 1.4, 1}, CAR::Vec3{2, 1.2, 1}}) {
    const Measured m = resize_and_measure(scale);
    EXPECT_LE(m.important_mean, m.naive_important_mean / 5) << scale[0] << " " << scale[1];
    EXPECT_EQ(m.flipped, 0u);
    for (int a = 0; a < 3; ++a) EXPECT_LE(m.extent_error[a], 0.01) << "axis " << a;
  }
}

TEST_F(Barbell, ShrinkingWorksToo) {
  const Measured m = resize_and_measure({0.7, 1, 1});
  EXPECT_LE(m.important_mean, m.naive_important_mean / 5);
  EXPECT_EQ(m.flipped, 0u);
  for (int a = 0; a < 3; ++a) EXPECT_LE(m.extent_error[a], 0.01) << "axis " << a;
}

TEST_F(Barbell, AUniformTargetIsAUniformScaling) {
  const CAR::Resizing_result r = resizer->resize({1.3, 1.3, 1.3});
  const auto naive = CAR::naive_scaling(scene->soup.points, {1.3, 1.3, 1.3});
  const double d = resizer->model_box().diagonal();
  for (std::size_t i = 0; i < naive.size(); ++i)
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(r.points[i][a], naive[i][a], 1e-9 * d);
}

TEST_F(Barbell, AReSolveEqualsAFreshSolveOnTheSameMesh) {
  const CAR::Vec3 target{1.5, 1, 1};
  const CAR::Resizing_result first = resizer->resize(target);
  resizer->resize({1, 1.4, 1});  // something else in between
  const CAR::Resizing_result again = resizer->resize(target);
  ASSERT_EQ(first.points.size(), again.points.size());
  for (std::size_t i = 0; i < first.points.size(); ++i) ASSERT_EQ(first.points[i], again.points[i]);

  // a solver built from scratch on the same protective mesh
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  CAR::Resizing_solver fresh(mesh, resizer->mesh_importance(), CAR::Resizing_options().contrast, {},
                             CAR::Solver_options());
  CAR::Resizing_solver reused(mesh, resizer->mesh_importance(), CAR::Resizing_options().contrast,
                              {}, CAR::Solver_options());
  reused.solve({2, 1.2, 1}, {});
  const auto a = fresh.solve(target, {}), b = reused.solve(target, {});
  for (std::size_t v = 0; v < mesh.points.size(); ++v) ASSERT_EQ(a.positions[v], b.positions[v]);
}

TEST_F(Barbell, BoxFaceVerticesStayOnTheTargetFacesAndSlide) {
  const CAR::Vec3 scale{1.5, 1, 1};
  const CAR::Resizing_result r = resizer->resize(scale);
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  const CAR::Axis_box target = mesh.box.scaled(r.box_scale);
  double slide = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    for (int a = 0; a < 3; ++a) {
      if (mesh.on_min_face(v, a)) EXPECT_EQ(r.mesh.positions[v][a], target.min[a]);
      if (mesh.on_max_face(v, a)) EXPECT_EQ(r.mesh.positions[v][a], target.max[a]);
      if (mesh.on_min_face(v, 1) && a == 0) {
        const double naive =
            mesh.box.center(0) + r.box_scale[0] * (mesh.points[v][0] - mesh.box.center(0));
        slide = std::max(slide, std::abs(r.mesh.positions[v][0] - naive));
      }
    }
  EXPECT_GT(slide, 1e-3 * mesh.box.diagonal());  // the faces are not fixed tangentially
}

TEST_F(Barbell, ThePaperEnergyIsExactlyTheNaiveScaling) {
  // F_M and F_R vanish for every affine map: the literal energy cannot protect anything
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  CAR::Solver_options paper;
  paper.energy = CAR::Energy::paper;
  const CAR::Resizing_solver solver(mesh, resizer->mesh_importance(), 1000, {}, paper);
  const CAR::Vec3 scale{1.5, 1, 1.2};
  const auto r = solver.solve(scale, {});
  double worst = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    for (int a = 0; a < 3; ++a) {
      const double naive = mesh.box.center(a) + scale[a] * (mesh.points[v][a] - mesh.box.center(a));
      worst = std::max(worst, std::abs(r.positions[v][a] - naive));
    }
  RecordProperty("paper_vs_naive", std::to_string(worst / mesh.box.diagonal()));
  EXPECT_LE(worst, 1e-8 * mesh.box.diagonal());
}

// Every solve measures its folds on the rest volumes it keeps: as
// deformation_determinants() gives them, the smallest as std::min_element
// picks it, and the inverted ones counted, on a solve that folds (an
// extreme contrast and squeeze), one that does not, and a rescale.
TEST_F(Barbell, ASolveMeasuresItsFoldsAsTheDeterminantsGiveThem) {
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  const CAR::Resizing_solver solver(mesh, resizer->mesh_importance(), 1e6, {}, {});
  const CAR::Solve_result folded = solver.solve({0.3, 3, 1}, {});
  const CAR::Solve_result plain = solver.solve({1.5, 1, 1}, {});
  const CAR::Solve_result rescaled = solver.rescaled(plain, {1.2, 1.3, 1});
  EXPECT_GT(folded.inverted_tets, 0u);
  for (const CAR::Solve_result* r : {&folded, &plain, &rescaled}) {
    const std::vector<double> dets = CAR::deformation_determinants(mesh, r->positions);
    EXPECT_EQ(r->min_det_J, *std::min_element(dets.begin(), dets.end()));
    EXPECT_EQ(r->inverted_tets, std::size_t(std::count_if(dets.begin(), dets.end(),
                                                          [](double d) { return !(d > 0); })));
  }
  EXPECT_EQ(plain.inverted_tets, 0u);
}

TEST_F(Barbell, RotationAwareLocalGlobalIterationsProtectAsWell) {
  CAR::Solver_options options;
  options.rotations = true;
  options.iterations = 3;
  options.steps = 2;
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  const CAR::Resizing_solver solver(mesh, resizer->mesh_importance(), 1000, {}, options);
  const CAR::Vec3 scale{1.5, 1, 1};
  const auto r = solver.solve(scale, {});
  EXPECT_EQ(r.inverted_tets, 0u);
  const Measured m =
      measure(scene->soup.points, resizer->embedding().interpolate(mesh, r.positions), *triangles,
              *importance, scale);
  EXPECT_LE(m.important_mean, m.naive_important_mean / 30);
  EXPECT_EQ(m.flipped, 0u);
}

// 3 iterations x 2 steps: the first global step is precomputed, the other
// five solve with PCG warm-started from the previous iterate; a reflection
// in the symmetry term adds an affine unknown, which starts from 0.
TEST_F(Barbell, TheLinearSolversAgreeAndTheWarmStartSavesIterations) {
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  auto solve = [&](CAR::Linear_solver linear_solver, bool warm_start) {
    CAR::Solver_options options;
    options.iterations = 3;
    options.steps = 2;
    options.linear_solver = linear_solver;
    options.pcg_warm_start = warm_start;
    const CAR::Resizing_solver solver(mesh, resizer->mesh_importance(), 1000, {}, options,
                                      {mirror()});
    EXPECT_STREQ(solver.factorization_name(), CAR::linear_solver_name(linear_solver));
    EXPECT_EQ(solver.precompute_iterations() > 0, linear_solver == CAR::Linear_solver::pcg);
    return solver.solve({1.5, 1.2, 1}, {});
  };
  const CAR::Solve_result ldlt = solve(CAR::Linear_solver::simplicial_ldlt, true);
  const CAR::Solve_result warm = solve(CAR::Linear_solver::pcg, true);
  const CAR::Solve_result cold = solve(CAR::Linear_solver::pcg, false);
  std::vector<CAR::Solve_result> others{warm, cold};
  if (CAR::default_linear_solver() == CAR::Linear_solver::cholmod)
    others.push_back(solve(CAR::Linear_solver::cholmod, true));
  EXPECT_EQ(ldlt.linear_iterations, 0u);
  RecordProperty("pcg_iterations_warm", std::to_string(warm.linear_iterations));
  RecordProperty("pcg_iterations_cold", std::to_string(cold.linear_iterations));
  EXPECT_LT(warm.linear_iterations, cold.linear_iterations);
  // Measured: PCG (relative residual 1e-10) 7e-11 of the diagonal from
  // SimplicialLDLT, CHOLMOD 2e-11; PCG at 1e-6, which DESIGN.md found
  // visibly wrong, 2e-5 warm and 3e-7 cold. So 1e-6 leaves a wide margin
  // for rounding and conditioning, and still fails the loose warm solve.
  const double d = mesh.box.diagonal();
  for (const CAR::Solve_result& r : others) {
    EXPECT_LT(largest_difference(r, ldlt), 1e-6 * d);
    EXPECT_EQ(r.inverted_tets, 0u);
  }
}

// The three coordinate systems solved at once give what they give one
// after the other, bit for bit: each writes its own coordinate only.
TEST_F(Barbell, TheAxesSolvedAtOnceGiveTheSequentialResultExactly) {
  std::vector<CAR::Linear_solver> back_ends{CAR::Linear_solver::simplicial_ldlt,
                                            CAR::Linear_solver::pcg};
  if (CAR::default_linear_solver() == CAR::Linear_solver::cholmod)
    back_ends.push_back(CAR::Linear_solver::cholmod);
  // true on a threaded OpenBLAS, the one scripts/install-deps.sh installs
  const bool cholmod_at_once = CAR::use_one_blas_thread();
  for (const CAR::Linear_solver back_end : back_ends) {
    auto solve = [&](bool at_once) {
      CAR::Solver_options options;
      options.iterations = 2;
      options.steps = 2;
      options.linear_solver = back_end;
      options.concurrent_axes = at_once;
      const CAR::Resizing_solver solver(resizer->protective_mesh(), resizer->mesh_importance(),
                                        1000, {}, options, {mirror()});
      const bool expected =
          at_once && (back_end != CAR::Linear_solver::cholmod || cholmod_at_once);
      EXPECT_EQ(solver.solves_axes_at_once(), expected) << CAR::linear_solver_name(back_end);
      const CAR::Solve_result first = solver.solve({1.5, 1.2, 1}, {}, true);
      CAR::Solve_result iterated = solver.solve({1.5, 1.2, 1}, {});
      iterated.positions.insert(iterated.positions.end(), first.positions.begin(),
                                first.positions.end());
      return iterated;
    };
    const CAR::Solve_result at_once = solve(true), one_by_one = solve(false);
    EXPECT_EQ(at_once.positions, one_by_one.positions) << CAR::linear_solver_name(back_end);
    EXPECT_EQ(at_once.linear_iterations, one_by_one.linear_iterations);
  }
}

// A solver given another's factorisations gives its result bit for bit;
// bytes made for another matrix, or damaged, are ignored (it factorises).
TEST_F(Barbell, KeptFactorisationsGiveTheFreshResultAndOnlyForTheirMatrix) {
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  auto solver = [&](double contrast, const std::string& kept, CAR::Linear_solver back_end) {
    CAR::Solver_options options;
    options.iterations = 2;
    options.linear_solver = back_end;
    return CAR::Resizing_solver(mesh, resizer->mesh_importance(), contrast, {}, options,
                                {mirror()}, kept);
  };
  const CAR::Vec3 target{1.5, 1.2, 1};
  EXPECT_TRUE(solver(1000, "", CAR::Linear_solver::simplicial_ldlt).factorisations().empty());
  EXPECT_TRUE(solver(1000, "", CAR::Linear_solver::pcg).factorisations().empty());
  if (CAR::default_linear_solver() != CAR::Linear_solver::cholmod) GTEST_SKIP() << "no CHOLMOD";
  const auto cholmod = CAR::Linear_solver::cholmod;
  const CAR::Resizing_solver fresh = solver(1000, "", cholmod);
  const std::string kept = fresh.factorisations();
  ASSERT_FALSE(kept.empty());
  const CAR::Resizing_solver adopted = solver(1000, kept, cholmod);
  EXPECT_EQ(fresh.factorisations_taken(), 0);
  EXPECT_EQ(adopted.factorisations_taken(), 3);
  EXPECT_EQ(adopted.solve(target).positions, fresh.solve(target).positions);
  EXPECT_EQ(adopted.factorisations(), kept);
  // another contrast: another matrix, whose own factorisation is used
  const CAR::Resizing_solver other = solver(100, kept, cholmod);
  EXPECT_EQ(other.factorisations_taken(), 0);
  EXPECT_EQ(other.solve(target).positions, solver(100, "", cholmod).solve(target).positions);
  auto taken = [&](const std::string& bytes) {
    const CAR::Resizing_solver s = solver(1000, bytes, cholmod);
    EXPECT_EQ(s.solve(target).positions, fresh.solve(target).positions);
    return s.factorisations_taken();
  };
  std::string damaged = kept;
  damaged[damaged.size() / 2] ^= 1;  // inside a factor's values: the bytes' hash fails
  EXPECT_EQ(taken(damaged), 0);
  EXPECT_EQ(taken(kept.substr(0, kept.size() / 3)), 0);
  // The first axis's factor with a wrong field and the hash made again:
  // CHOLMOD's and the solver's own checks refuse it, the others are taken.
  // Layout: the magic as a text, then per axis its matrix hash and its
  // factor as a text: 6 sizes (n, nsuper, ssize, xsize, maxcsize,
  // maxesize), the ordering, then counted arrays (Perm, ColCount, super,
  // pi, px, the row indices s, the values x).
  const std::size_t factor = 8 + std::string("Content_aware_resizing_3 factorisations 1").size() + 16;
  auto field = [&](std::size_t at) {
    std::uint64_t value = 0;
    std::memcpy(&value, kept.data() + factor + at, sizeof value);
    return value;
  };
  auto patched = [&](std::size_t at, const auto& value) {
    std::string bytes = kept;
    std::memcpy(bytes.data() + factor + at, &value, sizeof value);
    CAR::internal::Hash64 hash;
    hash.add(bytes.data(), bytes.size() - 8);
    const std::uint64_t checksum = hash.value();
    std::memcpy(bytes.data() + bytes.size() - 8, &checksum, 8);
    return bytes;
  };
  const std::uint64_t n = field(0), nsuper = field(8), maxesize = field(40);
  ASSERT_GT(maxesize, 0u);
  EXPECT_EQ(taken(patched(40, maxesize)), 3);          // the same bytes, hashed again
  EXPECT_EQ(taken(patched(40, std::uint64_t(0))), 2);  // no workspace for the rows below
  const std::size_t first_row = 48 + 4 + 5 * 8 + 4 * (2 * n + 3 * (nsuper + 1)) + 8;
  EXPECT_EQ(taken(patched(first_row, std::int32_t(n))), 2);  // a row past the last
}

// The factorisations' vertex order depends on the pattern of the systems:
// made the same each time (METIS is called one ordering at a time, even
// from solvers built at once), and a solver given it gives the result of
// one that made it; one made for another pattern is not taken. Any other
// order of the vertices changes the rounding only; PCG ignores it.
TEST_F(Barbell, TheVertexOrderIsThePatternsAndAnyOrderGivesTheSameSolve) {
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  auto solver = [&](CAR::Vertex_order order, double contrast = 1000,
                    const std::string& kept = "",
                    CAR::Linear_solver back_end = CAR::default_linear_solver()) {
    CAR::Solver_options options;
    options.iterations = 2;
    options.linear_solver = back_end;
    return CAR::Resizing_solver(mesh, resizer->mesh_importance(), contrast, {}, options,
                                {mirror()}, kept, std::move(order));
  };
  const CAR::Vec3 target{1.5, 1.2, 1};
  const std::size_t n = mesh.points.size();
  std::vector<std::int32_t> reversed(n);
  for (std::size_t v = 0; v < n; ++v) reversed[v] = std::int32_t(n - 1 - v);
  std::vector<std::vector<std::int32_t>> bad(4, reversed);
  bad[0][0] = bad[0][1];        // a vertex twice
  bad[1][0] = std::int32_t(n);  // past the last
  bad[2][0] = -1;               // before the first
  bad[3].pop_back();            // one short
  for (auto& order : bad) EXPECT_THROW(solver({order, 0}), std::invalid_argument);
  const auto pcg = CAR::Linear_solver::pcg;  // as the other back ends that order on their own
  const CAR::Resizing_solver ignoring = solver({reversed, 0}, 1000, "", pcg);
  EXPECT_TRUE(ignoring.vertex_order().vertices.empty());
  EXPECT_EQ(ignoring.solve(target).positions, solver({}, 1000, "", pcg).solve(target).positions);
  if (CAR::default_linear_solver() != CAR::Linear_solver::cholmod) GTEST_SKIP() << "no CHOLMOD";

  const CAR::Resizing_solver fresh = solver({});
  const CAR::Vertex_order made = fresh.vertex_order();
  const std::vector<std::int32_t>& order = made.vertices;
  ASSERT_EQ(order.size(), n) << "no order: CHOLMOD without METIS?";
  std::vector<std::int32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t v = 0; v < n; ++v) ASSERT_EQ(sorted[v], std::int32_t(v));
  EXPECT_NE(order, reversed);
  std::vector<std::vector<std::int32_t>> at_once(3);
  std::vector<std::thread> threads;
  for (auto& other : at_once)
    threads.emplace_back([&] { other = solver({}).vertex_order().vertices; });
  for (std::thread& t : threads) t.join();
  for (const auto& other : at_once) EXPECT_EQ(other, order);

  const CAR::Solve_result expected = fresh.solve(target);
  const CAR::Resizing_solver given = solver(made);
  EXPECT_EQ(given.vertex_order().vertices, order);
  EXPECT_EQ(given.solve(target).positions, expected.positions);
  // another order: the first vertex eliminated last (with the reversed
  // order's fill, this solver took 1.6 s to set up, against about 0.5 s)
  std::vector<std::int32_t> rotated(order.begin() + 1, order.end());
  rotated.push_back(order.front());
  const CAR::Resizing_solver other = solver({rotated, made.pattern});
  EXPECT_EQ(other.vertex_order().vertices, rotated);
  EXPECT_LT(largest_difference(other.solve(target), expected), 1e-9 * mesh.box.diagonal());
  // an order made for another pattern (no symmetry pairs) is not taken
  CAR::Solver_options options;
  options.iterations = 2;
  const CAR::Resizing_solver unpaired(mesh, resizer->mesh_importance(), 1000, {}, options, {},
                                      "", {rotated, made.pattern});
  EXPECT_NE(unpaired.vertex_order().pattern, made.pattern);
  EXPECT_NE(unpaired.vertex_order().vertices, rotated);
  // with kept factorisations: the order is made only for a system not taken
  const std::string kept = fresh.factorisations();
  EXPECT_TRUE(solver({}, 1000, kept).vertex_order().vertices.empty());
  const CAR::Resizing_solver refused = solver({}, 100, kept);
  EXPECT_EQ(refused.factorisations_taken(), 0);
  EXPECT_EQ(refused.vertex_order().vertices, order);
  EXPECT_EQ(refused.solve(target).positions, solver(made, 100).solve(target).positions);
}

// The global step is linear in the box scale once its targets are set, so
// rescaling a solve is exact where the targets stay: the paper's energy
// (none), and the precomputed first step while the smallest factor, its
// uniform target, stays. An iterated solve's local targets do change with
// the box, so there a rescale is only near a fresh solve.
TEST_F(Barbell, ARescaledSolveIsTheSolveAtTheNewBoxWhereTheTargetsStay) {
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  const double d = mesh.box.diagonal();
  const CAR::Vec3 from{1.5, 1, 1.05}, to{1.56, 1, 1.1};
  CAR::Solver_options paper;
  paper.energy = CAR::Energy::paper;
  for (const CAR::Solver_options& options : {paper, CAR::Solver_options()}) {
    const CAR::Resizing_solver solver(mesh, resizer->mesh_importance(), 1000, {}, options,
                                      {mirror()});
    const CAR::Solve_result rescaled = solver.rescaled(solver.solve(from), to);
    EXPECT_EQ(rescaled.box_scale, to);
    EXPECT_LT(largest_difference(rescaled, solver.solve(to)), 1e-9 * d);
  }
  CAR::Solver_options iterated;
  iterated.iterations = 3;
  iterated.steps = 2;
  iterated.rotations = true;
  const CAR::Resizing_solver solver(mesh, resizer->mesh_importance(), 1000, {}, iterated,
                                    {mirror()});
  const CAR::Solve_result solved = solver.solve(from);
  EXPECT_EQ(largest_difference(solver.rescaled(solved, from), solved), 0);
  const CAR::Solve_result rescaled = solver.rescaled(solved, to), fresh = solver.solve(to);
  const double moved = largest_difference(solved, fresh);
  RecordProperty("rescaled_vs_fresh", std::to_string(largest_difference(rescaled, fresh) / moved));
  EXPECT_LT(largest_difference(rescaled, fresh), 0.1 * moved);
  EXPECT_EQ(rescaled.inverted_tets, 0u);
}

// box_scale_response() is what the extent correction's Newton steps rest
// on: a rescale moves every vertex by it exactly (the same arithmetic, so
// this checks the layout of its free and fixed vertices), and so does the
// precomputed first step, solved afresh, plus the response to its uniform
// scale when the smallest of the scales changes.
TEST_F(Barbell, TheBoxScaleResponseIsHowTheRescaleAndTheFirstStepMove) {
  const CAR::Protective_mesh& mesh = resizer->protective_mesh();
  const double d = mesh.box.diagonal();
  const CAR::Resizing_solver solver(mesh, resizer->mesh_importance(), 1000, {}, {}, {mirror()});
  const CAR::Resizing_solver::Box_scale_response response = solver.box_scale_response();
  ASSERT_EQ(response.per_axis.size(), mesh.points.size());
  ASSERT_EQ(response.per_smallest_scale.size(), mesh.points.size());
  // by how far `b` is from `a` moved by `change` times the responses
  auto off = [&](const CAR::Solve_result& a, const CAR::Solve_result& b, const CAR::Vec3& change,
                 double smallest_change) {
    double largest = 0;
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
      for (int c = 0; c < 3; ++c) {
        const double moved = a.positions[v][c] + change[c] * response.per_axis[v][c] +
                             smallest_change * response.per_smallest_scale[v][c];
        largest = std::max(largest, std::abs(b.positions[v][c] - moved));
      }
    return largest;
  };
  const CAR::Vec3 from{1.5, 1, 1.05}, wider{1.56, 1, 1.1}, lower{1.5, 0.96, 1.05};
  const CAR::Solve_result solved = solver.solve(from), first = solver.solve(from, {}, true);
  EXPECT_LT(off(solved, solver.rescaled(solved, wider), {0.06, 0, 0.05}, 0), 1e-9 * d);
  EXPECT_LT(off(solved, solver.rescaled(solved, lower), {0, -0.04, 0}, 0), 1e-9 * d);
  EXPECT_LT(off(first, solver.solve(wider, {}, true), {0.06, 0, 0.05}, 0), 1e-9 * d);
  EXPECT_LT(off(first, solver.solve(lower, {}, true), {0, -0.04, 0}, -0.04), 1e-9 * d);
  // and they are not nothing: without them the first step is far off
  EXPECT_GT(off(first, solver.solve(lower, {}, true), {0, 0, 0}, 0), 1e-3 * d);

  CAR::Solver_options paper;
  paper.energy = CAR::Energy::paper;
  EXPECT_TRUE(CAR::Resizing_solver(mesh, resizer->mesh_importance(), 1000, {}, paper)
                  .box_scale_response()
                  .per_smallest_scale.empty());
}

// On the barbell no solve needs a repair, so a solve is linear in the box and
// the correction's one Newton step meets the extent far within the
// tolerance: two solves a target. (Secant steps made two too, within the
// tolerance only: the bound on the error is what tells them apart.)
TEST_F(Barbell, OneNewtonStepMeetsTheExtentOfALinearSolve) {
  for (const CAR::Vec3& scale : {CAR::Vec3{1.5, 1, 1}, CAR::Vec3{1, 1.4, 1}, CAR::Vec3{2, 1.2, 1}}) {
    const CAR::Resizing_result r = resizer->resize(scale);
    EXPECT_EQ(r.retries_used, 0);
    EXPECT_EQ(r.repaired_vertices, 0u);
    EXPECT_EQ(r.solves, 2);
    const CAR::Axis_box box = CAR::bounding_box(scene->soup.points).scaled(scale);
    const CAR::Vec3 error = CAR::extent_error(r.points, box);
    for (int a = 0; a < 3; ++a)
      EXPECT_LE(error[a], 0.02 * resizer->options().extent_tolerance) << "axis " << a;
  }
}

TEST_F(Barbell, APcgShortOfItsToleranceIsAFailureNotAResult) {
  CAR::Solver_options options;
  options.linear_solver = CAR::Linear_solver::pcg;
  options.pcg_max_iterations = 3;
  EXPECT_THROW(CAR::Resizing_solver(resizer->protective_mesh(), resizer->mesh_importance(), 1000,
                                    {}, options),
               CAR::Resizing_failure);
  options.pcg_tolerance = 0;
  EXPECT_THROW(CAR::Resizing_solver(resizer->protective_mesh(), resizer->mesh_importance(), 1000,
                                    {}, options),
               CAR::Input_error);
}

TEST_F(Barbell, CholmodIsTheDefaultWhereBuiltWithItAndNeverSubstituted) {
  CAR::Solver_options options;
#ifdef CAR3_HAS_CHOLMOD
  EXPECT_EQ(options.linear_solver, CAR::Linear_solver::cholmod);
  EXPECT_NO_THROW(CAR::validate_linear_solver(CAR::Linear_solver::cholmod));
#else
  EXPECT_EQ(options.linear_solver, CAR::Linear_solver::simplicial_ldlt);
  options.linear_solver = CAR::Linear_solver::cholmod;
  EXPECT_THROW(CAR::Resizing_solver(resizer->protective_mesh(), resizer->mesh_importance(), 1000,
                                    {}, options),
               CAR::Input_error);
  CAR::Resizing_options resizing;
  resizing.solver = options;
  EXPECT_THROW(CAR::Model_resizer(scene->soup.points, *triangles, *importance, resizing),
               CAR::Input_error);
#endif
}

TEST_F(Barbell, BadTargetsAreRefused) {
  for (const CAR::Vec3 s : {CAR::Vec3{0, 1, 1}, CAR::Vec3{-1, 1, 1}, CAR::Vec3{1, NAN, 1},
                            CAR::Vec3{1, 1, INFINITY}, CAR::Vec3{1, 1, 1e4}})
    EXPECT_THROW(resizer->resize(s), CAR::Input_error);
}

TEST(Resizing, SurfaceMeshEntryPointsMoveTheVerticesInPlace) {
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  const CAR::Scene scene = CAR::make_barbell();
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for (const auto& p : scene.soup.points) v.push_back(mesh.add_vertex({p[0], p[1], p[2]}));
  for (const auto& f : scene.soup.polygons) mesh.add_face(v[f[0]], v[f[1]], v[f[2]]);
  ASSERT_EQ(mesh.number_of_faces(), scene.soup.polygons.size());
  auto importance = mesh.add_property_map<Mesh::Vertex_index, double>("v:importance", 0).first;
  for (std::size_t i : scene.important_vertices()) importance[v[i]] = 1;
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = 10000;
  Mesh copy = mesh;
  const auto r = CAR::resize(
      copy, {1.5, 1, 1},
      CAR::parameters::resizing_options(options, CAR::parameters::importance_map(importance)));
  EXPECT_EQ(r.mesh.inverted_tets, 0u);
  std::vector<CAR::Vec3> after;
  for (auto w : copy.vertices())
    after.push_back({copy.point(w).x(), copy.point(w).y(), copy.point(w).z()});
  std::vector<double> weights(scene.soup.points.size(), 0.0);
  for (std::size_t i : scene.important_vertices()) weights[i] = 1;
  const auto m = measure(scene.soup.points, after, CAR::triangulate_polygons(scene.soup).triangles,
                         weights, {1.5, 1, 1});
  EXPECT_LE(m.important_mean, m.naive_important_mean / 10);

  // without an importance map the importance comes from the geometry, here
  // analysed for the target (what resize() does)
  Mesh automatic = mesh;
  const CAR::Resizer<Mesh> resizer(mesh, CAR::Vec3{1.5, 1, 1},
                                   CAR::parameters::resizing_options(options));
  EXPECT_FALSE(resizer.importance().vulnerability.empty());
  resizer.resize(automatic, {1.5, 1, 1});
  after.clear();
  for (auto w : automatic.vertices())
    after.push_back({automatic.point(w).x(), automatic.point(w).y(), automatic.point(w).z()});
  const auto a = measure(scene.soup.points, after, CAR::triangulate_polygons(scene.soup).triangles,
                         weights, {1.5, 1, 1});
  EXPECT_LE(a.important_mean, a.naive_important_mean / 5);

  // symmetry: detected by default (the barbell's planes mirror the mesh),
  // none when an empty list is given
  const auto& detected = resizer.model_resizer().protective_mesh().mirror_vertex;
  EXPECT_FALSE(detected[0].empty());
  EXPECT_FALSE(detected[1].empty());
  const CAR::Resizer<Mesh> plain(
      mesh, CAR::Vec3{1.5, 1, 1},
      CAR::parameters::symmetries(std::vector<CAR::Symmetry_relation>(),
                                  CAR::parameters::resizing_options(options)));
  EXPECT_TRUE(plain.model_resizer().symmetries().empty());
  EXPECT_TRUE(plain.model_resizer().protective_mesh().mirror_vertex[0].empty());
}

// Resizer detects the relations beside the analysis and may build the space
// beside the detection (the turned barbell does not look mirror-symmetric):
// the result is the one of a resizer given the relations it detects.
TEST(Resizing, AResizerThatDetectsGivesTheResultOfOneGivenTheRelations) {
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  const CAR::Scene scene = CAR::make_barbell();
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  std::vector<CAR::Vec3> points;
  for (const auto& p : scene.soup.points) {
    const Eigen::Vector3d q = R * Eigen::Vector3d(p[0], p[1], p[2]);
    points.push_back({q(0), q(1), q(2)});
    v.push_back(mesh.add_vertex({q(0), q(1), q(2)}));
  }
  for (const auto& f : scene.soup.polygons) mesh.add_face(v[f[0]], v[f[1]], v[f[2]]);
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = 3000;
  const CAR::Resizer<Mesh> detecting(mesh, CAR::parameters::resizing_options(options));
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  std::vector<CAR::Symmetry_relation> relations = CAR::detect_symmetries(points, triangles);
  CAR::weight_by_importance(relations, detecting.importance().importance);
  EXPECT_FALSE(relations.empty());
  const CAR::Resizer<Mesh> given(
      mesh, CAR::parameters::symmetries(relations, CAR::parameters::resizing_options(options)));
  EXPECT_EQ(detecting.model_resizer().protective_mesh().tets,
            given.model_resizer().protective_mesh().tets);
  Mesh a = mesh, b = mesh;
  detecting.resize(a, {1.5, 1, 1.2});
  given.resize(b, {1.5, 1, 1.2});
  for (auto w : a.vertices()) ASSERT_EQ(a.point(w), b.point(w));
}

// Mesh_3 meshes a copy of the box scaled by a power of two, and the rest of
// the pipeline is relative, so a model scaled by 2^k resizes to the result
// scaled by 2^k, bit for bit: a model 1e-30 across crashed Mesh_3 before.
TEST(Resizing, AModelScaledByAPowerOfTwoResizesToTheScaledResultExactly) {
  const CAR::Scene scene = CAR::make_barbell();
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  const CAR::Vec3 scale{1.5, 1, 1.2};
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = 3000;
  auto resized = [&](double factor) {
    std::vector<CAR::Vec3> points = scene.soup.points;
    for (CAR::Vec3& p : points)
      for (double& x : p) x *= factor;
    const auto importance = CAR::compute_model_importance(points, triangles, scale, {});
    options.symmetries = CAR::detect_symmetries(points, triangles);
    return CAR::Model_resizer(points, triangles, importance.importance, options).resize(scale);
  };
  const CAR::Resizing_result unit = resized(1);
  EXPECT_FALSE(options.symmetries.empty());
  for (int exponent : {-100, 90}) {
    const CAR::Resizing_result r = resized(std::ldexp(1.0, exponent));
    ASSERT_EQ(r.points.size(), unit.points.size());
    for (std::size_t i = 0; i < r.points.size(); ++i)
      for (int a = 0; a < 3; ++a)
        ASSERT_EQ(r.points[i][a], std::ldexp(unit.points[i][a], exponent)) << "2^" << exponent;
  }
}

// A resizer built on another's prepared space (as car_resize --cache does)
// is that resizer: the same protective mesh, embedding and mesh importance,
// so the same result bit for bit; a space prepared for another model or
// other mirrors is refused.
TEST(Resizing, APreparedSpaceGivesTheFreshResizersResult) {
  Coarse_barbell barbell;
  auto& [scene, triangles, importance, options] = barbell;
  options.symmetries = CAR::detect_symmetries(scene.soup.points, triangles);
  const CAR::Model_resizer fresh(scene.soup.points, triangles, importance, options);
  const CAR::Model_resizer adopted(scene.soup.points, triangles, importance, options, {},
                                   fresh.prepared());
  EXPECT_EQ(adopted.timings().tetmesh, 0);
  EXPECT_EQ(adopted.protective_mesh().tets, fresh.protective_mesh().tets);
  // the factorisations come along (CHOLMOD's only), and come back out
  const bool kept = CAR::default_linear_solver() == CAR::Linear_solver::cholmod;
  EXPECT_EQ(fresh.prepared().factorisations.size(), kept ? 1u : 0u);
  EXPECT_EQ(adopted.prepared().factorisations, fresh.prepared().factorisations);
  for (const CAR::Vec3& scale : {CAR::Vec3{1.5, 1, 1}, CAR::Vec3{1, 1.2, 0.8}}) {
    const CAR::Resizing_result a = fresh.resize(scale), b = adopted.resize(scale);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  }

  // another model: the table with the vase does not fit the barbell's space
  const CAR::Scene other = CAR::make_table_with_vase();
  const auto other_triangles = CAR::triangulate_polygons(other.soup).triangles;
  const std::vector<double> other_importance(other.soup.points.size(), 0.0);
  CAR::Resizing_options plain;
  plain.protective_mesh.target_tets = 3000;
  EXPECT_THROW(CAR::Model_resizer(other.soup.points, other_triangles, other_importance, plain, {},
                                  fresh.prepared()),
               CAR::Input_error);
  // the same model without the relations: the mesh was mirrored for them
  EXPECT_THROW(CAR::Model_resizer(scene.soup.points, triangles, importance, plain, {},
                                  fresh.prepared()),
               CAR::Input_error);
  // every vertex important: the samples' importance, a rounded mean of 1s,
  // once left [0,1] and the resizer refused its own space
  const std::vector<double> all(scene.soup.points.size(), 1.0);
  const CAR::Model_resizer all_important(scene.soup.points, triangles, all, options);
  EXPECT_NO_THROW(CAR::Model_resizer(scene.soup.points, triangles, all, options, {},
                                     all_important.prepared()));
  CAR::Prepared_space broken = fresh.prepared();
  broken.samples.tet.back() = broken.mesh.tets.size();
  EXPECT_THROW(CAR::Model_resizer(scene.soup.points, triangles, importance, options, {},
                                  std::move(broken)),
               CAR::Input_error);
}

// The space a resizer builds before its system, built before the relations
// are known (while they are detected: car_resize, Resizer), is taken when
// they mirror no plane and gives the fresh resizer's result bit for bit. A
// model that looks mirror-symmetric is not prepared for: its relations
// would likely mirror the mesh, and the space would be built twice.
TEST(Resizing, ASpaceBuiltBeforeTheRelationsGivesTheFreshResizersResult) {
  Coarse_barbell barbell;
  auto& [scene, triangles, importance, options] = barbell;

  // the barbell mirrors its mesh about the mid-planes x and y
  EXPECT_TRUE(CAR::Model_resizer::may_mirror(scene.soup.points, triangles, options));
  CAR::Resizing_options with_relations = options;
  with_relations.symmetries = CAR::detect_symmetries(scene.soup.points, triangles);
  const std::array<bool, 3> planes =
      CAR::Model_resizer::mirror_planes(scene.soup.points, triangles, with_relations);
  EXPECT_EQ(planes, (std::array<bool, 3>{true, true, false}));
  const CAR::Model_resizer mirrored(scene.soup.points, triangles, importance, with_relations);
  for (int a = 0; a < 3; ++a)
    EXPECT_EQ(planes[a], !mirrored.protective_mesh().mirror_vertex[a].empty()) << "axis " << a;
  CAR::internal::Space_beside_detection not_built;
  not_built.build(scene.soup.points, triangles, importance, options);
  not_built.resizer(scene.soup.points, triangles, importance, options);
  EXPECT_FALSE(not_built.taken());
  CAR::Resizing_options unmirrored = options;
  unmirrored.mirror_mesh = false;
  EXPECT_FALSE(CAR::Model_resizer::may_mirror(scene.soup.points, triangles, unmirrored));
  // a space built unmirrored, for relations that mirror: dropped, built again
  CAR::internal::Space_beside_detection unmirrored_space;
  unmirrored_space.build(scene.soup.points, triangles, importance, unmirrored);
  const CAR::Model_resizer remade =
      unmirrored_space.resizer(scene.soup.points, triangles, importance, with_relations);
  EXPECT_FALSE(unmirrored_space.taken());
  EXPECT_GT(unmirrored_space.timings().tetmesh, 0);
  EXPECT_EQ(remade.protective_mesh().tets, mirrored.protective_mesh().tets);
  EXPECT_EQ(remade.resize({1.5, 1, 1}).points, mirrored.resize({1.5, 1, 1}).points);

  // turned about an oblique axis, it has reflections but none on a mid-plane
  // (and at this angle it no longer looks mirror-symmetric: the guess is
  // coarse on a coarse mesh, and most angles tried still looked so)
  std::vector<CAR::Vec3> turned = scene.soup.points;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (CAR::Vec3& p : turned) {
    const Eigen::Vector3d q = R * Eigen::Vector3d(p[0], p[1], p[2]);
    p = {q(0), q(1), q(2)};
  }
  EXPECT_FALSE(CAR::Model_resizer::may_mirror(turned, triangles, options));
  CAR::internal::Space_beside_detection beside;
  beside.build(turned, triangles, importance, options);
  options.symmetries = CAR::detect_symmetries(turned, triangles);
  EXPECT_FALSE(options.symmetries.empty());
  const CAR::Model_resizer adopted = beside.resizer(turned, triangles, importance, options);
  EXPECT_TRUE(beside.taken());
  EXPECT_EQ(adopted.timings().tetmesh, 0);
  EXPECT_GT(beside.timings().tetmesh, 0);
  EXPECT_GT(beside.timings().transfer, 0);
  const CAR::Model_resizer fresh(turned, triangles, importance, options);
  EXPECT_EQ(adopted.protective_mesh().tets, fresh.protective_mesh().tets);
  for (const CAR::Vec3& scale : {CAR::Vec3{1.5, 1, 1}, CAR::Vec3{1, 1.2, 0.8}}) {
    const CAR::Resizing_result a = fresh.resize(scale), b = adopted.resize(scale);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  }

  // the resizer factorised beside a detection that finds no relation is
  // taken, and gives the fresh resizer's result; one that finds relations
  // takes the space only; other options are rebuilt by set_options()
  CAR::Resizing_options none = options;
  none.symmetries.clear();
  const CAR::Model_resizer fresh_none(turned, triangles, importance, none);
  CAR::internal::Space_beside_detection factorised;
  factorised.build(turned, triangles, importance, options);
  factorised.factorise(turned, triangles, importance, options);
  const CAR::Model_resizer early = factorised.resizer(turned, triangles, importance, none);
  EXPECT_TRUE(factorised.taken());
  EXPECT_TRUE(factorised.factorised_taken());
  EXPECT_GT(early.timings().factor, 0);
  EXPECT_EQ(early.resize({1.5, 1, 1}).points, fresh_none.resize({1.5, 1, 1}).points);
  CAR::internal::Space_beside_detection found;
  found.build(turned, triangles, importance, options);
  found.factorise(turned, triangles, importance, options);
  EXPECT_EQ(found.resizer(turned, triangles, importance, options).resize({1.5, 1, 1}).points,
            fresh.resize({1.5, 1, 1}).points);
  EXPECT_TRUE(found.taken());
  EXPECT_FALSE(found.factorised_taken());
  CAR::Resizing_options stiffer = none;
  stiffer.contrast *= 2;
  CAR::internal::Space_beside_detection refactorised;
  refactorised.build(turned, triangles, importance, options);
  refactorised.factorise(turned, triangles, importance, options);
  EXPECT_EQ(refactorised.resizer(turned, triangles, importance, stiffer).resize({1.5, 1, 1}).points,
            CAR::Model_resizer(turned, triangles, importance, stiffer).resize({1.5, 1, 1}).points);
  EXPECT_TRUE(refactorised.taken());
  EXPECT_FALSE(refactorised.factorised_taken());
  // another importance, or region targets: the space only
  std::vector<double> other_importance = importance;
  other_importance[0] = 1 - other_importance[0];
  std::vector<CAR::Region_target> targets(1);
  targets[0].points = {0};
  for (const bool by_importance : {true, false}) {
    CAR::internal::Space_beside_detection unfit;
    unfit.build(turned, triangles, importance, options);
    unfit.factorise(turned, triangles, importance, options);
    if (by_importance)
      unfit.resizer(turned, triangles, other_importance, none);
    else
      unfit.resizer(turned, triangles, importance, none, targets);
    EXPECT_FALSE(unfit.factorised_taken()) << (by_importance ? "importance" : "targets");
  }

  // run(): the analysis first, then the space and the resizer beside a
  // detection that lasts until the factorisation starts; the space reads the
  // importance the analysis filled
  std::atomic<bool> factorising{false};
  CAR::Resizing_options logged = none;
  logged.log = [&](const std::string& line) {
    if (line == "factorisation") factorising = true;
  };
  ASSERT_TRUE(CAR::internal::Space_beside_detection::worth_building(turned, triangles, logged));
  std::vector<double> analysed;
  CAR::internal::Space_beside_detection scheduled;
  scheduled.run(
      turned, triangles, analysed, logged, true, true, [&] { analysed = importance; },
      [&] {  // a minute at most, should the factorisation never start
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
        while (!factorising && std::chrono::steady_clock::now() < give_up)
          std::this_thread::yield();
      });
  EXPECT_EQ(scheduled.resizer(turned, triangles, analysed, none).resize({1.5, 1, 1}).points,
            fresh_none.resize({1.5, 1, 1}).points);
  EXPECT_TRUE(scheduled.factorised_taken());
  // on one thread the detection runs after the space: nothing to factorise beside
  {
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    factorising = false;
    bool factorised_before = true;
    CAR::internal::Space_beside_detection sequential;
    sequential.run(
        turned, triangles, importance, logged, true, true, [] {},
        [&] { factorised_before = factorising; });
    EXPECT_FALSE(factorised_before);
    sequential.resizer(turned, triangles, importance, none);
    EXPECT_TRUE(sequential.taken());
    EXPECT_FALSE(sequential.factorised_taken());
  }
  // a model that looks mirror-symmetric: the analysis beside the detection, nothing built
  EXPECT_FALSE(
      CAR::internal::Space_beside_detection::worth_building(scene.soup.points, triangles, logged));
  CAR::internal::Space_beside_detection mirrored_model;
  bool detected = false;
  mirrored_model.run(
      scene.soup.points, triangles, importance, logged, false, true, [] {},
      [&] { detected = true; });
  EXPECT_TRUE(detected);
  mirrored_model.resizer(scene.soup.points, triangles, importance, none);
  EXPECT_FALSE(mirrored_model.taken());

  // a space built for another margin does not fit: built again, and said so
  CAR::internal::Space_beside_detection misfit;
  misfit.build(turned, triangles, importance, options);
  CAR::Resizing_options wider = options;
  wider.protective_mesh.margin *= 2;
  std::vector<std::string> lines;
  wider.log = [&](const std::string& line) { lines.push_back(line); };
  const CAR::Model_resizer rebuilt = misfit.resizer(turned, triangles, importance, wider);
  EXPECT_FALSE(misfit.taken());
  EXPECT_GT(rebuilt.timings().tetmesh, 0);
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const std::string& line) {
    return line.find("did not fit") != std::string::npos;
  }));

  // a build that fails leaves the failure to the resizer's own build
  CAR::Resizing_options too_few_tets = options;
  too_few_tets.protective_mesh.target_tets = 10;
  CAR::internal::Space_beside_detection failed;
  failed.build(turned, triangles, importance, too_few_tets);
  EXPECT_THROW(failed.resizer(turned, triangles, importance, too_few_tets), CAR::Input_error);
  EXPECT_FALSE(failed.taken());
}

// A closed model important nearly everywhere can be too stiff at the full
// contrast to follow the box (bunny00 Loop 1 follows it 0.04 times in x;
// bench/RESULTS.md): CGAL's bunny00 at 50k tets is retried at a lower
// contrast, which meets the extent; without retries the result says the
// extent was missed.
TEST(Resizing, AnExtentOutOfReachIsRetriedAtALowerContrast) {
  const CAR::Polygon_soup soup = car3_test::cgal_sample_model("bunny00.off");
  const auto triangles = CAR::triangulate_polygons(soup).triangles;
  const CAR::Vec3 scale{1.5, 1, 1.8};
  const auto importance = CAR::compute_model_importance(soup.points, triangles, scale, {});
  std::vector<std::string> lines;
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = 50000;
  options.log = [&](const std::string& line) { lines.push_back(line); };
  CAR::Model_resizer resizer(soup.points, triangles, importance.importance, options);
  const CAR::Resizing_result retried = resizer.resize(scale);
  EXPECT_EQ(retried.retries_used, 1);
  EXPECT_LT(retried.contrast, options.contrast);
  EXPECT_TRUE(retried.extent_met);
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const std::string& line) {
    return line.find("retry 1: the model's extent not met") != std::string::npos;
  }));
  const CAR::Axis_box box = CAR::bounding_box(soup.points).scaled(scale);
  for (int a = 0; a < 3; ++a)
    EXPECT_LE(CAR::extent_error(retried.points, box)[a], options.extent_tolerance) << "axis " << a;

  // the retry's factorisation is kept with the space, and taken back
  if (CAR::default_linear_solver() == CAR::Linear_solver::cholmod) {
    CAR::Prepared_space prepared = resizer.prepared();
    ASSERT_EQ(prepared.factorisations.size(), 2u);
    lines.clear();
    const CAR::Model_resizer adopted(soup.points, triangles, importance.importance, options, {},
                                     std::move(prepared));
    EXPECT_EQ(adopted.resize(scale).points, retried.points);
  EXPECT_EQ(adopted.prepared().factorisations, resizer.prepared().factorisations);
    EXPECT_EQ(std::count(lines.begin(), lines.end(), "the prepared space's factorisations taken"),
              2);
  }

  CAR::Resizing_options no_retries = resizer.options();
  no_retries.retries = 0;
  EXPECT_EQ(resizer.set_options(no_retries), CAR::Update_cost::re_solve);
  const CAR::Resizing_result missed = resizer.resize(scale);
  EXPECT_EQ(missed.retries_used, 0);
  EXPECT_FALSE(missed.extent_met);
  EXPECT_GT(CAR::extent_error(missed.points, box)[0], 10 * options.extent_tolerance);
}

TEST(Resizing, AutomaticImportanceAloneProtectsTheBarbellSpheres) {
  // no region marked: saliency and vulnerability must find what to keep
  const CAR::Scene scene = CAR::make_barbell();
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  const CAR::Vec3 scale{1.5, 1, 1};
  const auto automatic = CAR::compute_model_importance(scene.soup.points, triangles, scale, {});
  const CAR::Model_resizer resizer(scene.soup.points, triangles, automatic.importance);
  const auto r = resizer.resize(scale);
  std::vector<double> spheres(scene.soup.points.size(), 0.0);  // measured on the truth
  for (std::size_t v : scene.important_vertices()) spheres[v] = 1;
  const Measured m = measure(scene.soup.points, r.points, triangles, spheres, scale);
  RecordProperty("sphere_anisotropy", std::to_string(m.important_mean));
  RecordProperty("naive_sphere_anisotropy", std::to_string(m.naive_important_mean));
  EXPECT_LE(m.important_mean, m.naive_important_mean / 5);  // bench/RESULTS.md: 1/50
  EXPECT_EQ(m.flipped, 0u);
  for (int a = 0; a < 3; ++a) EXPECT_LE(m.extent_error[a], 0.01) << "axis " << a;
}

TEST(Resizing, TableWithVaseKeepsTheVase) {
  const CAR::Scene scene = CAR::make_table_with_vase();
  std::vector<double> importance(scene.soup.points.size(), 0.0);
  for (std::size_t v : scene.important_vertices()) importance[v] = 1;
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  const CAR::Model_resizer resizer(scene.soup.points, triangles, importance);
  for (const CAR::Vec3 s : {CAR::Vec3{1.5, 1, 1}, CAR::Vec3{1, 1, 1.3}}) {
    const auto r = resizer.resize(s);
    const Measured m = measure(scene.soup.points, r.points, triangles, importance, s);
    EXPECT_LE(m.important_mean, m.naive_important_mean / 5);
    EXPECT_EQ(m.flipped, 0u);
    for (int a = 0; a < 3; ++a) EXPECT_LE(m.extent_error[a], 0.01);
  }
}

TEST(Resizing, RealMultiComponentModelFromCgalData) {
  // blobby_3cc.off: three components, from Debian's libcgal-demo
  const CAR::Polygon_soup soup = car3_test::cgal_sample_model("blobby_3cc.off");
  std::size_t components = 0;
  const auto component = CAR::connected_components(soup, &components);
  ASSERT_EQ(components, 3u);
  std::vector<double> importance(soup.points.size(), 0.0);
  for (std::size_t i = 0; i < soup.points.size(); ++i) importance[i] = component[i] == 0 ? 1 : 0;
  const auto triangles = CAR::triangulate_polygons(soup).triangles;
  const CAR::Model_resizer resizer(soup.points, triangles, importance);
  for (const CAR::Vec3 s : {CAR::Vec3{1.5, 1, 1}, CAR::Vec3{1, 0.8, 1.3}}) {
    const auto r = resizer.resize(s);
    EXPECT_EQ(r.mesh.inverted_tets, 0u);
    const Measured m = measure(soup.points, r.points, triangles, importance, s);
    EXPECT_EQ(m.flipped, 0u);
    EXPECT_LT(m.important_mean, m.naive_important_mean);
    for (int a = 0; a < 3; ++a) EXPECT_LE(m.extent_error[a], 0.01) << "axis " << a;
  }

  // the automatic importance of a real model: a valid map, and a valid result
  const CAR::Vec3 s{1.5, 1, 1};
  const auto automatic = CAR::compute_model_importance(soup.points, triangles, s, {});
  for (const auto* field : {&automatic.saliency, &automatic.vulnerability, &automatic.importance}) {
    ASSERT_EQ(field->size(), soup.points.size());
    for (double w : *field) ASSERT_TRUE(w >= 0 && w <= 1) << w;
  }
  const double most = *std::max_element(automatic.importance.begin(), automatic.importance.end());
  EXPECT_GT(most, 0.5);  // something stands out
  const auto r = CAR::Model_resizer(soup.points, triangles, automatic.importance).resize(s);
  EXPECT_EQ(r.mesh.inverted_tets, 0u);
  const Measured m = measure(soup.points, r.points, triangles, automatic.importance, s);
  EXPECT_EQ(m.flipped, 0u);
  EXPECT_LT(m.important_mean, m.naive_important_mean);
  for (int a = 0; a < 3; ++a) EXPECT_LE(m.extent_error[a], 0.01) << "axis " << a;
}

// The faces of the first solve that misses the extent are counted only if
// it ends its attempt (model_resizer.cpp, count_flipped_faces()): here the
// one solve allowed cannot meet it, and its flipped faces still make it a
// failure.
TEST(Resizing, ASolveThatMissesTheExtentAndEndsItsAttemptIsCheckedForFlippedFaces) {
  const CAR::Scene scene = CAR::make_barbell();
  std::vector<double> importance(scene.soup.points.size(), 0.0);
  for (std::size_t v : scene.important_vertices()) importance[v] = 1;
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = 2000;
  options.contrast = 1e6;
  options.retries = 0;
  options.extent_iterations = 1;
  options.extent_tolerance = 1e-15;  // missed, whatever the solve
  const CAR::Vec3 scale{0.3, 3, 1};
  const CAR::Model_resizer resizer(scene.soup.points, triangles, importance, options);
  try {
    const auto r = resizer.resize(scale);
    ADD_FAILURE() << "a result: extent met " << r.extent_met << ", " << r.mesh.inverted_tets
                  << " inverted tetrahedra, " << r.flipped_faces << " flipped faces, "
                  << CAR::flipped_faces(CAR::naive_scaling(scene.soup.points, scale), r.points,
                                        triangles)
                  << " counted on its points";
  } catch (const CAR::Resizing_failure& e) {
    EXPECT_NE(std::string(e.what()).find(" flipped faces after 0 retries"), std::string::npos)
        << e.what();
  }
}

TEST(Resizing, AFoldThatSurvivesEveryRetryIsAFailureNotAResult) {
  // a coarse mesh, an extreme contrast and a large squeeze, no retries: the
  // guard throws rather than return a fold, and says which (here faces turn
  // over with no tetrahedron inverted)
  const CAR::Scene scene = CAR::make_barbell();
  std::vector<double> importance(scene.soup.points.size(), 0.0);
  for (std::size_t v : scene.important_vertices()) importance[v] = 1;
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = 2000;
  options.contrast = 1e6;
  options.retries = 0;
  const CAR::Model_resizer resizer(
      scene.soup.points, CAR::triangulate_polygons(scene.soup).triangles, importance, options);
  try {
    const auto r = resizer.resize({0.3, 3, 1});
    ADD_FAILURE() << "a result: " << r.mesh.inverted_tets << " inverted tetrahedra, "
                  << r.flipped_faces << " flipped faces";
  } catch (const CAR::Resizing_failure& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find("no fold-free result: "), 0u) << what;
    EXPECT_NE(what.find(" flipped faces after 0 retries"), std::string::npos) << what;
  }
}
