// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/embedding.h>
#include <CGAL/Content_aware_resizing_3/internal/deformation_energy.h>

#include <gtest/gtest.h>

#include <random>

namespace CAR = CGAL::Content_aware_resizing_3;

// The gathered matrix against the energy it stands for, term by term, on a
// real mesh with random weights and random coordinates.
TEST(DeformationEnergy, TheMatrixIsTheEnergyItsTermsAddUpTo) {
  CAR::Protective_mesh_options options;
  options.target_tets = 3000;
  const CAR::Axis_box cube{{0, 0, 0}, {1, 2, 1.5}};
  const CAR::Protective_mesh mesh = CAR::make_protective_mesh(
      cube, cube.diagonal(), {{0.3, 0.5, 0.4}, {0.7, 1.5, 1.0}}, {1.0, 0.0}, options);
  const auto neighbors = CAR::tet_neighbors(mesh.tets);
  std::vector<CAR::internal::Tet_gradients> g;
  for (const auto& t : mesh.tets) g.push_back(CAR::internal::tet_gradients(mesh, t));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> weight(1, 1000), coordinate(-1, 1);
  std::vector<double> content(mesh.tets.size()), smoothness(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    content[t] = t % 5 == 0 ? 0 : weight(random) * g[t].volume;  // some without content
    smoothness[t] = weight(random);
  }
  const double lambda = 0.05;
  const Eigen::SparseMatrix<double> A =
      CAR::internal::content_and_smoothness_matrix(mesh, neighbors, g, content, smoothness, lambda);
  ASSERT_EQ(A.rows(), Eigen::Index(mesh.points.size()));
  EXPECT_LT((Eigen::SparseMatrix<double>(A.transpose()) - A).norm(), 1e-12 * A.norm());

  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd x(A.rows());
    for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = coordinate(random);
    auto gradient = [&](std::size_t t) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < 4; ++k) d += x(Eigen::Index(mesh.tets[t][k])) * g[t].grad[k];
      return d;
    };
    double energy = 0;
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      energy += content[t] * gradient(t).squaredNorm();
      for (std::int64_t u : neighbors[t])
        if (u > std::int64_t(t))
          energy += lambda * 0.25 * (smoothness[t] + smoothness[std::size_t(u)]) *
                    (g[t].volume + g[std::size_t(u)].volume) *
                    (gradient(t) - gradient(std::size_t(u))).squaredNorm();
    }
    EXPECT_NEAR(x.dot(A * x), energy, 1e-10 * energy) << "trial " << trial;
  }
}
