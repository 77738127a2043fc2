// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/embedding.h>
#include <CGAL/Content_aware_resizing_3/importance_transfer.h>
#include <CGAL/Content_aware_resizing_3/protective_mesh.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

// The barbell with its spheres marked, meshed once for every test here.
class Barbell_mesh : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene = new CAR::Scene(CAR::make_barbell());
    importance = new std::vector<double>(scene->soup.points.size(), 0.0);
    for (std::size_t v : scene->important_vertices()) (*importance)[v] = 1;
    model_box = CAR::bounding_box(scene->soup.points);
    CAR::Protective_mesh_options options;
    options.target_tets = 20000;
    mesh = new CAR::Protective_mesh(CAR::make_protective_mesh(
        model_box.enlarged(options.margin), model_box.diagonal(), scene->soup.points, *importance,
        options));
  }
  static void TearDownTestSuite() {
    delete mesh;
    delete importance;
    delete scene;
  }
  static CAR::Scene* scene;
  static std::vector<double>* importance;
  static CAR::Protective_mesh* mesh;
  static CAR::Axis_box model_box;
};
CAR::Scene* Barbell_mesh::scene = nullptr;
std::vector<double>* Barbell_mesh::importance = nullptr;
CAR::Protective_mesh* Barbell_mesh::mesh = nullptr;
CAR::Axis_box Barbell_mesh::model_box;

}  // namespace

TEST_F(Barbell_mesh, FillsTheBoxWithPositiveTetsNearTheRequestedCount) {
  double volume = 0;
  for (const auto& t : mesh->tets) {
    const double v = CAR::signed_volume(mesh->points[t[0]], mesh->points[t[1]], mesh->points[t[2]],
                                        mesh->points[t[3]]);
    EXPECT_GT(v, 0);
    volume += v;
  }
  const CAR::Axis_box& b = mesh->box;
  EXPECT_NEAR(volume, b.extent(0) * b.extent(1) * b.extent(2), 1e-9 * volume);
  EXPECT_GT(mesh->tets.size(), 15000u);
  EXPECT_LT(mesh->tets.size(), 25000u);
  EXPECT_GT(mesh->min_dihedral_deg, 5);  // perturb + exude leave no slivers
}

TEST_F(Barbell_mesh, BoundaryFacesLieExactlyOnBoxFaces) {
  const auto neighbors = CAR::tet_neighbors(mesh->tets);
  std::size_t boundary = 0;
  for (std::size_t t = 0; t < mesh->tets.size(); ++t)
    for (int side = 0; side < 4; ++side) {
      if (neighbors[t][side] >= 0) continue;
      ++boundary;
      unsigned common = 0xff;
      for (int k = 1; k < 4; ++k) common &= mesh->box_faces[mesh->tets[t][(side + k) % 4]];
      ASSERT_NE(common, 0u) << "boundary face of tet " << t << " is on no box face";
    }
  EXPECT_GT(boundary, 0u);
  for (std::size_t v = 0; v < mesh->points.size(); ++v)
    for (int a = 0; a < 3; ++a) {
      if (mesh->on_min_face(v, a)) EXPECT_EQ(mesh->points[v][a], mesh->box.min[a]);
      if (mesh->on_max_face(v, a)) EXPECT_EQ(mesh->points[v][a], mesh->box.max[a]);
      EXPECT_GE(mesh->points[v][a], mesh->box.min[a]);
      EXPECT_LE(mesh->points[v][a], mesh->box.max[a]);
    }
}

TEST_F(Barbell_mesh, IsFinerAroundImportantParts) {
  // mean edge length of tets touching the spheres vs. those far from the model
  auto mean_edge = [&](std::size_t t) {
    const auto& q = mesh->tets[t];
    double s = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const auto &a = mesh->points[q[i]], &b = mesh->points[q[j]];
        s += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) / 6;
      }
    return s;
  };
  double near_sum = 0, far_sum = 0;
  std::size_t near_count = 0, far_count = 0;
  for (std::size_t t = 0; t < mesh->tets.size(); ++t) {
    CAR::Vec3 c{0, 0, 0};
    for (std::size_t v : mesh->tets[t])
      for (int a = 0; a < 3; ++a) c[a] += 0.25 * mesh->points[v][a];
    const double to_sphere = std::min(std::hypot(c[0] - 1, c[1], c[2] - 0.45),
                                      std::hypot(c[0] + 1, c[1], c[2] - 0.45));
    if (std::abs(to_sphere - 0.35) < 0.05) near_sum += mean_edge(t), ++near_count;
    if (c[2] > 1.0) far_sum += mean_edge(t), ++far_count;  // above everything
  }
  ASSERT_GT(near_count, 0u);
  ASSERT_GT(far_count, 0u);
  EXPECT_LT(near_sum / near_count, 0.6 * far_sum / far_count);
}

TEST_F(Barbell_mesh, EmbeddingReproducesEveryPoint) {
  const auto neighbors = CAR::tet_neighbors(mesh->tets);
  std::vector<CAR::Vec3> points = scene->soup.points;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 2000; ++i)  // random points anywhere, box faces included
    points.push_back({mesh->box.min[0] + u(random) * mesh->box.extent(0),
                      mesh->box.min[1] + u(random) * mesh->box.extent(1),
                      i % 10 ? mesh->box.min[2] + u(random) * mesh->box.extent(2) : mesh->box.max[2]});
  const CAR::Embedding e = CAR::embed_points(*mesh, neighbors, points);
  const auto back = e.interpolate(*mesh, mesh->points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 4; ++k) EXPECT_GE(e.weights[i][k], 0);
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(back[i][a], points[i][a], 1e-12 * mesh->box.diagonal());
  }
  // the sparse matrix form agrees
  const auto B = e.matrix(*mesh);
  Eigen::VectorXd x(Eigen::Index(mesh->points.size()));
  for (std::size_t v = 0; v < mesh->points.size(); ++v) x(Eigen::Index(v)) = mesh->points[v][0];
  const Eigen::VectorXd bx = B * x;
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(bx(Eigen::Index(i)), points[i][0], 1e-12);
}

TEST_F(Barbell_mesh, ImportanceReachesTheTetsAroundImportantParts) {
  const auto neighbors = CAR::tet_neighbors(mesh->tets);
  const auto samples = CAR::sample_importance(scene->soup, *importance, 0.01 * model_box.diagonal());
  const auto e = CAR::embed_points(*mesh, neighbors, samples.points);
  const auto mesh_importance = CAR::transfer_importance(*mesh, e, samples.importance);
  for (std::size_t v : scene->important_vertices())
    for (std::size_t w : mesh->tets[e.tet[v]]) EXPECT_EQ(mesh_importance[w], 1.0);
  std::size_t marked = 0;
  for (double w : mesh_importance) marked += w > 0;
  EXPECT_LT(marked, mesh->points.size() / 2);  // most of the space stays unimportant
}

// A sample on a large face takes the barycentric mean of its corners'
// importance, which rounding put at 1 + 2e-16 on 812 of the barbell's 102k
// samples when every vertex had 1: the mesh importance then left [0,1], and
// a resizer refused the space it had prepared itself (car_resize --cache,
// and random scene 18 with the space built beside the detection).
TEST(SampleImportance, StaysInTheUnitInterval) {
  for (const char* name : {"barbell", "table_vase", "car"}) {
    const CAR::Scene scene = CAR::make_scene(name);
    const std::vector<double> important(scene.soup.points.size(), 1.0);
    for (double spacing : {0.01, 0.02}) {
      const CAR::Importance_samples s = CAR::sample_importance(scene.soup, important, spacing);
      EXPECT_GT(s.points.size(), 10 * scene.soup.points.size()) << name;
      for (double w : s.importance) {
        ASSERT_LE(w, 1.0) << name << " at spacing " << spacing;
        ASSERT_GE(w, 1.0 - 1e-15) << name << " at spacing " << spacing;
      }
    }
  }
}

// A grading below 0 would shrink the elements away from the model (and the
// sizing's search bound with them): refused, like the other bad options.
TEST(ProtectiveMeshOptions, BadOptionsAreInputErrors) {
  const CAR::Axis_box box{{{-1, -1, -1}}, {{1, 1, 1}}};
  const std::vector<CAR::Vec3> samples{{{0, 0, 0}}};
  for (double grading : {-0.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    CAR::Protective_mesh_options options;
    options.target_tets = 300;
    options.grading = grading;
    EXPECT_THROW(CAR::make_protective_mesh(box, box.diagonal(), samples, {1.0}, options),
                 CAR::Input_error);
  }
  CAR::Protective_mesh_options options;
  options.target_tets = 300;
  options.grading = 0;  // uniform sizes within each class
  EXPECT_GT(CAR::make_protective_mesh(box, box.diagonal(), samples, {1.0}, options).tets.size(),
            100u);
  options.refinement = 0.5;
  EXPECT_THROW(CAR::make_protective_mesh(box, box.diagonal(), samples, {1.0}, options),
               CAR::Input_error);
}
