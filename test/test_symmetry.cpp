// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Symmetry relations: the closed-form fits against constructed pairs, the
// mirrored protective mesh, and the symmetry term of the resizing on the
// barbell, whose symmetries are known by construction.
#include <CGAL/Content_aware_resizing_3/model_importance.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/symmetry.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "cgal_sample_data.h"

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

CAR::Vec3 random_point(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return {u(rng), u(rng), u(rng)};
}

CAR::Symmetry_relation reflection(const CAR::Vec3& normal, double offset) {
  CAR::Symmetry_relation r;
  r.type = CAR::Symmetry_type::reflection;
  const double length =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  r.normal = {normal[0] / length, normal[1] / length, normal[2] / length};
  r.offset = offset;
  return r;
}

CAR::Symmetry_relation rigid(const Eigen::Matrix3d& R, const CAR::Vec3& t) {
  CAR::Symmetry_relation r;
  r.type = CAR::Symmetry_type::rigid;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.rotation[i][j] = R(i, j);
  r.translation = t;
  return r;
}

double distance(const CAR::Vec3& a, const CAR::Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// pairs {p, T(p)} for random p, with noise of `noise` added to T(p)
std::vector<std::array<CAR::Vec3, 2>> exact_pairs(const CAR::Symmetry_relation& r, int count,
                                                  double noise, std::mt19937& rng) {
  std::vector<std::array<CAR::Vec3, 2>> pairs;
  std::normal_distribution<double> n(0, noise);
  for (int i = 0; i < count; ++i) {
    const CAR::Vec3 p = random_point(rng);
    CAR::Vec3 q = CAR::image(r, p);
    if (noise > 0)
      for (double& x : q) x += n(rng);
    pairs.push_back({p, q});
  }
  return pairs;
}

TEST(SymmetryFit, ReflectionIsRecoveredFromExactAndNoisyPairs) {
  std::mt19937 rng(7);
  const CAR::Symmetry_relation truth = reflection({0.3, -0.5, 0.8}, 0.2);
  for (double noise : {0.0, 1e-3}) {
    CAR::Symmetry_relation fitted = reflection({1, 0, 0}, 0);  // a poor start
    CAR::fit_transformation(fitted, exact_pairs(truth, 200, noise, rng));
    const double cosine =
        std::abs(fitted.normal[0] * truth.normal[0] + fitted.normal[1] * truth.normal[1] +
                 fitted.normal[2] * truth.normal[2]);
    const double sign = fitted.normal[0] * truth.normal[0] + fitted.normal[1] * truth.normal[1] +
                                    fitted.normal[2] * truth.normal[2] <
                                0
                            ? -1
                            : 1;
    EXPECT_NEAR(cosine, 1, noise > 0 ? 1e-5 : 1e-12);
    EXPECT_NEAR(sign * fitted.offset, truth.offset, noise > 0 ? 1e-3 : 1e-12);
  }
}

TEST(SymmetryFit, RigidMotionIsRecoveredWithAndWithoutFrames) {
  std::mt19937 rng(8);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const CAR::Symmetry_relation truth = rigid(R, {0.5, -1, 2});
  const auto pairs = exact_pairs(truth, 50, 0, rng);
  // frames related by the same rotation: C_q = R C_p
  std::vector<std::array<CAR::Mat3, 2>> frames;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Matrix3d C = Eigen::Matrix3d::Random();
    const Eigen::Matrix3d D = R * C;
    CAR::Mat3 c, d;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        c[a][b] = C(a, b);
        d[a][b] = D(a, b);
      }
    frames.push_back({c, d});
  }
  for (double kappa : {0.0, 1.0}) {
    CAR::Symmetry_relation fitted = rigid(Eigen::Matrix3d::Identity(), {0, 0, 0});
    CAR::fit_transformation(fitted, pairs, frames, kappa);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(fitted.translation[i], truth.translation[i], 1e-10);
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(fitted.rotation[i][j], R(i, j), 1e-10);
    }
  }
}

TEST(SymmetryFit, FramesDecideARotationThatPositionsLeaveOpen) {
  // pairs on the rotation axis do not determine the angle about it; frames do
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()).matrix();
  const CAR::Vec3 origin{0, 0, 0}, up{0, 0, 1};
  const std::vector<std::array<CAR::Vec3, 2>> pairs{{origin, origin}, {up, up}};
  std::vector<std::array<CAR::Mat3, 2>> frames(2);
  for (auto& f : frames)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        f[0][a][b] = a == b;
        f[1][a][b] = R(a, b);
      }
  CAR::Symmetry_relation fitted = rigid(Eigen::Matrix3d::Identity(), {0, 0, 0});
  CAR::fit_transformation(fitted, pairs, frames, 1.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(fitted.rotation[i][j], R(i, j), 1e-10);
}

TEST(SymmetryFit, ResidualIsZeroExactlyForRelatedPairs) {
  std::mt19937 rng(9);
  for (const CAR::Symmetry_relation& r :
       {reflection({1, 1, 0}, 0.3),
        rigid(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitY()).matrix(), {1, 0, 0})}) {
    for (const auto& [p, q] : exact_pairs(r, 20, 0, rng))
      EXPECT_LT(distance(CAR::preimage(r, q), p), 1e-12);
    EXPECT_LT(CAR::symmetry_residual(r, exact_pairs(r, 30, 0, rng)), 1e-12);
    EXPECT_GT(CAR::symmetry_residual(r, exact_pairs(r, 30, 0.01, rng)), 1e-3);
  }
}

// A mesh mirrored about x and y: every vertex has its images among the
// vertices, on the box's faces where it should be, and the box is filled.
TEST(MirroredMesh, IsSymmetricAboutItsMidPlanes) {
  const CAR::Axis_box box{{{-1, -0.5, 0}}, {{1.4, 0.5, 0.7}}};
  CAR::Protective_mesh_options options;
  options.target_tets = 4000;
  options.mirror_axes = {true, true, false};
  const std::vector<CAR::Vec3> samples{{{0.2, 0, 0.35}}};
  const CAR::Protective_mesh mesh =
      CAR::make_protective_mesh(box, box.diagonal(), samples, {1.0}, options);
  EXPECT_TRUE(mesh.mirror_vertex[2].empty());
  for (int a : {0, 1}) {
    ASSERT_EQ(mesh.mirror_vertex[a].size(), mesh.points.size());
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      const std::size_t w = mesh.mirror_vertex[a][v];
      CAR::Vec3 reflected = mesh.points[v];
      reflected[a] = 2 * box.center(a) - reflected[a];
      ASSERT_LT(distance(mesh.points[w], reflected), 1e-12) << "axis " << a << " vertex " << v;
      ASSERT_EQ(mesh.mirror_vertex[a][w], v);
      EXPECT_EQ(mesh.on_min_face(v, a), mesh.on_max_face(w, a));
    }
  }
  double volume = 0;
  for (const auto& t : mesh.tets) {
    const double v = CAR::signed_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]],
                                        mesh.points[t[3]]);
    ASSERT_GT(v, 0);
    volume += v;
  }
  EXPECT_NEAR(volume, box.extent(0) * box.extent(1) * box.extent(2), 1e-9);
  EXPECT_GT(mesh.min_dihedral_deg, 5);
}

// The barbell is symmetric about x = 0 and y = 0 by construction; the
// spheres are important.
class Barbell_symmetry : public ::testing::Test {
 protected:
  void SetUp() override {
    scene = CAR::make_barbell();
    importance.assign(scene.soup.points.size(), 0);
    for (std::size_t v : scene.important_vertices()) importance[v] = 1;
    triangles = CAR::triangulate_polygons(scene.soup).triangles;
  }
  // the relation with every vertex paired to the surface point at its image
  CAR::Symmetry_relation with_pairs(CAR::Symmetry_relation r) const {
    CAR::find_symmetric_pairs(scene.soup.points, triangles, r, 0.002, false, 100000);
    return r;
  }
  double residual(const std::vector<CAR::Vec3>& after, const CAR::Symmetry_relation& r) const {
    return CAR::symmetry_residual(after, triangles, r,
                                  CAR::symmetric_surface_pairs(scene.soup.points, triangles, r));
  }
  // the residual of `r` at `scale` on an unmirrored mesh, without and with
  // the relation in the symmetry term
  std::pair<double, double> residuals_without_and_with(const CAR::Symmetry_relation& r,
                                                       const CAR::Vec3& scale) const {
    CAR::Resizing_options plain;
    plain.protective_mesh.target_tets = 15000;
    plain.mirror_mesh = false;
    CAR::Resizing_options symmetric = plain;
    symmetric.symmetries = {r};
    const CAR::Model_resizer without(scene.soup.points, triangles, importance, plain);
    const CAR::Model_resizer with(scene.soup.points, triangles, importance, symmetric);
    EXPECT_TRUE(with.protective_mesh().mirror_vertex[0].empty());
    return {residual(without.resize(scale).points, r), residual(with.resize(scale).points, r)};
  }
  CAR::Scene scene;
  std::vector<double> importance;
  std::vector<std::array<std::size_t, 3>> triangles;
};

// The mirrored mesh alone makes the result symmetric to rounding (a weight
// of 0 shows it); the term's own effect is the next test's.
TEST_F(Barbell_symmetry, TheMirroredMeshKeepsTheReflectionsExact) {
  const CAR::Symmetry_relation x_plane = reflection({1, 0, 0}, 0),
                               y_plane = reflection({0, 1, 0}, 0);
  ASSERT_LT(residual(scene.soup.points, x_plane), 1e-12);  // symmetric by construction
  const CAR::Vec3 scale{1.5, 1, 1};

  CAR::Resizing_options plain;
  plain.protective_mesh.target_tets = 15000;
  const CAR::Model_resizer without(scene.soup.points, triangles, importance, plain);
  const auto free_result = without.resize(scale);

  CAR::Resizing_options symmetric = plain;
  symmetric.symmetries = {with_pairs(x_plane), with_pairs(y_plane)};
  const CAR::Model_resizer with(scene.soup.points, triangles, importance, symmetric);
  EXPECT_FALSE(with.protective_mesh().mirror_vertex[0].empty());
  EXPECT_FALSE(with.protective_mesh().mirror_vertex[1].empty());
  const auto kept = with.resize(scale);

  symmetric.symmetry_weight = 0;
  const auto mirror_only =
      CAR::Model_resizer(scene.soup.points, triangles, importance, symmetric).resize(scale);
  for (const auto& r : {x_plane, y_plane}) {
    const double before = residual(free_result.points, r), after = residual(kept.points, r);
    std::cout << "barbell 1.5 1 1, reflection residual / diagonal: " << before << " without, "
              << after << " with the symmetry term and mirrored mesh\n";
    EXPECT_LE(after, 1e-12);
    EXPECT_LE(residual(mirror_only.points, r), 1e-12);
    EXPECT_GT(before, 1e-3);
  }
}

// Without the mirrored mesh, mirror points lie in unrelated tetrahedra, so
// an exactly symmetric result would have to be affine over large regions:
// the term trades symmetry against content (this test prints about 0.0097
// -> 0.0027 of the diagonal; the sweep of lambda3 is in bench/RESULTS.md).
TEST_F(Barbell_symmetry, TheTermAloneReducesTheAsymmetryOfAnUnmirroredMesh) {
  const auto [before, after] =
      residuals_without_and_with(with_pairs(reflection({1, 0, 0}, 0)), {1.5, 1.2, 1});
  std::cout << "barbell 1.5 1.2 1, unmirrored mesh, reflection residual / diagonal: " << before
            << " without, " << after << " with the symmetry term\n";
  EXPECT_LT(after, 0.5 * before);
}

TEST_F(Barbell_symmetry, ARigidRelationKeepsTheSpheresCongruent) {
  // only the left sphere is important, so without the term the right one
  // stretches; the translation (2, 0, 0) maps the left onto the right
  for (std::size_t v : scene.important_vertices())
    if (scene.soup.points[v][0] > 0) importance[v] = 0;
  CAR::Symmetry_relation shift = rigid(Eigen::Matrix3d::Identity(), {2, 0, 0});
  for (std::size_t v : scene.important_vertices())
    if (scene.soup.points[v][0] < 0) shift.support.push_back(v);
  shift = with_pairs(shift);
  ASSERT_GT(shift.pairs.size(), 100u);
  const auto [before, after] = residuals_without_and_with(shift, {1.5, 1.2, 1});
  std::cout << "barbell 1.5 1.2 1, rigid residual / diagonal: " << before << " without, " << after
            << " with the symmetry term\n";
  EXPECT_LT(after, 0.5 * before);
}

}  // namespace

namespace {

// A real multi-component model (boeing.off, 122 components): its detected
// plane y = 0 is a mid-plane, so the mesh is mirrored, and the detected
// relations are closed under the mirror so that none breaks it.
TEST(RealModelSymmetry, BoeingKeepsItsPlaneWithTheDetectedRelations) {
  const CAR::Polygon_soup soup = car3_test::cgal_sample_model("boeing.off");
  const auto triangles = CAR::triangulate_polygons(soup).triangles;
  const CAR::Vec3 scale{1, 1.3, 1};
  const auto importance =
      CAR::compute_model_importance(soup.points, triangles, scale, {}, {}).importance;
  auto relations = CAR::detect_symmetries(soup.points, triangles);
  CAR::weight_by_importance(relations, importance);
  const auto first_plane = std::find_if(relations.begin(), relations.end(), [](const auto& r) {
    return r.type == CAR::Symmetry_type::reflection;
  });
  ASSERT_NE(first_plane, relations.end());
  const CAR::Symmetry_relation plane = *first_plane;
  ASSERT_GT(std::abs(plane.normal[1]), 0.999);
  const auto pairs = CAR::symmetric_surface_pairs(soup.points, triangles, plane);

  CAR::Resizing_options options;
  options.protective_mesh.target_tets = 15000;
  const CAR::Model_resizer without(soup.points, triangles, importance, options);
  options.symmetries = relations;
  const CAR::Model_resizer with(soup.points, triangles, importance, options);
  EXPECT_FALSE(with.protective_mesh().mirror_vertex[1].empty());
  const double input = CAR::symmetry_residual(soup.points, triangles, plane, pairs);
  const double before =
      CAR::symmetry_residual(without.resize(scale).points, triangles, plane, pairs);
  const double after = CAR::symmetry_residual(with.resize(scale).points, triangles, plane, pairs);
  std::cout << "boeing 1 1.3 1, reflection residual / diagonal: input " << input << ", " << before
            << " without, " << after << " with the detected symmetries\n";
  EXPECT_LE(after, 1e-4);
  EXPECT_LT(after, 0.1 * before);
}

}  // namespace

namespace {

// The term keeps each pair's asymmetry as it was: with every relation the
// car's detection gives (partial and approximate ones too), a unit target
// leaves the model where it is, with the paper's energy (one solve) and
// with the similarity energy (3 iterations, so the mixing relations count).
TEST(SymmetryTerm, AUnitTargetLeavesTheModelInPlace) {
  const CAR::Scene car = CAR::make_car();
  const auto triangles = CAR::triangulate_polygons(car.soup).triangles;
  std::vector<double> importance(car.soup.points.size(), 0);
  for (std::size_t v : car.important_vertices()) importance[v] = 1;
  CAR::Resizing_options options;
  options.protective_mesh.target_tets = 8000;
  options.symmetries = CAR::detect_symmetries(car.soup.points, triangles);
  ASSERT_GT(options.symmetries.size(), 3u);
  for (int iterations : {1, 3}) {
    options.solver.iterations = iterations;
    options.solver.energy = iterations == 1 ? CAR::Energy::paper : CAR::Energy::similarity;
    const CAR::Model_resizer resizer(car.soup.points, triangles, importance, options);
    const auto result = resizer.resize({1, 1, 1});
    double largest = 0;
    for (std::size_t v = 0; v < car.soup.points.size(); ++v)
      largest = std::max(largest, distance(result.points[v], car.soup.points[v]));
    EXPECT_LT(largest, 1e-9 * resizer.model_box().diagonal())
        << iterations << " iterations, energy " << int(options.solver.energy);
  }
}

}  // namespace

namespace {

// The barbell turned 45 degrees about z, stretched alike along x and y
// (which naive scaling keeps symmetric), its plane given: a relation that
// mixes the axes. It is left out with one iteration (it would only pull
// towards the naive scaling) and kept with five.
TEST(SymmetryTerm, ARelationThatMixesTheAxesNeedsIterations) {
  CAR::Scene scene = CAR::make_barbell();
  for (CAR::Vec3& p : scene.soup.points)
    p = {(p[0] - p[1]) / std::sqrt(2.0), (p[0] + p[1]) / std::sqrt(2.0), p[2]};
  const auto triangles = CAR::triangulate_polygons(scene.soup).triangles;
  std::vector<double> importance(scene.soup.points.size(), 0);
  for (std::size_t v : scene.important_vertices()) importance[v] = 1;
  CAR::Symmetry_relation plane = reflection({1, 1, 0}, 0);
  CAR::find_symmetric_pairs(scene.soup.points, triangles, plane, 0.002, false);
  const auto pairs = CAR::symmetric_surface_pairs(scene.soup.points, triangles, plane);
  const CAR::Vec3 scale{1.5, 1.5, 1};
  auto resizer_with = [&](int iterations, bool symmetric) {
    CAR::Resizing_options options;
    options.protective_mesh.target_tets = 8000;
    options.solver.iterations = iterations;
    // one contrast for both: the iterations bulge the model in z, whose
    // extent a retry at a lower contrast would meet, leaving the symmetry
    // term little to do (0.0028 -> 0.0026 at contrast 10)
    options.retries = 0;
    if (symmetric) options.symmetries = {plane};
    return CAR::Model_resizer(scene.soup.points, triangles, importance, options);
  };
  auto residual_of = [&](int iterations, bool symmetric) {
    return CAR::symmetry_residual(resizer_with(iterations, symmetric).resize(scale).points,
                                  triangles, plane, pairs);
  };
  // (two resizers of one input can differ: Mesh_3 is not deterministic)
  EXPECT_EQ(resizer_with(1, true).symmetry_uses(),
            std::vector<CAR::Symmetry_use>{CAR::Symmetry_use::left_out});
  const double without = residual_of(5, false), with = residual_of(5, true);
  std::cout << "turned barbell 1.5 1.5 1, 5 iterations, residual / diagonal: " << without
            << " without, " << with << " with its plane\n";
  EXPECT_LT(with, 0.7 * without);  // 0.0140 -> 0.0069 (0.0082 -> 0.0045 when written)
}

}  // namespace
