// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Times detect_symmetries() per stage on a model file or a synthetic scene
// and prints the relations it finds.
//
//   bench_symmetry <model.off|barbell|car|table_vase> [repeats=5] [subdivisions=0]
//
// `subdivisions` midpoint-subdivides the model that many times (4x the faces
// each time) first, to time a larger model of the same shape.
//
// It also compares the detected reflection of largest support with a plane
// found without the detection's voting: each principal axis of the vertices
// through their centroid, refined by reflection ICP (find_symmetric_pairs()
// with refitting), the one with the largest support kept.

#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "median.h"

namespace CAR = CGAL::Content_aware_resizing_3;
using car3_bench::median;
using Triangles = std::vector<std::array<std::size_t, 3>>;

namespace {

// each triangle cut into four at its edge midpoints, shared between neighbours
void midpoint_subdivide(std::vector<CAR::Vec3>& points, Triangles& triangles) {
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoint;
  auto middle = [&](std::size_t a, std::size_t b) {
    const auto key = std::minmax(a, b);
    const auto found = midpoint.find(key);
    if (found != midpoint.end()) return found->second;
    CAR::Vec3 m;
    for (int k = 0; k < 3; ++k) m[k] = 0.5 * (points[a][k] + points[b][k]);
    points.push_back(m);
    midpoint[key] = points.size() - 1;
    return points.size() - 1;
  };
  Triangles finer;
  for (const auto& [a, b, c] : triangles) {
    const std::size_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
    finer.push_back({a, ab, ca});
    finer.push_back({ab, b, bc});
    finer.push_back({ca, bc, c});
    finer.push_back({ab, bc, ca});
  }
  triangles = std::move(finer);
}

void print_relation(const CAR::Symmetry_relation& r, double diagonal) {
  if (r.type == CAR::Symmetry_type::reflection) {
    std::printf("  reflection  normal (%+.5f %+.5f %+.5f) offset %+.5f", r.normal[0], r.normal[1],
                r.normal[2], r.offset);
  } else {
    const auto& R = r.rotation;
    const double angle =
        std::acos(std::clamp((R[0][0] + R[1][1] + R[2][2] - 1) / 2, -1.0, 1.0)) * 180 / M_PI;
    // the axis: the eigenvector of R - R^T, up to sign
    const CAR::Vec3 axis{R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]};
    const double norm = std::hypot(axis[0], axis[1], axis[2]);
    std::printf("  rigid       rotation %7.3f deg", angle);
    if (norm > 1e-9)
      std::printf(" about (%+.3f %+.3f %+.3f)", axis[0] / norm, axis[1] / norm, axis[2] / norm);
    std::printf("  translation (%+.5f %+.5f %+.5f)", r.translation[0], r.translation[1],
                r.translation[2]);
  }
  std::printf("  support %zu vertices, %zu pairs, residual %.2e of diagonal\n", r.support.size(),
              r.pairs.size(), CAR::symmetry_residual(r, r.pairs) / diagonal);
}

// the principal-axis planes refined by reflection ICP; the best supported
CAR::Symmetry_relation independent_plane(const std::vector<CAR::Vec3>& points,
                                         const Triangles& triangles) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += Eigen::Vector3d(p[0], p[1], p[2]);
  centroid /= double(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - centroid;
    scatter += d * d.transpose();
  }
  const Eigen::Matrix3d axes =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors();
  CAR::Symmetry_relation best;
  for (int a = 0; a < 3; ++a) {
    CAR::Symmetry_relation plane;
    plane.normal = {axes(0, a), axes(1, a), axes(2, a)};
    plane.offset = axes.col(a).dot(centroid);
    CAR::find_symmetric_pairs(points, triangles, plane, 0.01, true, 2000);
    if (plane.support.size() > best.support.size()) best = plane;
  }
  return best;
}

void compare_planes(const std::vector<CAR::Symmetry_relation>& relations,
                    const std::vector<CAR::Vec3>& points, const Triangles& triangles,
                    double diagonal) {
  const auto detected = std::find_if(relations.begin(), relations.end(), [](const auto& r) {
    return r.type == CAR::Symmetry_type::reflection;
  });
  const CAR::Symmetry_relation independent = independent_plane(points, triangles);
  std::printf("independent plane: normal (%+.5f %+.5f %+.5f) offset %+.5f, support %zu vertices\n",
              independent.normal[0], independent.normal[1], independent.normal[2],
              independent.offset, independent.support.size());
  if (detected == relations.end()) {
    std::printf("no reflection detected\n");
    return;
  }
  const auto& n = detected->normal;
  const auto& m = independent.normal;
  const double cosine = n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
  const double sign = cosine < 0 ? -1 : 1;
  std::printf(
      "detected plane of largest support vs independent: angle %.4f deg, offset %.2e of diagonal\n",
      std::acos(std::min(1.0, sign * cosine)) * 180 / M_PI,
      std::abs(detected->offset - sign * independent.offset) / diagonal);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0]
              << " <model|barbell|car|table_vase> [repeats] [subdivisions]\n";
    return EXIT_FAILURE;
  }
  const std::string input = argv[1];
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const int subdivisions = argc > 3 ? std::max(0, std::atoi(argv[3])) : 0;
  try {
    const std::vector<std::string> scenes = CAR::scene_names();
    const CAR::Polygon_soup soup = std::find(scenes.begin(), scenes.end(), input) != scenes.end()
                                       ? CAR::make_scene(input).soup
                                       : CAR::read_model(input);
    std::size_t components = 0;
    CAR::connected_components(soup, &components);
    std::vector<CAR::Vec3> points = soup.points;
    Triangles triangles = CAR::triangulate_polygons(soup).triangles;
    for (int i = 0; i < subdivisions; ++i) midpoint_subdivide(points, triangles);
    const double diagonal = CAR::bounding_box(points).diagonal();
    std::printf("%s: %zu faces, %zu vertices, %zu components\n", input.c_str(), triangles.size(),
                points.size(), components);

    std::vector<double> curvature, sampling, voting, clustering, verification, refinement, total;
    std::vector<CAR::Symmetry_relation> relations;
    for (int run = 0; run < repeats; ++run) {
      CAR::Symmetry_detection_timings t;
      const auto start = std::chrono::steady_clock::now();
      relations = CAR::detect_symmetries(points, triangles, {}, &t);
      total.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      curvature.push_back(t.curvature);
      sampling.push_back(t.sampling);
      voting.push_back(t.voting);
      clustering.push_back(t.clustering);
      verification.push_back(t.verification);
      refinement.push_back(t.refinement);
    }
    std::printf(
        "median of %d runs (s): total %.3f | curvature %.3f, sampling/pruning %.3f, "
        "pairing/voting %.3f, clustering %.3f, verification %.3f, refinement %.3f\n",
        repeats, median(total), median(curvature), median(sampling), median(voting),
        median(clustering), median(verification), median(refinement));
    std::printf("%zu relations (diagonal %.5f):\n", relations.size(), diagonal);
    for (const auto& r : relations) print_relation(r, diagonal);
    compare_planes(relations, points, triangles, diagonal);
  } catch (const CAR::Input_error& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  return EXIT_SUCCESS;
}
