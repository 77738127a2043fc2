// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/internal/concurrently.h>
#include <CGAL/Content_aware_resizing_3/internal/nearest_point_tree.h>
#include <CGAL/Content_aware_resizing_3/internal/plain_off.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <CGAL/Content_aware_resizing_3/surface_geometry.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <thread>
#include <tuple>

#include "cgal_sample_data.h"

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {
std::string temporary_path(const std::string& name) {
  std::filesystem::create_directories(CAR3_TEST_TMP_DIR);
  return std::string(CAR3_TEST_TMP_DIR) + "/" + name;
}

// the file as CGAL's own reader gives it, the reference read_model() keeps to
CAR::Polygon_soup cgal_reading(const std::string& path) {
  std::vector<CGAL::Simple_cartesian<double>::Point_3> points;
  CAR::Polygon_soup soup;
  EXPECT_TRUE(CGAL::IO::read_polygon_soup(path, points, soup.polygons)) << path;
  for (const auto& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
  return soup;
}

// the same points, bit for bit (the sign of a zero too), and the same polygons
void expect_identical(const CAR::Polygon_soup& a, const CAR::Polygon_soup& b,
                      const std::string& what) {
  ASSERT_EQ(a.points.size(), b.points.size()) << what;
  EXPECT_EQ(a.polygons, b.polygons) << what;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    for (int c = 0; c < 3; ++c)
      ASSERT_TRUE(a.points[i][c] == b.points[i][c] &&
                  std::signbit(a.points[i][c]) == std::signbit(b.points[i][c]))
          << what << ": vertex " << i << " coordinate " << c;
}
}  // namespace

TEST(Geometry, ComponentsAreNumberedByDecreasingSize) {
  CAR::Polygon_soup soup = CAR::make_box({{0, 0, 0}, {1, 1, 1}});  // 8 vertices
  CAR::append(soup, CAR::make_icosphere({5, 0, 0}, 1, 1));         // 42 vertices
  std::size_t count = 0;
  const auto component = CAR::connected_components(soup, &count);
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(component[0], 1u);  // the box is the smaller
  EXPECT_EQ(component[8], 0u);
}

TEST(Geometry, BoxScalingKeepsTheCentre) {
  const CAR::Axis_box b{{0, 0, 0}, {2, 4, 6}};
  const CAR::Axis_box s = b.scaled({1.5, 1, 0.5});
  EXPECT_DOUBLE_EQ(s.extent(0), 3);
  EXPECT_DOUBLE_EQ(s.extent(2), 3);
  EXPECT_DOUBLE_EQ(s.center(1), 2);
  const CAR::Axis_box e = b.enlarged(0.1);
  EXPECT_NEAR(e.extent(0), 2 + 0.2 * b.diagonal(), 1e-12);
}

TEST(ModelIo, EveryFormatRoundTripsVerticesAndFacesExactly) {
  const CAR::Scene scene = CAR::make_table_with_vase();
  for (const std::string ext : {".off", ".obj", ".ply", ".stl"}) {
    const std::string path = temporary_path("roundtrip" + ext);
    CAR::write_model(path, scene.soup);
    const CAR::Polygon_soup back = CAR::read_model(path);
    if (ext == ".stl") {  // STL stores no shared vertices: faces come back as coordinates
      EXPECT_EQ(back.polygons.size(), scene.soup.polygons.size()) << ext;
      continue;
    }
    ASSERT_EQ(back.points.size(), scene.soup.points.size()) << ext;
    EXPECT_EQ(back.polygons, scene.soup.polygons) << ext;
    for (std::size_t i = 0; i < back.points.size(); ++i)
      for (int a = 0; a < 3; ++a) EXPECT_EQ(back.points[i][a], scene.soup.points[i][a]) << ext;
  }
}

// read_model() parses plain ASCII OFF itself and leaves every other file to
// CGAL: whichever path a file takes, it must read what CGAL reads. The bool:
// whether the fast path takes the file.
TEST(ModelIo, OffIsReadExactlyAsCgalReadsIt) {
  const std::string dense = "12345.678901234567890123 -0.0 4.9406564584124654e-324";
  const std::vector<std::tuple<std::string, std::string, bool>> files{
      {"plain", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n", true},
      {"blank_lines_crlf_tabs",
       "OFF\r\n\r\n4 2 6\r\n\n0\t0 0\r\n1e0 .5 -2.5e-3\r\n0 1. 0\r\n\n0 0 1\n"
       "3 0 1 2\r\n3\t0 2 3  \n\n\n",
       true},
      {"exponents_and_digits",
       "OFF\n4 1 0\n" + dense + "\n1.7976931348623157e308 1e-300 "
       "0.1000000000000000055511151231257827\n0 1 0\n2 2 2\n4 0 1 2 3",  // no final newline
       true},
      {"quad_and_pentagon",
       "OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 1.5 0\n-1 0.5 0\n4 0 1 2 3\n5 0 3 4 2 1\n",
       true},
      {"comment", "OFF\n# a comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", false},
      {"face_colour", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n", false},
      {"plus_sign", "OFF\n3 1 0\n0 0 +1\n1 0 0\n0 1 0\n3 0 1 2\n", false},
      {"counts_beside_keyword", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", false},
      {"colour_keyword",
       "COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n", false},
  };
  for (const auto& [name, text, fast] : files) {
    EXPECT_EQ(CAR::internal::read_plain_off_text(text).has_value(), fast) << name;
    const std::string path = temporary_path("cgal_reads_" + name + ".off");
    std::ofstream(path, std::ios::binary) << text;
    expect_identical(CAR::read_model(path), cgal_reading(path), name);
  }
  // counts CGAL reads into int: larger ones go to its reader, which refuses them
  const std::string huge_edges = temporary_path("huge_edge_count.off");
  std::ofstream(huge_edges) << "OFF\n3 1 3000000000\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_THROW(CAR::read_model(huge_edges), CAR::Input_error);
  // and real models nobody here made: every plain OFF file of CGAL's sample
  // data that read_model() accepts (CGAL's own reader misreads some COFF
  // files, which read_model() reads as plain OFF: FuzzRegressions)
  const std::string folder = car3_test::extract_cgal_sample_meshes("*.off", "cgal_data_off");
  int compared = 0, fast = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string path = entry.path().string();
    std::ifstream in(path);
    std::string keyword;
    while (in >> keyword && keyword[0] == '#') std::getline(in, keyword);
    if (keyword != "OFF") continue;
    CAR::Polygon_soup ours;
    try {
      ours = CAR::read_model(path);
    } catch (const CAR::Input_error&) {
      continue;  // refused (degenerate or malformed): no reading to compare
    }
    expect_identical(ours, cgal_reading(path), path);
    ++compared;
    std::ifstream file(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    fast += CAR::internal::read_plain_off_text(text).has_value();
  }
  EXPECT_GE(compared, 100);
  EXPECT_GE(fast, compared / 2);  // the fast path is the common one
}

// the OFF writer's shortest forms read back bit for bit, in CGAL's reader
// too; 50k points make a file of several of the pieces it writes in
TEST(ModelIo, OffCoordinatesReadBackBitForBit) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-1070, 1020);
  CAR::Polygon_soup soup;
  for (int i = 0; i < 50000; ++i)
    soup.points.push_back({std::ldexp(mantissa(random), exponent(random)),
                           mantissa(random), std::ldexp(mantissa(random), exponent(random) / 20)});
  soup.points.push_back({-0.0, std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::max()});
  soup.points.push_back({0.1, -std::numeric_limits<double>::min(), 1.0 / 3});
  for (std::size_t i = 0; i + 4 < soup.points.size(); i += 5)
    soup.polygons.push_back(i % 2 ? std::vector<std::size_t>{i, i + 1, i + 2}
                                  : std::vector<std::size_t>{i, i + 1, i + 2, i + 3, i + 4});
  soup.polygons.push_back({0, 1, soup.points.size() - 1});
  const std::string path = temporary_path("shortest.off");
  CAR::write_model(path, soup);
  ASSERT_GT(std::filesystem::file_size(path), 3u << 20);
  expect_identical(cgal_reading(path), soup, "CGAL's reader");
  expect_identical(CAR::read_model(path), soup, "read_model");
}

TEST(ModelIo, BadFilesAreInputErrors) {
  EXPECT_THROW(CAR::read_model(temporary_path("missing.off")), CAR::Input_error);
  EXPECT_THROW(CAR::read_model(temporary_path("model.xyz")), CAR::Input_error);
  const std::string empty = temporary_path("empty.off");
  std::ofstream(empty).close();
  EXPECT_THROW(CAR::read_model(empty), CAR::Input_error);
  const std::string nan = temporary_path("nan.off");
  std::ofstream(nan) << "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n";
  EXPECT_THROW(CAR::read_model(nan), CAR::Input_error);
  const std::string bad_index = temporary_path("bad_index.off");
  std::ofstream(bad_index) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  EXPECT_THROW(CAR::read_model(bad_index), CAR::Input_error);
  const std::string flat = temporary_path("degenerate.off");
  std::ofstream(flat) << "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n";
  EXPECT_THROW(CAR::read_model(flat), CAR::Input_error);
}

TEST(ModelIo, FailedWriteLeavesNoFile) {
  const CAR::Scene scene = CAR::make_barbell();
  EXPECT_THROW(CAR::write_model(temporary_path("no/such/folder/out.off"), scene.soup),
               CAR::Input_error);
  EXPECT_THROW(CAR::write_model(temporary_path("out.xyz"), scene.soup), CAR::Input_error);
  EXPECT_FALSE(std::filesystem::exists(temporary_path("out.xyz")));
}

TEST(Quality, AnisotropyOfKnownMaps) {
  const CAR::Polygon_soup sphere = CAR::make_icosphere({0, 0, 0}, 1, 2);
  const auto faces = CAR::triangulate_polygons(sphere);
  std::vector<CAR::Vec3> similar = sphere.points;
  for (auto& p : similar) p = {2 * p[1] + 1, -2 * p[0], 2 * p[2] - 3};  // rotation x scale + shift
  for (double a : CAR::face_anisotropy(sphere.points, similar, faces.triangles))
    EXPECT_NEAR(a, 0, 1e-12);
  // a stretch by 2 along x: faces facing x are unaffected, faces along x get 1
  const auto stretched = CAR::naive_scaling(sphere.points, {2, 1, 1});
  const auto a = CAR::face_anisotropy(sphere.points, stretched, faces.triangles);
  const auto all = std::vector<bool>(faces.triangles.size(), true);
  const auto s = CAR::summarize_anisotropy(sphere.points, faces.triangles, a, all);
  EXPECT_GT(s.mean, 0.3);
  EXPECT_LE(s.max, 1 + 1e-12);
  EXPECT_EQ(CAR::flipped_faces(stretched, stretched, faces.triangles), 0u);
  // mirroring x turns normal n into (nx, -ny, -nz): faces with nx^2 < ny^2 + nz^2 flip
  std::vector<CAR::Vec3> mirrored = stretched;
  for (auto& p : mirrored) p[0] = -p[0];
  std::size_t expected = 0;
  for (const auto& f : faces.triangles) {
    const auto &a = stretched[f[0]], &b = stretched[f[1]], &c = stretched[f[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    expected += n[0] * n[0] < n[1] * n[1] + n[2] * n[2];
  }
  EXPECT_GT(expected, 0u);
  EXPECT_EQ(CAR::flipped_faces(stretched, mirrored, faces.triangles), expected);
}

// One counter against the naive scaling, many deformations: each count is
// that of the normals compared directly, the triangles it counts are the
// ones it was given, and the reference need not outlive it.
TEST(Quality, AFlippedFaceCounterCountsTheTurnedFacesOfEveryDeformation) {
  const CAR::Polygon_soup sphere = CAR::make_icosphere({0, 0, 0}, 1, 2);
  const auto triangles = CAR::triangulate_polygons(sphere).triangles;
  std::vector<std::array<std::size_t, 3>> every_other;
  for (std::size_t t = 0; t < triangles.size(); t += 2) every_other.push_back(triangles[t]);
  const CAR::Vec3 scale{1.5, 1, 1.2};
  const auto reference = CAR::naive_scaling(sphere.points, scale);
  const CAR::Flipped_face_counter counter(CAR::naive_scaling(sphere.points, scale), triangles);
  const CAR::Flipped_face_counter half(reference, every_other);
  const auto turned_faces = [&](const std::vector<CAR::Vec3>& after,
                                const std::vector<std::array<std::size_t, 3>>& faces) {
    const auto normal = [](const std::vector<CAR::Vec3>& p, const std::array<std::size_t, 3>& f) {
      const CAR::Vec3& a = p[f[0]];
      const CAR::Vec3& b = p[f[1]];
      const CAR::Vec3& c = p[f[2]];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      return std::array<double, 3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                   u[0] * v[1] - u[1] * v[0]};
    };
    std::size_t count = 0;
    for (const auto& f : faces) {
      const auto n = normal(reference, f), m = normal(after, f);
      count += n[0] * m[0] + n[1] * m[1] + n[2] * m[2] < 0;
    }
    return count;
  };
  std::size_t some_turned = 0;
  for (double angle : {0.0, 0.4, 1.2, 2.0, M_PI}) {
    // the reference turned about z: the faces whose normal turns past 90 degrees
    std::vector<CAR::Vec3> turned = reference;
    for (auto& p : turned)
      p = {std::cos(angle) * p[0] - std::sin(angle) * p[1],
           std::sin(angle) * p[0] + std::cos(angle) * p[1], p[2]};
    const std::size_t expected = turned_faces(turned, triangles);
    if (angle > 1.9) EXPECT_GT(expected, 0u) << "angle " << angle;
    if (angle < 1) EXPECT_EQ(expected, 0u) << "angle " << angle;
    EXPECT_EQ(counter.count(turned), expected) << "angle " << angle;
    EXPECT_EQ(CAR::flipped_faces(reference, turned, triangles), expected) << "angle " << angle;
    EXPECT_EQ(half.count(turned), turned_faces(turned, every_other)) << "angle " << angle;
    some_turned += expected;
  }
  EXPECT_GT(some_turned, 0u);
  const std::vector<std::array<std::size_t, 3>> none;
  EXPECT_EQ(CAR::Flipped_face_counter(reference, none).count(reference), 0u);
}

// A counter of the rest counts against the naive scaling of a target as
// one made of that scaling does: the scaled normals are the rest normals
// times the scale's cofactor. A mirror (a scale of -1) and strong
// stretches tell a wrong cofactor apart.
TEST(Quality, ACounterOfTheRestCountsAsOneOfTheNaiveScaling) {
  const CAR::Polygon_soup sphere = CAR::make_icosphere({0, 0, 0}, 1, 2);
  const auto triangles = CAR::triangulate_polygons(sphere).triangles;
  const CAR::Flipped_face_counter rest(sphere.points, triangles);
  std::size_t some_turned = 0, some_not = 0;
  for (const CAR::Vec3& scale :
       {CAR::Vec3{1.5, 1, 1.8}, CAR::Vec3{4, 1, 0.25}, CAR::Vec3{0.3, 3, 1}, CAR::Vec3{-1, 1, 1}}) {
    const auto naive = CAR::naive_scaling(sphere.points, scale);
    const CAR::Flipped_face_counter scaled(naive, triangles);
    for (double angle : {0.0, 0.7, 1.2, 2.0, M_PI}) {
      // the naive scaling turned about y, and about z
      std::vector<CAR::Vec3> about_y = naive, about_z = naive;
      const double c = std::cos(angle), s = std::sin(angle);
      for (auto& p : about_y) p = {c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]};
      for (auto& p : about_z) p = {c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]};
      for (const auto& turned : {about_y, about_z}) {
        const std::size_t expected = scaled.count(turned);
        EXPECT_EQ(rest.count(turned, scale), expected)
            << "scale " << scale[0] << " " << scale[1] << " " << scale[2] << ", angle " << angle;
        (expected > 0 ? some_turned : some_not) += 1;
      }
    }
    EXPECT_EQ(rest.count(naive, scale), 0u);
  }
  EXPECT_GT(some_turned, 10u);
  EXPECT_GT(some_not, 10u);
  EXPECT_EQ(rest.count(sphere.points, {1, 1, 1}), 0u);
}

TEST(Quality, PartShapeErrorIsZeroForSimilaritiesOnly) {
  const CAR::Polygon_soup sphere = CAR::make_icosphere({0, 0, 0}, 1, 2);
  std::vector<std::size_t> all(sphere.points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<CAR::Vec3> moved = sphere.points;
  for (auto& p : moved) p = {3 * p[0] + 1, 3 * p[1], 3 * p[2]};
  EXPECT_LT(CAR::part_shape_error(sphere.points, moved, all), 1e-12);
  EXPECT_GT(
      CAR::part_shape_error(sphere.points, CAR::naive_scaling(sphere.points, {1.5, 1, 1}), all),
      0.01);
}

TEST(Geometry, TriangleSamplesCoverSliversAtTheCostOfTheirLength) {
  // a sliver 1 long and 1e-6 wide at spacing 0.01: one strip of 100 cells,
  // not 100^2 pieces
  const CAR::Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0.5, 1e-6, 0};
  const double area = 0.5e-6;
  std::vector<CAR::Vec3> samples;
  double total = 0;
  CAR::for_each_triangle_sample(
      a, b, c, area, 0.01, true, [&](const CAR::Vec3& p, double w, const std::array<double, 3>& l) {
        samples.push_back(p);
        total += w;
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(p[k], l[0] * a[k] + l[1] * b[k] + l[2] * c[k], 1e-15);
        EXPECT_GE(std::min({l[0], l[1], l[2]}), 0);
      });
  // 50 cells on the strip's middle line, half the base long; 99 + 2 x 50
  // points on the edges
  EXPECT_EQ(samples.size(), 50u + 99u + 2 * 50u);
  EXPECT_NEAR(total, area, 1e-18);
  // every point of the sliver within the spacing of a sample or a corner
  std::vector<double> x{0, 1};
  for (const auto& p : samples) x.push_back(p[0]);
  std::sort(x.begin(), x.end());
  for (std::size_t k = 1; k < x.size(); ++k) EXPECT_LE(x[k] - x[k - 1], 0.01 + 1e-12);
  // the same samples whatever the order of the corners
  std::vector<CAR::Vec3> reordered;
  CAR::for_each_triangle_sample(
      c, a, b, area, 0.01, true,
      [&](const CAR::Vec3& p, double, const auto&) { reordered.push_back(p); });
  EXPECT_EQ(reordered, samples);
  // a fat triangle: cells of area about spacing^2, the weights exact
  total = 0;
  std::size_t count = 0;
  CAR::for_each_triangle_sample(
      a, b, CAR::Vec3{0.3, 0.8, 0.1}, 0.5 * std::hypot(0.8, 0.1), 0.05, false,
      [&](const CAR::Vec3&, double w, const auto&) { total += w, ++count; });
  EXPECT_NEAR(total, 0.5 * std::hypot(0.8, 0.1), 1e-12);
  EXPECT_GT(count, 100u);
  EXPECT_LT(count, 300u);
}

// Against brute force: clustered points with duplicates, a flat set (one
// extent zero, so that splits see equal coordinates), and queries inside,
// far outside and on the points; `bound` caps the answer and nothing else.
TEST(NearestPointTree, FindsTheNearestPointExactlyAndStopsAtTheBound) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<CAR::Vec3> clustered, flat;
  for (int i = 0; i < 3000; ++i) {
    const double s = i % 3 == 0 ? 1.0 : 0.05;  // two dense clusters in a sparse cloud
    const double c = i % 3 == 1 ? 0.5 : -0.5;
    clustered.push_back({c + s * unit(random), s * unit(random), s * unit(random)});
    if (i % 10 == 0) clustered.push_back(clustered.back());
    flat.push_back({unit(random), unit(random), 0.25});
  }
  for (const auto* points : {&clustered, &flat}) {
    const CAR::internal::Nearest_point_tree tree(*points);
    ASSERT_FALSE(tree.empty());
    for (int k = 0; k < 2000; ++k) {
      const double reach = k % 2 ? 1.0 : 4.0;
      CAR::Vec3 q{reach * unit(random), reach * unit(random), reach * unit(random)};
      if (k % 7 == 0) q = (*points)[std::size_t(k) % points->size()];
      double nearest = std::numeric_limits<double>::infinity();
      for (const CAR::Vec3& p : *points)
        nearest = std::min(nearest, std::pow(p[0] - q[0], 2) + std::pow(p[1] - q[1], 2) +
                                        std::pow(p[2] - q[2], 2));
      ASSERT_EQ(tree.squared_distance(q), nearest);
      const double bound = 0.01 * double(k % 50);
      ASSERT_EQ(tree.squared_distance(q, bound), std::min(nearest, bound));
    }
  }
  EXPECT_TRUE(CAR::internal::Nearest_point_tree({}).empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const CAR::internal::Nearest_point_tree finite({{nan, 0, 0}, {0, 0, 3}, {0, nan, 0}});
  EXPECT_EQ(finite.squared_distance({0, 0, 0}), 9.0);  // the points that are not numbers left out
  EXPECT_TRUE(CAR::internal::Nearest_point_tree({{nan, nan, nan}}).empty());
  const CAR::internal::Nearest_point_tree single({{1, 2, 3}});
  EXPECT_EQ(single.squared_distance({1, 2, 5}), 4.0);
}

// Both stages always run to the end, and of two errors the first stage's
// is the one thrown, as when they run one after the other.
TEST(Concurrently, RunsBothAndThrowsAsInSequence) {
  int done = 0;
  std::atomic<int> ran{0};
  CAR::internal::concurrently([&] { done += 1, ++ran; }, [&] { ++ran; });
  EXPECT_EQ(ran, 2);
  EXPECT_EQ(done, 1);
  // a stage's progress callback is promised to run on the thread that called it
  std::thread::id first_thread;
  CAR::internal::concurrently([&] { first_thread = std::this_thread::get_id(); }, [] {});
  EXPECT_EQ(first_thread, std::this_thread::get_id());
  for (int k = 0; k < 20; ++k) {  // whichever ends first
    ran = 0;
    try {
      CAR::internal::concurrently(
          [&] {
            ++ran;
            throw CAR::Input_error("first");
          },
          [&] {
            ++ran;
            throw std::runtime_error("second");
          });
      FAIL() << "no error";
    } catch (const CAR::Input_error& e) {
      EXPECT_STREQ(e.what(), "first");
    }
    EXPECT_EQ(ran, 2);
  }
  EXPECT_THROW(CAR::internal::concurrently([] {}, [] { throw std::runtime_error("second"); }),
               std::runtime_error);
}
