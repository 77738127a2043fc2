// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Column j of the matrix holds what the terms that involve vertex j add:
// the content term of each tetrahedron around j, and the smoothness of
// each pair of face-adjacent tetrahedra one of which holds j. Gathering a
// column at a time needs no triplets and no global sort, and the columns
// are independent: on 47k tetrahedra the solver setup besides the
// factorisation went from 0.26 to 0.11 s (bench/RESULTS.md, "Assembly").
#include <CGAL/Content_aware_resizing_3/internal/deformation_energy.h>
#include <CGAL/Content_aware_resizing_3/internal/eigen_conversions.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Dense>

#include <algorithm>
#include <utility>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

Tet_gradients tet_gradients(const Protective_mesh& mesh, const std::array<std::size_t, 4>& t) {
  Eigen::Matrix3d D;
  for (int k = 0; k < 3; ++k) D.col(k) = vec(mesh.points[t[k + 1]]) - vec(mesh.points[t[0]]);
  const Eigen::Matrix3d Dinv = D.inverse();
  Tet_gradients g;
  g.volume = D.determinant() / 6.0;
  for (int k = 0; k < 3; ++k) g.grad[k + 1] = Dinv.row(k).transpose();
  g.grad[0] = -(g.grad[1] + g.grad[2] + g.grad[3]);
  return g;
}

Vertex_tetrahedra vertex_tetrahedra(const std::vector<std::array<std::size_t, 4>>& tets,
                                    std::size_t vertices) {
  Vertex_tetrahedra r;
  r.first.assign(vertices + 1, 0);
  for (const auto& t : tets)
    for (std::size_t v : t) ++r.first[v + 1];
  for (std::size_t v = 0; v < vertices; ++v) r.first[v + 1] += r.first[v];
  r.around.resize(r.first[vertices]);
  std::vector<std::size_t> next(r.first.begin(), r.first.end() - 1);
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k) r.around[next[tets[t][std::size_t(k)]]++] = {t, k};
  return r;
}

namespace {

using Column = std::vector<std::pair<int, double>>;

// Adds to `column` (vertex j's) a row's value, through `slot`: each
// vertex's place in the column, -1 where it has none yet.
struct Column_builder {
  std::vector<int> slot;
  Column column;
  void add(std::size_t row, double value) {
    int& s = slot[row];
    if (s < 0) {
      s = int(column.size());
      column.emplace_back(int(row), value);
    } else {
      column[std::size_t(s)].second += value;
    }
  }
  Column take() {
    for (const auto& entry : column) slot[std::size_t(entry.first)] = -1;
    std::sort(column.begin(), column.end());
    return std::exchange(column, Column());
  }
};

}  // namespace

Eigen::SparseMatrix<double> content_and_smoothness_matrix(
    const Protective_mesh& mesh, const std::vector<std::array<std::int64_t, 4>>& neighbors,
    const std::vector<Tet_gradients>& g, const std::vector<double>& content_weight,
    const std::vector<double>& smoothness_weight, double lambda) {
  const std::size_t n = mesh.points.size();
  const auto& tets = mesh.tets;
  const auto [first, around] = vertex_tetrahedra(tets, n);
  auto slot_in = [&](std::size_t t, std::size_t v) {
    const auto& q = tets[t];
    return int(std::find(q.begin(), q.end(), v) - q.begin());  // 4: not there
  };

  std::vector<Column> columns(n);
  tbb::enumerable_thread_specific<Column_builder> builders(
      [n] { return Column_builder{std::vector<int>(n, -1), Column()}; });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& range) {
    Column_builder& b = builders.local();
    for (std::size_t j = range.begin(); j != range.end(); ++j) {
      for (std::size_t a = first[j]; a < first[j + 1]; ++a) {
        const auto [t, k] = around[a];
        const Eigen::Vector3d& gj = g[t].grad[std::size_t(k)];
        if (content_weight[t] != 0)
          for (int i = 0; i < 4; ++i)
            b.add(tets[t][std::size_t(i)], content_weight[t] * g[t].grad[std::size_t(i)].dot(gj));
        if (lambda == 0) continue;
        for (std::int64_t n_u : neighbors[t]) {
          if (n_u < 0) continue;
          const std::size_t u = std::size_t(n_u);
          const int k_u = slot_in(u, j);
          if (k_u < 4 && u < t) continue;  // j in both: the pair is gathered from u
          // grad_t x - grad_u x = sum over the five vertices of x_v (grad_t,v - grad_u,v)
          const double w = lambda * 0.25 * (smoothness_weight[t] + smoothness_weight[u]) *
                           (g[t].volume + g[u].volume);
          const Eigen::Vector3d a_j = gj - (k_u < 4 ? g[u].grad[std::size_t(k_u)]
                                                    : Eigen::Vector3d::Zero().eval());
          for (int i = 0; i < 4; ++i) {
            const std::size_t v = tets[t][std::size_t(i)];
            const int i_u = slot_in(u, v);
            const Eigen::Vector3d a_v =
                g[t].grad[std::size_t(i)] -
                (i_u < 4 ? g[u].grad[std::size_t(i_u)] : Eigen::Vector3d::Zero().eval());
            b.add(v, w * a_v.dot(a_j));
          }
          for (int i = 0; i < 4; ++i)  // u's vertex across the shared face
            if (slot_in(t, tets[u][std::size_t(i)]) == 4)
              b.add(tets[u][std::size_t(i)], w * -g[u].grad[std::size_t(i)].dot(a_j));
        }
      }
      columns[j] = b.take();
    }
  });

  Eigen::SparseMatrix<double> A{Eigen::Index(n), Eigen::Index(n)};
  std::size_t nonzeros = 0;
  for (const Column& c : columns) nonzeros += c.size();
  A.resizeNonZeros(Eigen::Index(nonzeros));
  std::size_t at = 0;
  for (std::size_t j = 0; j < n; ++j) {
    A.outerIndexPtr()[j] = int(at);
    for (const auto& [row, value] : columns[j]) {
      A.innerIndexPtr()[at] = row;
      A.valuePtr()[at] = value;
      ++at;
    }
    Column().swap(columns[j]);
  }
  A.outerIndexPtr()[n] = int(at);
  return A;
}

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL
