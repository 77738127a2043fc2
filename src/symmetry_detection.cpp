// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Content_aware_resizing_3/internal/eigen_conversions.h>
#include <CGAL/Content_aware_resizing_3/internal/index_point_map.h>
#include <CGAL/Content_aware_resizing_3/internal/triangle_aabb_traits.h>
#include <CGAL/Content_aware_resizing_3/internal/used_vertices.h>
#include <CGAL/Content_aware_resizing_3/mesh_saliency.h>
#include <CGAL/Content_aware_resizing_3/surface_geometry.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <Eigen/Dense>
#include <algorithm>
#include <boost/iterator/counting_iterator.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

// ------------------------------------------------------------ small algebra

using Vector = Eigen::Vector3d;
using Matrix = Eigen::Matrix3d;

using internal::linear_part;
using internal::mat;
using internal::to_mat3;
using internal::to_vec3;
using internal::vec;
double radians(double degrees) { return degrees * pi / 180; }

// the rotation vector (axis times angle in [0, pi]) of a rotation matrix
Vector rotation_vector(const Matrix& R) {
  const Eigen::AngleAxisd angle_axis(R);
  return angle_axis.angle() * angle_axis.axis();
}
Matrix rotation_matrix(const Vector& r) {
  const double angle = r.norm();
  if (!(angle > 0)) return Matrix::Identity();
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

Vector transformed(const Symmetry_relation& relation, const Vector& x, bool inverse) {
  return vec(inverse ? preimage(relation, to_vec3(x))
                     : Content_aware_resizing_3::image(relation, to_vec3(x)));
}

// a fixed pseudo-random order (splitmix64), the same on every platform
std::uint64_t scrambled(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// --------------------------------------------------------------- the model

// the vertices the triangles use, after checking the input
std::vector<std::size_t> checked_used_vertices(
    const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& triangles) {
  auto used = internal::used_vertices<Input_error>(points, triangles, "symmetry detection");
  if (used.empty()) throw Input_error("symmetry detection: the model has no triangles");
  return used;
}

using Kernel = CGAL::Simple_cartesian<double>;
using Triangle_3 = Kernel::Triangle_3;
using Triangle_iterator = std::vector<Triangle_3>::const_iterator;
using Aabb_primitive = CGAL::AABB_triangle_primitive<Kernel, Triangle_iterator>;
using Aabb_tree = CGAL::AABB_tree<internal::Triangle_aabb_traits<Aabb_primitive>>;

// The model with what every stage asks of it: normals, areas, the diagonal
// and closest surface points.
class Surface {
 public:
  Surface(const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& triangles)
      : points(points),
        triangles(triangles),
        used(checked_used_vertices(points, triangles)),
        geometry(surface_geometry(points, triangles)) {
    std::vector<Vec3> used_points;
    for (std::size_t v : used) used_points.push_back(points[v]);
    const Axis_box box = bounding_box(used_points);
    diagonal = box.diagonal();
    for (int a = 0; a < 3; ++a) centre(a) = box.center(a);
    if (!(diagonal > 0)) throw Input_error("symmetry detection: the model is a single point");
    for (std::size_t f = 0; f < triangles.size(); ++f) {
      if (!(geometry.face_areas[f] > 0)) continue;  // no closest point on a degenerate face
      const auto& t = triangles[f];
      auto point = [&](int k) {
        const Vec3& p = points[t[k]];
        return Kernel::Point_3(p[0], p[1], p[2]);
      };
      m_triangles.emplace_back(point(0), point(1), point(2));
      m_face.push_back(f);
    }
    if (m_triangles.empty()) throw Input_error("symmetry detection: every triangle is degenerate");
    m_tree.insert(m_triangles.begin(), m_triangles.end());
    m_tree.build();
    m_tree.accelerate_distance_queries();  // before the threads query it
  }

  struct Closest {
    Vector point, normal;
    std::size_t face;
  };
  /// where an earlier query near this one found its closest point: the
  /// search starts from it and prunes at once. An ICP round moves each image
  /// a little: bunny00 Loop 1's 41 candidates, 15 rounds each, took the
  /// refinement stage from 1.30-1.34 s to 1.08-1.26 s (three sessions;
  /// bench/RESULTS.md). The neighbours' closest points in a growing patch
  /// are worse starts than the tree's own (verification 0.20 -> 0.32 s).
  /// Where two faces are equally close, which one a search keeps (and so
  /// whose normal is tested) depends on where it started, so a relation may
  /// move slightly with the start (the car, 2.0 long: by up to 1e-4).
  using Hint = std::optional<Aabb_tree::Point_and_primitive_id>;
  /// the closest surface point to `x` if it lies within `radius`; `hint`,
  /// if given and within `radius`, starts the search, and is set to what it
  /// found (left as it was if nothing lies within `radius`)
  std::optional<Closest> closest_within(const Vector& x, double radius,
                                        Hint* hint = nullptr) const {
    const Kernel::Point_3 query(x(0), x(1), x(2));
    // A start just beyond `radius` (a point on no face, as a rule) prunes
    // the search to the ball: an image that lands off the surface, as most
    // do for a chance candidate, costs a few boxes instead of the search
    // for its closest point. (Far from the origin, 1e-9 of the radius is
    // below an ulp of x: the ball then misses a sliver of that width.)
    const Aabb_tree::Point_and_primitive_id beyond(
        Kernel::Point_3(x(0) + radius * (1 + 1e-9), x(1), x(2)), m_triangles.begin());
    const Aabb_tree::Point_and_primitive_id start =
        hint && *hint ? **hint : m_tree.best_hint(query);
    const bool start_within = CGAL::squared_distance(start.first, query) <=
                              CGAL::squared_distance(beyond.first, query);
    const auto hit = m_tree.closest_point_and_primitive(query, start_within ? start : beyond);
    if (hit.first == beyond.first) return std::nullopt;
    if (hint) *hint = hit;
    const Vector c(hit.first.x(), hit.first.y(), hit.first.z());
    const std::size_t f = m_face[std::size_t(hit.second - m_triangles.begin())];
    if (!((c - x).norm() <= radius)) return std::nullopt;  // also for a NaN image
    return Closest{c, vec(geometry.face_normals[f]), f};
  }
  /// barycentric weights of `x`, a point of face `f`
  std::array<double, 3> weights_in(std::size_t f, const Vector& x) const {
    const Vector a = position(triangles[f][0]), b = position(triangles[f][1]),
                 c = position(triangles[f][2]);
    const Vector n = (b - a).cross(c - a);
    const double wb = (x - a).cross(c - a).dot(n) / n.squaredNorm();
    const double wc = (b - a).cross(x - a).dot(n) / n.squaredNorm();
    return {1 - wb - wc, wb, wc};
  }

  Vector position(std::size_t v) const { return vec(points[v]); }
  Vector normal(std::size_t v) const { return vec(geometry.vertex_normals[v]); }

  const std::vector<Vec3>& points;
  const std::vector<std::array<std::size_t, 3>>& triangles;
  const std::vector<std::size_t> used;
  const Surface_geometry geometry;
  double diagonal = 0;
  Vector centre;

 private:
  std::vector<Triangle_3> m_triangles;
  std::vector<std::size_t> m_face;  // of every tree triangle
  Aabb_tree m_tree;
};

// how far apart the two transformations move the corners of a cube about
// the model's centre, one diagonal wide
double change(const Surface& surface, const Symmetry_relation& a, const Symmetry_relation& b) {
  double largest = 0;
  for (int corner = 0; corner < 8; ++corner) {
    Vector x = surface.centre;
    for (int k = 0; k < 3; ++k) x(k) += ((corner >> k) & 1 ? 0.5 : -0.5) * surface.diagonal;
    largest = std::max(largest, (transformed(a, x, false) - transformed(b, x, false)).norm());
  }
  return largest;
}

// Whether a point with normal `n` is symmetric under the transformation (or
// its inverse): its image lies near the surface, with a normal that matches
// the surface's there up to orientation.
struct Symmetry_test {
  const Surface& surface;
  const Symmetry_relation& relation;
  Matrix linear;  // of the tested direction
  bool inverse;
  double tolerance;  // absolute
  double cos_normal;

  Symmetry_test(const Surface& surface, const Symmetry_relation& relation, bool inverse,
                double tolerance, double cos_normal)
      : surface(surface),
        relation(relation),
        linear(inverse ? linear_part(relation).transpose() : linear_part(relation)),
        inverse(inverse),
        tolerance(tolerance),
        cos_normal(cos_normal) {}

  /// the closest surface point to the image if `x` verifies (`hint` as
  /// for Surface::closest_within())
  bool operator()(const Vector& x, const Vector& n, Vector* image = nullptr,
                  Surface::Hint* hint = nullptr) const {
    const std::optional<Surface::Closest> c =
        surface.closest_within(transformed(relation, x, inverse), tolerance, hint);
    if (!c || std::abs(c->normal.dot(linear * n)) < cos_normal) return false;
    if (image) *image = c->point;
    return true;
  }
};

// ----------------------------------------------------------------- samples

enum class Sample_kind { flat, umbilic, framed };

// The vertices thinned to one per grid cell, with the mesh adjacency between
// cells and what the voting needs of each.
struct Samples {
  std::vector<std::size_t> vertex;            // the vertex standing for the sample
  std::vector<std::size_t> sample_of_vertex;  // `none` for unused vertices
  std::vector<double> area;                   // of the vertices in its cell
  std::vector<std::vector<std::size_t>> neighbors;
  std::vector<Sample_kind> kind;
  std::vector<std::array<double, 2>> signature;  // (k1, k2) times the diagonal
  std::vector<Matrix> frame;                     // columns d1, d2 = n x d1, n
  double total_area = 0;
  std::size_t size() const { return vertex.size(); }
};

Samples thin_vertices(const Surface& surface, std::size_t wanted) {
  const double spacing = std::sqrt(std::max(surface.geometry.total_area, 1e-300) /
                                   double(std::max<std::size_t>(wanted, 1)));
  // cell -> (best vertex, its squared distance to the cell's centre), by vertex order
  std::map<std::array<long, 3>, std::size_t> cell_index;
  std::vector<std::array<long, 3>> cell_of_vertex(surface.points.size());
  Samples samples;
  samples.sample_of_vertex.assign(surface.points.size(), none);
  std::vector<double> best_distance;
  for (std::size_t v : surface.used) {
    std::array<long, 3> cell;
    Vector offset;
    for (int a = 0; a < 3; ++a) {
      const double u = (surface.points[v][a] - surface.centre(a)) / spacing;
      cell[a] = long(std::floor(u));
      offset(a) = u - (double(cell[a]) + 0.5);
    }
    const auto found = cell_index.emplace(cell, samples.vertex.size());
    if (found.second) {
      samples.vertex.push_back(v);
      best_distance.push_back(offset.squaredNorm());
    } else if (offset.squaredNorm() < best_distance[found.first->second]) {
      samples.vertex[found.first->second] = v;
      best_distance[found.first->second] = offset.squaredNorm();
    }
    samples.sample_of_vertex[v] = found.first->second;
  }
  const std::size_t n = samples.size();
  samples.area.assign(n, 0.0);
  for (std::size_t v : surface.used)
    samples.area[samples.sample_of_vertex[v]] += surface.geometry.vertex_areas[v];
  samples.total_area = surface.geometry.total_area;
  samples.neighbors.assign(n, {});
  for (const auto& t : surface.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = samples.sample_of_vertex[t[k]],
                        b = samples.sample_of_vertex[t[(k + 1) % 3]];
      if (a != b) {
        samples.neighbors[a].push_back(b);
        samples.neighbors[b].push_back(a);
      }
    }
  for (auto& list : samples.neighbors) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return samples;
}

void classify_samples(Samples& samples, const Principal_curvatures& curvatures,
                      const Surface& surface, const Symmetry_detection_options& options) {
  const std::size_t n = samples.size();
  samples.kind.assign(n, Sample_kind::flat);
  samples.signature.assign(n, {0, 0});
  samples.frame.assign(n, Matrix::Zero());
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t v = samples.vertex[s];
    const double k1 = curvatures.k1[v] * surface.diagonal, k2 = curvatures.k2[v] * surface.diagonal;
    if (!(std::abs(k1) >= options.flat_curvature)) continue;
    samples.signature[s] = {k1, k2};
    samples.frame[s].col(0) = vec(curvatures.direction1[v]);
    samples.frame[s].col(1) = vec(curvatures.direction2[v]);
    samples.frame[s].col(2) = vec(curvatures.normal[v]);
    samples.kind[s] =
        std::abs(k2 / k1) > options.umbilic_ratio ? Sample_kind::umbilic : Sample_kind::framed;
  }
}

// ------------------------------------------------------------------ voting

// kd-tree over the indices of some samples, keyed by a point of dimension
// 2 (signature) or 3 (normal)
template <typename Point, typename Base_traits>
class Sample_tree {
  using Point_map = internal::Index_point_map<Point>;
  using Traits = CGAL::Search_traits_adapter<std::size_t, Point_map, Base_traits>;
  using Distance =
      CGAL::Distance_adapter<std::size_t, Point_map, CGAL::Euclidean_distance<Base_traits>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits, Distance>;

 public:
  Sample_tree(std::vector<std::size_t> members, std::vector<Point> keys)
      : m_members(std::move(members)),
        m_keys(std::move(keys)),
        m_map{&m_keys},
        m_tree(boost::counting_iterator<std::size_t>(0),
               boost::counting_iterator<std::size_t>(m_keys.size()),
               typename Search::Tree::Splitter(), Traits(m_map)) {
    if (!m_keys.empty()) m_tree.build();  // before the threads query it
  }
  /// the members nearest to `key`, nearest first
  void nearest(const Point& key, unsigned k, std::vector<std::size_t>& found) const {
    found.clear();
    if (m_keys.empty()) return;
    const Search search(m_tree, key, k, 0, true, Distance(m_map), true);
    for (const auto& f : search) found.push_back(m_members[f.first]);
  }

 private:
  std::vector<std::size_t> m_members;
  std::vector<Point> m_keys;
  Point_map m_map;
  typename Search::Tree m_tree;
};

using Signature_tree = Sample_tree<Kernel::Point_2, CGAL::Search_traits_2<Kernel>>;
using Normal_tree = Sample_tree<Kernel::Point_3, CGAL::Search_traits_3<Kernel>>;

// A point in transformation space, scaled so that one bandwidth is one
// unit: a reflection (normal, offset about the model's centre), 4 numbers,
// or a rigid motion (rotation vector, translation of the centre), 6.
constexpr int max_dimension = 6;
struct Vote {
  std::array<double, max_dimension> x{};
  std::uint32_t p = 0, q = 0;  // the pair of samples, q near the image of p
};

struct Scales {
  double angle;   // radians per unit
  double length;  // model units per unit
  Vector centre;
};

Vote reflection_vote(const Vector& normal, double offset, const Scales& scales, std::size_t p,
                     std::size_t q) {
  Vote vote;
  for (int a = 0; a < 3; ++a) vote.x[a] = normal(a) / scales.angle;
  vote.x[3] = (offset - normal.dot(scales.centre)) / scales.length;
  vote.p = std::uint32_t(p);
  vote.q = std::uint32_t(q);
  return vote;
}

Vote rigid_vote(const Vector& rotation, const Vector& centre_shift, const Scales& scales,
                std::size_t p, std::size_t q) {
  Vote vote;
  for (int a = 0; a < 3; ++a) {
    vote.x[a] = rotation(a) / scales.angle;
    vote.x[3 + a] = centre_shift(a) / scales.length;
  }
  vote.p = std::uint32_t(p);
  vote.q = std::uint32_t(q);
  return vote;
}

struct Votes {
  std::vector<Vote> reflections, rigid;
};

bool similar_signatures(const Samples& samples, std::size_t p, std::size_t q, double tolerance) {
  const auto &a = samples.signature[p], &b = samples.signature[q];
  const double gap = std::hypot(a[0] - b[0], a[1] - b[1]);
  return gap <= tolerance * std::max(std::hypot(a[0], a[1]), std::hypot(b[0], b[1]));
}

// The votes of a framed pair: the bisector plane if it maps the frames onto
// each other, and the two rigid motions between the frames.
void vote_framed_pair(const Surface& surface, const Samples& samples, std::size_t p, std::size_t q,
                      const Symmetry_detection_options& options, const Scales& scales,
                      Votes& votes) {
  const double cos_tolerance = std::cos(radians(options.normal_tolerance));
  const Vector xp = surface.position(samples.vertex[p]), xq = surface.position(samples.vertex[q]);
  const Matrix &fp = samples.frame[p], &fq = samples.frame[q];
  const Vector chord = xq - xp;
  if (options.reflections && chord.norm() > 0) {
    const Vector n = chord.normalized();
    const Matrix mirror = Matrix::Identity() - 2 * n * n.transpose();
    if ((mirror * fp.col(2)).dot(fq.col(2)) >= cos_tolerance &&
        std::abs((mirror * fp.col(0)).dot(fq.col(0))) >= cos_tolerance) {
      const double offset = n.dot(0.5 * (xp + xq));
      votes.reflections.push_back(reflection_vote(n, offset, scales, p, q));
      votes.reflections.push_back(reflection_vote(-n, -offset, scales, p, q));
    }
  }
  if (!options.rigid_motions) return;
  for (double sign : {1.0, -1.0}) {
    Matrix target = fq;
    target.col(0) *= sign;
    target.col(1) *= sign;
    const Matrix R = target * fp.transpose();
    const Vector shift = R * scales.centre + (xq - R * xp) - scales.centre;
    const Vector r = rotation_vector(R);
    votes.rigid.push_back(rigid_vote(r, shift, scales, p, q));
    // near a half turn the rotation vector r and r (1 - 2 pi / |r|) are the same rotation
    if (r.norm() > pi - scales.angle)
      votes.rigid.push_back(rigid_vote(r * (1 - 2 * pi / r.norm()), shift, scales, p, q));
  }
}

// Within `two` bandwidths of the identity lie the spins and slides of
// smooth surfaces along themselves, not symmetries.
bool near_identity(const Vote& vote) {
  double norm2 = 0;
  for (double c : vote.x) norm2 += c * c;
  return norm2 < 4;
}

Votes vote(const Surface& surface, const Samples& samples,
           const Symmetry_detection_options& options, const Scales& scales) {
  std::vector<std::size_t> framed, umbilic;
  std::vector<Kernel::Point_2> signatures;
  std::vector<Kernel::Point_3> normals;
  for (std::size_t s = 0; s < samples.size(); ++s)
    if (samples.kind[s] == Sample_kind::framed) {
      framed.push_back(s);
      signatures.emplace_back(samples.signature[s][0], samples.signature[s][1]);
    } else if (samples.kind[s] == Sample_kind::umbilic) {
      umbilic.push_back(s);
      const Matrix& f = samples.frame[s];
      normals.emplace_back(f(0, 2), f(1, 2), f(2, 2));
    }
  const Signature_tree signature_tree(framed, signatures);
  const Normal_tree normal_tree(umbilic, normals);

  std::vector<std::size_t> sources(framed);
  if (options.rigid_motions) sources.insert(sources.end(), umbilic.begin(), umbilic.end());
  std::sort(sources.begin(), sources.end(),
            [](std::size_t a, std::size_t b) { return scrambled(a) < scrambled(b); });
  sources.resize(std::min(sources.size(), options.sources));

  const double cos_tolerance = std::cos(radians(options.normal_tolerance));
  std::vector<Votes> per_source(sources.size());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, sources.size()),
      [&](const tbb::blocked_range<std::size_t>& range) {
        std::vector<std::size_t> partners;
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const std::size_t p = sources[i];
          Votes& out = per_source[i];
          if (samples.kind[p] == Sample_kind::framed) {
            const auto& sp = samples.signature[p];
            signature_tree.nearest(Kernel::Point_2(sp[0], sp[1]), unsigned(options.partners) + 1,
                                   partners);
            for (std::size_t q : partners)
              if (q != p && similar_signatures(samples, p, q, options.signature_tolerance))
                vote_framed_pair(surface, samples, p, q, options, scales, out);
          } else {
            // umbilic: a frame-free pair determines only a translation
            const Vector np = samples.frame[p].col(2);
            normal_tree.nearest(Kernel::Point_3(np(0), np(1), np(2)),
                                unsigned(options.partners) + 1, partners);
            for (std::size_t q : partners)
              if (q != p && np.dot(samples.frame[q].col(2)) >= cos_tolerance &&
                  similar_signatures(samples, p, q, options.signature_tolerance)) {
                const Vector t =
                    surface.position(samples.vertex[q]) - surface.position(samples.vertex[p]);
                out.rigid.push_back(rigid_vote(Vector::Zero(), t, scales, p, q));
              }
          }
          out.rigid.erase(std::remove_if(out.rigid.begin(), out.rigid.end(), near_identity),
                          out.rigid.end());
        }
      });
  Votes votes;
  for (const Votes& v : per_source) {
    votes.reflections.insert(votes.reflections.end(), v.reflections.begin(), v.reflections.end());
    votes.rigid.insert(votes.rigid.end(), v.rigid.begin(), v.rigid.end());
  }
  return votes;
}

// -------------------------------------------------------------- clustering

// Votes hashed in a grid of unit cells (one bandwidth), so that the unit
// ball around a point meets only the 3^d cells around its own.
class Vote_grid {
 public:
  using Cell = std::array<long, max_dimension>;

  Vote_grid(const std::vector<Vote>& votes, int dimension)
      : m_votes(votes), m_dimension(dimension) {
    for (std::size_t i = 0; i < votes.size(); ++i) m_cells[cell_of(votes[i].x)].push_back(i);
  }

  /// the mean of the votes within distance 1 of `x`, their indices and count
  std::size_t ball(const std::array<double, max_dimension>& x, std::vector<std::size_t>& inside,
                   std::array<double, max_dimension>& mean) const {
    inside.clear();
    const Cell centre = cell_of(x);
    Cell cell = centre;
    visit(0, centre, cell, [&](const std::vector<std::size_t>& members) {
      for (std::size_t i : members) {
        double d2 = 0;
        for (int a = 0; a < m_dimension; ++a)
          d2 += (m_votes[i].x[a] - x[a]) * (m_votes[i].x[a] - x[a]);
        if (d2 <= 1) inside.push_back(i);
      }
    });
    std::sort(inside.begin(), inside.end());  // a fixed summation order
    mean.fill(0);
    for (std::size_t i : inside)
      for (int a = 0; a < m_dimension; ++a) mean[a] += m_votes[i].x[a];
    for (int a = 0; a < m_dimension; ++a)
      mean[a] /= double(std::max<std::size_t>(inside.size(), 1));
    return inside.size();
  }

  /// the means of the `count` fullest cells (ties in cell order)
  std::vector<std::array<double, max_dimension>> fullest_cells(std::size_t count) const {
    std::vector<std::pair<std::size_t, const std::vector<std::size_t>*>> cells;
    for (const auto& [cell, members] : m_cells) cells.emplace_back(members.size(), &members);
    std::stable_sort(cells.begin(), cells.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    cells.resize(std::min(cells.size(), count));
    std::vector<std::array<double, max_dimension>> means;
    for (const auto& [size, members] : cells) {
      std::array<double, max_dimension> mean{};
      for (std::size_t i : *members)
        for (int a = 0; a < m_dimension; ++a) mean[a] += m_votes[i].x[a] / double(size);
      means.push_back(mean);
    }
    return means;
  }

 private:
  Cell cell_of(const std::array<double, max_dimension>& x) const {
    Cell cell{};
    for (int a = 0; a < m_dimension; ++a) cell[a] = long(std::floor(x[a]));
    return cell;
  }
  template <typename F>
  void visit(int axis, const Cell& centre, Cell& cell, F&& f) const {
    if (axis == m_dimension) {
      const auto found = m_cells.find(cell);
      if (found != m_cells.end()) f(found->second);
      return;
    }
    for (long d = -1; d <= 1; ++d) {
      cell[axis] = centre[axis] + d;
      visit(axis + 1, centre, cell, f);
    }
  }

  const std::vector<Vote>& m_votes;
  int m_dimension;
  std::map<Cell, std::vector<std::size_t>> m_cells;
};

struct Mode {
  std::array<double, max_dimension> x;
  std::vector<std::size_t> votes;  // within the kernel at the mode
};

// Mean shift from the fullest cells; modes closer than half a bandwidth are
// one; densest first.
std::vector<Mode> find_modes(const std::vector<Vote>& votes, int dimension, std::size_t wanted) {
  if (votes.empty()) return {};
  const Vote_grid grid(votes, dimension);
  const auto seeds = grid.fullest_cells(4 * wanted);
  std::vector<Mode> modes(seeds.size());
  tbb::parallel_for(std::size_t(0), seeds.size(), [&](std::size_t i) {
    std::array<double, max_dimension> x = seeds[i], mean;
    std::vector<std::size_t> inside;
    for (int iteration = 0; iteration < 50; ++iteration) {
      if (grid.ball(x, inside, mean) == 0) break;
      double shift2 = 0;
      for (int a = 0; a < dimension; ++a) shift2 += (mean[a] - x[a]) * (mean[a] - x[a]);
      x = mean;
      if (shift2 < 1e-8) break;
    }
    grid.ball(x, inside, mean);
    modes[i] = {x, inside};
  });
  std::stable_sort(modes.begin(), modes.end(),
                   [](const Mode& a, const Mode& b) { return a.votes.size() > b.votes.size(); });
  std::vector<Mode> distinct;
  for (Mode& mode : modes) {
    if (mode.votes.empty()) continue;
    const bool seen = std::any_of(distinct.begin(), distinct.end(), [&](const Mode& other) {
      double d2 = 0;
      for (int a = 0; a < dimension; ++a) d2 += (mode.x[a] - other.x[a]) * (mode.x[a] - other.x[a]);
      return d2 < 0.25;
    });
    if (!seen) distinct.push_back(std::move(mode));
    if (distinct.size() == wanted) break;
  }
  return distinct;
}

Symmetry_relation relation_of_mode(const Mode& mode, Symmetry_type type, const Scales& scales) {
  Symmetry_relation relation;
  relation.type = type;
  if (type == Symmetry_type::reflection) {
    const Vector n = Vector(mode.x[0], mode.x[1], mode.x[2]).normalized();
    relation.normal = to_vec3(n);
    relation.offset = mode.x[3] * scales.length + n.dot(scales.centre);
  } else {
    const Matrix R = rotation_matrix(scales.angle * Vector(mode.x[0], mode.x[1], mode.x[2]));
    const Vector shift = scales.length * Vector(mode.x[3], mode.x[4], mode.x[5]);
    relation.rotation = to_mat3(R);
    relation.translation = to_vec3(shift + scales.centre - R * scales.centre);
  }
  return relation;
}

// ------------------------------------------------------------ verification

// A candidate symmetry on the samples: the patch it maps (`domain`) and, for
// a rigid motion, the patch it maps onto (`image`; a reflection's patch is
// both). Sorted sample ids.
struct Candidate {
  Symmetry_relation relation;
  std::vector<std::size_t> domain, image;
  double support = 0;  // area of domain and image together, fraction of the model's
  std::vector<std::size_t> sides() const {
    std::vector<std::size_t> both;
    std::set_union(domain.begin(), domain.end(), image.begin(), image.end(),
                   std::back_inserter(both));
    return both;
  }
};

struct Verification {
  const Surface& surface;
  const Samples& samples;
  double tolerance;  // absolute
  double cos_normal;

  // the samples reached from `seeds` over the sample adjacency through
  // samples that pass `test`
  std::vector<std::size_t> grow(const Symmetry_test& test,
                                const std::vector<std::size_t>& seeds) const {
    std::vector<char> state(samples.size(), 0);  // 1 tested, 2 accepted
    std::vector<std::size_t> queue, patch;
    auto consider = [&](std::size_t s) {
      if (state[s]) return;
      state[s] = 1;
      const std::size_t v = samples.vertex[s];
      if (test(surface.position(v), surface.normal(v))) {
        state[s] = 2;
        queue.push_back(s);
      }
    };
    for (std::size_t s : seeds) consider(s);
    while (!queue.empty()) {
      const std::size_t s = queue.back();
      queue.pop_back();
      patch.push_back(s);
      for (std::size_t t : samples.neighbors[s]) consider(t);
    }
    std::sort(patch.begin(), patch.end());
    return patch;
  }

  void grow_candidate(Candidate& candidate, const std::vector<std::size_t>& domain_seeds,
                      const std::vector<std::size_t>& image_seeds) const {
    const Symmetry_test forward(surface, candidate.relation, false, tolerance, cos_normal);
    if (candidate.relation.type == Symmetry_type::reflection) {
      std::vector<std::size_t> seeds(domain_seeds);
      seeds.insert(seeds.end(), image_seeds.begin(), image_seeds.end());
      candidate.domain = grow(forward, seeds);
      candidate.image = candidate.domain;
    } else {
      const Symmetry_test backward(surface, candidate.relation, true, tolerance, cos_normal);
      candidate.domain = grow(forward, domain_seeds);
      candidate.image = grow(backward, image_seeds);
    }
    double area = 0;
    for (std::size_t s : candidate.sides()) area += samples.area[s];
    candidate.support = area / samples.total_area;
  }

  // ICP on the patches: pair the samples with the closest surface points to
  // their images (domain) and pre-images (image), refit, repeat
  void refine(Candidate& candidate, int rounds, std::size_t max_pairs) const {
    Symmetry_relation& relation = candidate.relation;
    // where each sample's image found the surface in the previous round
    std::vector<Surface::Hint> domain_hints(candidate.domain.size()),
        image_hints(candidate.image.size());
    for (int round = 0; round < rounds; ++round) {
      const Symmetry_test forward(surface, relation, false, tolerance, cos_normal);
      const Symmetry_test backward(surface, relation, true, tolerance, cos_normal);
      std::vector<std::array<Vec3, 2>> pairs;
      const std::size_t total =
          candidate.domain.size() +
          (relation.type == Symmetry_type::rigid ? candidate.image.size() : 0);
      const std::size_t stride = std::max<std::size_t>(1, total / max_pairs);
      Vector snapped;
      for (std::size_t i = 0; i < candidate.domain.size(); i += stride) {
        const std::size_t v = samples.vertex[candidate.domain[i]];
        if (forward(surface.position(v), surface.normal(v), &snapped, &domain_hints[i]))
          pairs.push_back({surface.points[v], to_vec3(snapped)});
      }
      if (relation.type == Symmetry_type::rigid)
        for (std::size_t i = 0; i < candidate.image.size(); i += stride) {
          const std::size_t v = samples.vertex[candidate.image[i]];
          if (backward(surface.position(v), surface.normal(v), &snapped, &image_hints[i]))
            pairs.push_back({to_vec3(snapped), surface.points[v]});
        }
      if (pairs.size() < 3) return;
      const Symmetry_relation before = relation;
      fit_transformation(relation, pairs);
      if (change(surface, before, relation) < 1e-6 * surface.diagonal) return;
    }
  }
};

// --------------------------------------------------------------- pruning

// the screw motion's velocity field v(y) = omega x y + v0 whose time-one map
// is the rigid motion (y relative to `origin`)
std::array<Vector, 2> twist(const Symmetry_relation& relation, const Vector& origin) {
  const Matrix R = mat(relation.rotation);
  const Vector t = transformed(relation, origin, false) - origin;  // motion of the origin
  const Vector r = rotation_vector(R);
  const double angle = r.norm();
  if (angle < 1e-9) return {Vector::Zero(), t};
  const Vector axis = r / angle;
  const double slide = axis.dot(t);
  const Vector across = t - slide * axis;
  // the point of the screw axis nearest the origin solves (I - R) o = across
  const Vector o = 0.5 * (across + axis.cross(across) / std::tan(angle / 2));
  return {r, -r.cross(o) + slide * axis};
}

// RMS of the normal component over RMS of the length of the velocity
// fields `motions` on the samples, minimised over their combinations: the
// smallest generalised eigenvalue of (C, M), square-rooted
double least_normal_motion(const Surface& surface, const Samples& samples,
                           const std::vector<std::size_t>& patch, const Vector& origin,
                           const std::vector<std::array<Vector, 2>>& motions) {
  const int m = int(motions.size());
  Eigen::MatrixXd normal_part = Eigen::MatrixXd::Zero(m, m), length = Eigen::MatrixXd::Zero(m, m);
  std::vector<Vector> velocity(motions.size());
  for (std::size_t s : patch) {
    const std::size_t v = samples.vertex[s];
    const Vector y = surface.position(v) - origin, n = surface.normal(v);
    for (int i = 0; i < m; ++i) velocity[i] = motions[i][0].cross(y) + motions[i][1];
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        normal_part(i, j) += samples.area[s] * n.dot(velocity[i]) * n.dot(velocity[j]);
        length(i, j) += samples.area[s] * velocity[i].dot(velocity[j]);
      }
  }
  if (!(length.trace() > 0)) return 0;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eigen(normal_part, length);
  if (eigen.info() != Eigen::Success) return 0;
  return std::sqrt(std::max(0.0, eigen.eigenvalues()(0)));
}

// |a n b| / min(|a|, |b|)
double overlap(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  std::vector<std::size_t> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  const double smaller = double(std::min(a.size(), b.size()));
  return smaller > 0 ? double(common.size()) / smaller : 0;
}

double jaccard(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  std::vector<std::size_t> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  const double all = double(a.size() + b.size() - common.size());
  return all > 0 ? double(common.size()) / all : 0;
}

// RMS over the patch of how far the transformation moves its samples
double rms_displacement(const Surface& surface, const Samples& samples,
                        const std::vector<std::size_t>& patch, const Symmetry_relation& relation) {
  double sum = 0, area = 0;
  for (std::size_t s : patch) {
    const Vector x = surface.position(samples.vertex[s]);
    sum += samples.area[s] * (transformed(relation, x, false) - x).squaredNorm();
    area += samples.area[s];
  }
  return area > 0 ? std::sqrt(sum / area) : 0;
}

// Whether the relation is one of a continuous family (see detect_symmetries()).
bool is_continuous(const Surface& surface, const Samples& samples, const Candidate& candidate,
                   double tolerance, double identity_tolerance) {
  const std::vector<std::size_t> patch = candidate.sides();
  Vector centroid = Vector::Zero();
  double area = 0;
  for (std::size_t s : patch) {
    centroid += samples.area[s] * surface.position(samples.vertex[s]);
    area += samples.area[s];
  }
  if (!(area > 0)) return true;
  centroid /= area;
  const Symmetry_relation& relation = candidate.relation;
  if (rms_displacement(surface, samples, patch, relation) < 2 * identity_tolerance) return true;
  if (relation.type == Symmetry_type::rigid) {
    // the motion slides its support along itself (a spin, a shift along a bar)
    if (least_normal_motion(surface, samples, patch, centroid, {twist(relation, centroid)}) <
        tolerance)
      return true;
    // or maps a support that could slide onto an overlapping one: composed
    // with the slide, it gives a continuum of such maps (half-turns of a
    // slab, shifts of a band around a sphere)
    if (overlap(candidate.domain, candidate.image) < 0.25) return false;
    std::vector<std::array<Vector, 2>> motions;
    for (int a = 0; a < 3; ++a) {
      motions.push_back({Vector::Unit(a), Vector::Zero()});
      motions.push_back({Vector::Zero(), Vector::Unit(a)});
    }
    return least_normal_motion(surface, samples, patch, centroid, motions) < tolerance;
  }
  // a plane keeps reflecting the patch onto itself if it may shift along its
  // normal or turn about a line in it (through the centroid's projection)
  const Vector n = vec(relation.normal);
  const Vector o = (relation.offset - n.dot(centroid)) * n;  // relative to the centroid
  const Vector u = n.unitOrthogonal(), w = n.cross(u);
  return least_normal_motion(surface, samples, patch, centroid,
                             {{Vector::Zero(), n}, {u, o.cross(u)}, {w, o.cross(w)}}) < tolerance;
}

// whether a and b (or a and b's inverse, for rigid motions) are the same
// transformation within the given tolerances
bool same_transformation(const Symmetry_relation& a, const Symmetry_relation& b,
                         const Scales& scales) {
  if (a.type != b.type) return false;
  if (a.type == Symmetry_type::reflection) {
    const Vector na = vec(a.normal), nb = vec(b.normal);
    const double sign = na.dot(nb) < 0 ? -1 : 1;
    const double angle = std::acos(std::min(1.0, std::abs(na.dot(nb))));
    const double offset_a = a.offset - na.dot(scales.centre),
                 offset_b = sign * (b.offset - nb.dot(scales.centre));
    return angle < 2 * scales.angle && std::abs(offset_a - offset_b) < 2 * scales.length;
  }
  for (bool inverse : {false, true}) {
    const Matrix Ra = mat(a.rotation), Rb = inverse ? mat(b.rotation).transpose() : mat(b.rotation);
    const Vector shift_a = transformed(a, scales.centre, false) - scales.centre;
    const Vector shift_b = transformed(b, scales.centre, inverse) - scales.centre;
    if (rotation_vector(Ra * Rb.transpose()).norm() < 2 * scales.angle &&
        (shift_a - shift_b).norm() < 2 * scales.length)
      return true;
  }
  return false;
}

double rotation_angle(const Symmetry_relation& r) {
  return r.type == Symmetry_type::rigid ? rotation_vector(mat(r.rotation)).norm() : 0;
}

// A mode of the votes as a transformation, with the samples of its votes.
struct Cluster {
  Symmetry_relation relation;
  std::vector<std::size_t> domain_seeds, image_seeds;
};

// the first `wanted` modes (densest first) that are not the transformation
// of a denser one: each reflection is voted for with both signs of its
// normal, each rigid motion along with its inverse
std::vector<Cluster> distinct_clusters(const std::vector<Mode>& modes, Symmetry_type type,
                                       const std::vector<Vote>& votes, const Scales& scales,
                                       std::size_t wanted) {
  std::vector<Cluster> clusters;
  for (const Mode& mode : modes) {
    Cluster cluster;
    cluster.relation = relation_of_mode(mode, type, scales);
    if (std::any_of(clusters.begin(), clusters.end(), [&](const Cluster& c) {
          return same_transformation(c.relation, cluster.relation, scales);
        }))
      continue;
    for (std::size_t k : mode.votes) {
      cluster.domain_seeds.push_back(votes[k].p);
      cluster.image_seeds.push_back(votes[k].q);
    }
    clusters.push_back(std::move(cluster));
    if (clusters.size() == wanted) break;
  }
  return clusters;
}

// the candidates with enough support, largest first, without those that
// repeat the transformation of a larger one
std::vector<Candidate> supported_and_distinct(std::vector<Candidate> candidates,
                                              const Scales& scales, double minimum_support) {
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.support > b.support; });
  std::vector<Candidate> distinct;
  for (Candidate& c : candidates) {
    if (c.support < minimum_support) continue;
    const bool duplicate = std::any_of(distinct.begin(), distinct.end(), [&](const Candidate& d) {
      return same_transformation(d.relation, c.relation, scales);
    });
    if (!duplicate) distinct.push_back(std::move(c));
  }
  return distinct;
}

// the surviving candidates, largest support first (see detect_symmetries())
std::vector<Candidate> prune(std::vector<Candidate> candidates, const Surface& surface,
                             const Samples& samples, const Scales& scales,
                             const Symmetry_detection_options& options) {
  std::vector<Candidate> distinct;
  for (Candidate& c :
       supported_and_distinct(std::move(candidates), scales, options.minimum_support))
    if (!is_continuous(surface, samples, c, options.continuous_tolerance,
                       options.verification_tolerance * surface.diagonal))
      distinct.push_back(std::move(c));
  // of rigid motions between the same patches, the smallest rotation among
  // the nearly largest supports
  std::vector<Candidate> kept;
  std::vector<bool> taken(distinct.size(), false);
  for (std::size_t i = 0; i < distinct.size(); ++i) {
    if (taken[i]) continue;
    std::size_t best = i;
    if (distinct[i].relation.type == Symmetry_type::rigid) {
      const std::vector<std::size_t> sides = distinct[i].sides();
      for (std::size_t j = i + 1; j < distinct.size(); ++j) {
        if (taken[j] || distinct[j].relation.type != Symmetry_type::rigid ||
            jaccard(sides, distinct[j].sides()) < 0.8)
          continue;
        taken[j] = true;
        if (distinct[j].support >= 0.9 * distinct[i].support &&
            rotation_angle(distinct[j].relation) < rotation_angle(distinct[best].relation))
          best = j;
      }
    }
    kept.push_back(std::move(distinct[best]));
    if (kept.size() == options.maximum_relations) break;
  }
  std::stable_sort(kept.begin(), kept.end(),
                   [](const Candidate& a, const Candidate& b) { return a.support > b.support; });
  return kept;
}

// ------------------------------------------------------------ the output

// every k-th of `vertices` (sorted) with its snapped image, at most `max_pairs`
std::vector<std::array<Vec3, 2>> pairs_of(const std::vector<std::size_t>& vertices,
                                          const std::vector<Vector>& images,
                                          const std::vector<Vec3>& points, std::size_t max_pairs) {
  std::vector<std::array<Vec3, 2>> pairs;
  if (max_pairs == 0 || vertices.empty()) return pairs;
  const std::size_t stride = (vertices.size() + max_pairs - 1) / max_pairs;
  for (std::size_t i = 0; i < vertices.size(); i += stride)
    pairs.push_back({points[vertices[i]], to_vec3(images[i])});
  return pairs;
}

// the vertices among `vertices` that pass `test`, with their snapped images;
// `hints`, if given, one per vertex, start the searches and are updated
void verified_vertices(const Surface& surface, const Symmetry_test& test,
                       const std::vector<std::size_t>& vertices, std::vector<std::size_t>& passed,
                       std::vector<Vector>& images, std::vector<Surface::Hint>* hints = nullptr) {
  std::vector<char> passes(vertices.size(), 0);
  std::vector<Vector> image(vertices.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertices.size()),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        const std::size_t v = vertices[i];
                        if (surface.normal(v).squaredNorm() > 0)
                          passes[i] = test(surface.position(v), surface.normal(v), &image[i],
                                           hints ? &(*hints)[i] : nullptr);
                      }
                    });
  passed.clear();
  images.clear();
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (passes[i]) {
      passed.push_back(vertices[i]);
      images.push_back(image[i]);
    }
}

// fills the relation's support and pairs from the vertices of `domain`
// (tested forward) and `image` (tested backward; ignored for a reflection)
void fill_support(const Surface& surface, Symmetry_relation& relation,
                  const std::vector<std::size_t>& domain, const std::vector<std::size_t>& image,
                  double tolerance, double cos_normal, std::size_t max_pairs) {
  std::vector<std::size_t> forward_passed, backward_passed;
  std::vector<Vector> forward_images, backward_images;
  verified_vertices(surface, Symmetry_test(surface, relation, false, tolerance, cos_normal), domain,
                    forward_passed, forward_images);
  if (relation.type == Symmetry_type::rigid)
    verified_vertices(surface, Symmetry_test(surface, relation, true, tolerance, cos_normal), image,
                      backward_passed, backward_images);
  relation.support.clear();
  std::set_union(forward_passed.begin(), forward_passed.end(), backward_passed.begin(),
                 backward_passed.end(), std::back_inserter(relation.support));
  relation.pairs = pairs_of(forward_passed, forward_images, surface.points, max_pairs);
}

// Whether an even sample of `domain` (every k-th vertex, about `max_pairs`
// of them, as many as the residual that decides is taken over) already fits
// the relation with a residual half as large again as `maximum_residual`: a
// chance candidate is then dropped after a few thousand closest-point
// queries instead of one per vertex of its patch (bench/RESULTS.md, "The
// final support of a chance candidate", "Closest points in the detection").
// Samples of 8000 vertices of one patch gave RMS residuals a few percent
// apart (of 2000, the one bunny candidate checked both ways: 2.42e-3 on
// either), so the margin leaves the decision to the full support wherever
// it could go the other way.
bool clearly_above_residual(const Surface& surface, const Symmetry_relation& relation,
                            const std::vector<std::size_t>& domain, double tolerance,
                            double cos_normal, std::size_t max_pairs, double maximum_residual) {
  if (max_pairs == 0 || domain.size() <= 2 * max_pairs) return false;
  std::vector<std::size_t> sample;
  for (std::size_t i = 0; i < domain.size(); i += domain.size() / max_pairs)
    sample.push_back(domain[i]);
  std::vector<std::size_t> passed;
  std::vector<Vector> images;
  verified_vertices(surface, Symmetry_test(surface, relation, false, tolerance, cos_normal), sample,
                    passed, images);
  return symmetry_residual(relation, pairs_of(passed, images, surface.points, max_pairs)) >
         1.5 * maximum_residual;
}

std::vector<std::size_t> vertices_of(const Samples& samples, const Surface& surface,
                                     const std::vector<std::size_t>& patch) {
  std::vector<char> in_patch(samples.size(), 0);
  for (std::size_t s : patch) in_patch[s] = 1;
  std::vector<std::size_t> vertices;
  for (std::size_t v : surface.used)
    if (in_patch[samples.sample_of_vertex[v]]) vertices.push_back(v);
  return vertices;
}

void check_options(const Symmetry_detection_options& o) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw Input_error(std::string("symmetry detection: ") + what);
  };
  require(o.curvature_neighbors >= 3, "curvature neighbours must be at least 3");
  require(o.samples >= 1, "samples must be at least 1");
  require(o.flat_curvature >= 0 && std::isfinite(o.flat_curvature), "flat curvature must be >= 0");
  require(o.umbilic_ratio >= 0 && o.umbilic_ratio <= 1, "umbilic ratio must be in [0, 1]");
  require(o.partners >= 1, "partners must be at least 1");
  require(o.signature_tolerance >= 0 && std::isfinite(o.signature_tolerance),
          "signature tolerance must be >= 0");
  require(o.normal_tolerance > 0 && o.normal_tolerance < 90,
          "normal tolerance must be in (0, 90) degrees");
  require(o.angle_bandwidth > 0 && o.angle_bandwidth < 90,
          "angle bandwidth must be in (0, 90) degrees");
  require(o.offset_bandwidth > 0 && std::isfinite(o.offset_bandwidth),
          "offset bandwidth must be positive");
  require(o.verification_tolerance > 0 && std::isfinite(o.verification_tolerance),
          "verification tolerance must be positive");
  require(o.refinement_rounds >= 0, "refinement rounds must be >= 0");
  require(o.minimum_support >= 0 && o.minimum_support <= 1, "minimum support must be in [0, 1]");
  require(o.continuous_tolerance >= 0 && std::isfinite(o.continuous_tolerance),
          "continuous tolerance must be >= 0");
  require(o.maximum_residual > 0, "maximum residual must be positive");
}

void check_transformation(const Symmetry_relation& r) {
  if (r.type == Symmetry_type::reflection) {
    if (!(std::abs(vec(r.normal).norm() - 1) < 1e-6) || !std::isfinite(r.offset))
      throw Input_error("symmetric pairs: the plane's normal must be of unit length");
    return;
  }
  const Matrix R = mat(r.rotation);
  if (!((R.transpose() * R - Matrix::Identity()).norm() < 1e-6 && R.determinant() > 0) ||
      !vec(r.translation).allFinite())
    throw Input_error("symmetric pairs: the rotation must be a proper orthogonal matrix");
}

}  // namespace

namespace {

// The triangles on one vertex per position: patches grow over the mesh
// adjacency, which a soup whose triangles have their own vertices (STL)
// would not have. `copies[v]` lists the vertices at the position of
// representative `v`.
struct Welded {
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::vector<std::size_t>> copies;
};

Welded welded(const std::vector<Vec3>& points,
              const std::vector<std::array<std::size_t, 3>>& triangles) {
  Welded w;
  w.copies.resize(points.size());
  // the vertices by position (then index), so that each run of one position
  // starts with its lowest index, the representative; NaN has no order, so a
  // non-finite vertex stays its own (the Surface rejects it if a triangle
  // uses it). A sort, not a std::map: on bunny00 Loop 1's 150k vertices the
  // sampling stage went 0.76 -> 0.59 s.
  std::vector<std::size_t> representative(points.size()), by_position;
  for (std::size_t v = 0; v < points.size(); ++v) {
    const Vec3& p = points[v];
    representative[v] = v;
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) by_position.push_back(v);
  }
  tbb::parallel_sort(by_position.begin(), by_position.end(), [&](std::size_t a, std::size_t b) {
    return points[a] < points[b] || (!(points[b] < points[a]) && a < b);
  });
  for (std::size_t i = 1; i < by_position.size(); ++i)
    if (!(points[by_position[i - 1]] < points[by_position[i]]))
      representative[by_position[i]] = representative[by_position[i - 1]];
  for (std::size_t v = 0; v < points.size(); ++v) w.copies[representative[v]].push_back(v);
  for (const auto& t : triangles) {
    std::array<std::size_t, 3> r;
    for (int k = 0; k < 3; ++k)
      r[k] = t[k] < points.size() ? representative[t[k]] : t[k];  // the Surface rejects bad ids
    w.triangles.push_back(r);
  }
  return w;
}

}  // namespace

std::vector<Symmetry_relation> detect_symmetries(
    const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& input_triangles,
    const Symmetry_detection_options& options, Symmetry_detection_timings* timings) {
  check_options(options);
  Symmetry_detection_timings spent;
  auto start = std::chrono::steady_clock::now();
  const Welded weld = welded(points, input_triangles);
  const auto& triangles = weld.triangles;
  const Surface surface(points, triangles);  // checks the input
  spent.sampling = seconds_since(start);

  start = std::chrono::steady_clock::now();
  Samples samples = thin_vertices(surface, options.samples);
  spent.sampling += seconds_since(start);

  start = std::chrono::steady_clock::now();
  const Principal_curvatures curvatures = principal_curvatures_at(
      points, triangles, samples.vertex, options.curvature_neighbors,
      options.progress ? Progress([&](const std::string&, double fraction) {
        options.progress("symmetry: curvature", fraction);
      })
                       : Progress());
  spent.curvature = seconds_since(start);

  start = std::chrono::steady_clock::now();
  classify_samples(samples, curvatures, surface, options);
  const Scales scales{radians(options.angle_bandwidth), options.offset_bandwidth * surface.diagonal,
                      surface.centre};
  spent.sampling += seconds_since(start);

  start = std::chrono::steady_clock::now();
  const Votes votes = vote(surface, samples, options, scales);
  spent.voting = seconds_since(start);

  start = std::chrono::steady_clock::now();
  std::vector<Cluster> clusters;
  if (options.reflections)
    clusters =
        distinct_clusters(find_modes(votes.reflections, 4, 2 * options.candidates),
                          Symmetry_type::reflection, votes.reflections, scales, options.candidates);
  if (options.rigid_motions)
    for (Cluster& c :
         distinct_clusters(find_modes(votes.rigid, 6, 2 * options.candidates), Symmetry_type::rigid,
                           votes.rigid, scales, options.candidates))
      clusters.push_back(std::move(c));
  spent.clustering = seconds_since(start);

  start = std::chrono::steady_clock::now();
  const double tolerance = options.verification_tolerance * surface.diagonal;
  const Verification verification{surface, samples, tolerance,
                                  std::cos(radians(options.normal_tolerance))};
  std::vector<Candidate> candidates(clusters.size());
  tbb::parallel_for(std::size_t(0), clusters.size(), [&](std::size_t i) {
    candidates[i].relation = clusters[i].relation;
    verification.grow_candidate(candidates[i], clusters[i].domain_seeds, clusters[i].image_seeds);
  });
  spent.verification = seconds_since(start);

  start = std::chrono::steady_clock::now();
  // enough for a closed-form fit; more only slows the rounds down
  constexpr std::size_t refinement_pairs = 500;
  candidates = supported_and_distinct(std::move(candidates), scales, options.minimum_support);
  tbb::parallel_for(std::size_t(0), candidates.size(), [&](std::size_t i) {
    Candidate& c = candidates[i];
    verification.refine(c, options.refinement_rounds, refinement_pairs);
    const std::vector<std::size_t> domain = c.domain, image = c.image;
    verification.grow_candidate(c, domain, image);
  });
  std::vector<Candidate> kept = prune(std::move(candidates), surface, samples, scales, options);
  std::vector<Symmetry_relation> relations;
  const double maximum_residual = options.maximum_residual * surface.diagonal;
  for (Candidate& c : kept) {
    const std::vector<std::size_t> domain = vertices_of(samples, surface, c.domain);
    if (clearly_above_residual(surface, c.relation, domain, tolerance, verification.cos_normal,
                               options.maximum_pairs, maximum_residual))
      continue;
    fill_support(surface, c.relation, domain, vertices_of(samples, surface, c.image), tolerance,
                 verification.cos_normal, options.maximum_pairs);
    if (symmetry_residual(c.relation, c.relation.pairs) > maximum_residual) continue;
    std::vector<std::size_t> support;
    for (std::size_t v : c.relation.support)
      support.insert(support.end(), weld.copies[v].begin(), weld.copies[v].end());
    std::sort(support.begin(), support.end());
    c.relation.support = std::move(support);
    relations.push_back(std::move(c.relation));
  }
  spent.refinement = seconds_since(start);
  if (timings) *timings = spent;
  return relations;
}

namespace {

// ICP: pairs the vertices whose image verifies with the closest surface
// points to their images, refits, until the relation stops moving.
void refit_to_surface(const Surface& surface, Symmetry_relation& relation, double absolute,
                      double cos_normal) {
  constexpr int rounds = 50;
  constexpr std::size_t fit_pairs = 4000;
  std::vector<Surface::Hint> hints(surface.used.size());
  for (int round = 0; round < rounds; ++round) {
    std::vector<std::size_t> passed;
    std::vector<Vector> images;
    verified_vertices(surface, Symmetry_test(surface, relation, false, absolute, cos_normal),
                      surface.used, passed, images, &hints);
    if (passed.size() < 3) break;
    const Symmetry_relation before = relation;
    fit_transformation(relation, pairs_of(passed, images, surface.points, fit_pairs));
    if (change(surface, before, relation) < 1e-7 * surface.diagonal) break;
  }
}

}  // namespace

void find_symmetric_pairs(const std::vector<Vec3>& points,
                          const std::vector<std::array<std::size_t, 3>>& triangles,
                          Symmetry_relation& relation, double tolerance, bool refit,
                          std::size_t max_pairs) {
  check_transformation(relation);
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Input_error("symmetric pairs: the tolerance must be positive");
  const Surface surface(points, triangles);
  const double absolute = tolerance * surface.diagonal, cos_normal = std::cos(radians(20));
  if (refit) refit_to_surface(surface, relation, absolute, cos_normal);
  fill_support(surface, relation, surface.used, surface.used, absolute, cos_normal, max_pairs);
}

std::vector<Surface_pair> symmetric_surface_pairs(
    const std::vector<Vec3>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
    Symmetry_relation relation, double tolerance) {
  check_transformation(relation);
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Input_error("symmetric pairs: the tolerance must be positive");
  const Surface surface(points, triangles);
  refit_to_surface(surface, relation, tolerance * surface.diagonal, std::cos(radians(20)));
  const std::vector<std::size_t>& vertices =
      relation.support.empty() ? surface.used : relation.support;
  for (std::size_t v : vertices)
    if (v >= points.size()) throw Input_error("symmetric pairs: a support vertex is out of range");
  std::vector<Surface_pair> pairs(vertices.size());
  std::vector<char> found(vertices.size());
  tbb::parallel_for(std::size_t(0), vertices.size(), [&](std::size_t i) {
    const auto hit =
        surface.closest_within(vec(image(relation, points[vertices[i]])), tolerance * surface.diagonal);
    found[i] = bool(hit);
    if (hit) pairs[i] = {vertices[i], hit->face, surface.weights_in(hit->face, hit->point)};
  });
  std::vector<Surface_pair> kept;
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (found[i]) kept.push_back(pairs[i]);
  return kept;
}

namespace {

using Point_tree = Sample_tree<Kernel::Point_3, CGAL::Search_traits_3<Kernel>>;

Point_tree tree_of(const std::vector<Vec3>& points, const std::vector<std::size_t>& ids) {
  std::vector<Kernel::Point_3> keys;
  for (std::size_t v : ids) keys.emplace_back(points[v][0], points[v][1], points[v][2]);
  return Point_tree(ids, keys);
}

std::size_t nearest(const Point_tree& tree, const Vector& x, std::vector<std::size_t>& scratch) {
  tree.nearest(Kernel::Point_3(x(0), x(1), x(2)), 1, scratch);
  return scratch.front();
}

// RMS of the distances from the images of `from` to the nearest `to` and
// from the pre-images of `to` to the nearest `from`
double symmetric_residual(const std::vector<Vec3>& points, const Symmetry_relation& motion,
                          const std::vector<std::size_t>& from, const std::vector<std::size_t>& to,
                          const Point_tree& from_tree, const Point_tree& to_tree) {
  std::vector<std::size_t> scratch;
  double sum = 0;
  for (std::size_t v : from) {
    const Vector y = transformed(motion, vec(points[v]), false);
    sum += (y - vec(points[nearest(to_tree, y, scratch)])).squaredNorm();
  }
  for (std::size_t v : to) {
    const Vector y = transformed(motion, vec(points[v]), true);
    sum += (y - vec(points[nearest(from_tree, y, scratch)])).squaredNorm();
  }
  return std::sqrt(sum / double(from.size() + to.size()));
}

struct Principal_axes {
  Vector centroid;
  Matrix axes;       // columns, by increasing variance
  Vector variances;  // along the axes, increasing
};

Principal_axes principal_axes(const std::vector<Vec3>& points,
                              const std::vector<std::size_t>& ids) {
  Vector centroid = Vector::Zero();
  for (std::size_t v : ids) centroid += vec(points[v]);
  centroid /= double(ids.size());
  Matrix scatter = Matrix::Zero();
  for (std::size_t v : ids) {
    const Vector d = vec(points[v]) - centroid;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(scatter);
  return {centroid, eigen.eigenvectors(), eigen.eigenvalues() / double(ids.size())};
}

// nearest-vertex ICP from `motion`, pairing every `from` vertex
void icp(const std::vector<Vec3>& points, const std::vector<std::size_t>& from,
         const Point_tree& to_tree, Symmetry_relation& motion) {
  std::vector<std::size_t> scratch;
  std::vector<std::array<Vec3, 2>> pairs(from.size());
  for (int round = 0; round < 30; ++round) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      const Vector y = transformed(motion, vec(points[from[i]]), false);
      pairs[i] = {points[from[i]], points[nearest(to_tree, y, scratch)]};
    }
    const Symmetry_relation before = motion;
    fit_transformation(motion, pairs);
    if ((mat(before.rotation) - mat(motion.rotation)).norm() < 1e-12 &&
        (vec(before.translation) - vec(motion.translation)).norm() < 1e-12)
      break;
  }
  motion.pairs = pairs;
}

}  // namespace

Symmetry_relation fit_rigid_pair(const std::vector<Vec3>& points,
                                 const std::vector<std::size_t>& from,
                                 const std::vector<std::size_t>& to, double tolerance) {
  if (from.empty() || to.empty()) throw Input_error("rigid pair: both regions need vertices");
  for (const auto* ids : {&from, &to})
    for (std::size_t v : *ids) {
      if (v >= points.size()) throw Input_error("rigid pair: a vertex index is out of range");
      for (double c : points[v])
        if (!std::isfinite(c)) throw Input_error("rigid pair: a vertex is not finite");
    }
  if (!(tolerance > 0)) throw Input_error("rigid pair: the tolerance must be positive");
  const Point_tree from_tree = tree_of(points, from), to_tree = tree_of(points, to);
  const Principal_axes a = principal_axes(points, from), b = principal_axes(points, to);
  // a motion is determined by three points not on a line
  for (const Principal_axes* axes : {&a, &b})
    if (!(axes->variances(1) > 1e-12 * axes->variances(2)))
      throw Input_error("rigid pair: a region needs three vertices not on one line");

  // the identity and the four proper rotations taking a's axes to b's
  std::vector<Matrix> starts{Matrix::Identity()};
  const double handedness = a.axes.determinant() * b.axes.determinant();
  for (double s0 : {1.0, -1.0})
    for (double s1 : {1.0, -1.0})
      starts.push_back(b.axes * Vector(s0, s1, s0 * s1 * handedness).asDiagonal() *
                       a.axes.transpose());

  std::vector<Vec3> region;
  for (std::size_t v : from) region.push_back(points[v]);
  const double diagonal = bounding_box(region).diagonal();
  Symmetry_relation best;
  double best_residual = std::numeric_limits<double>::infinity();
  // in start order, so that of equally good fits (a part with symmetries of
  // its own) the one from the identity rotation is kept
  for (const Matrix& R : starts) {
    Symmetry_relation motion;
    motion.type = Symmetry_type::rigid;
    motion.rotation = to_mat3(R);
    motion.translation = to_vec3(b.centroid - R * a.centroid);
    icp(points, from, to_tree, motion);
    const double residual = symmetric_residual(points, motion, from, to, from_tree, to_tree);
    if (residual < best_residual - 1e-9 * diagonal) {
      best_residual = residual;
      best = motion;
    }
  }
  if (!(best_residual <= tolerance * diagonal))
    throw Input_error("rigid pair: the regions are not congruent (RMS residual " +
                      std::to_string(best_residual / diagonal) + " of the diagonal)");
  // the same region twice, or two that overlap so much that the identity
  // relates them, would give a relation that keeps nothing
  const Vector moved = mat(best.rotation) * a.centroid + vec(best.translation) - a.centroid;
  if (Eigen::AngleAxisd(mat(best.rotation)).angle() < 1e-6 && moved.norm() < tolerance * diagonal)
    throw Input_error("rigid pair: the regions coincide (the motion between them is the identity)");
  best.support = from;
  best.support.insert(best.support.end(), to.begin(), to.end());
  std::sort(best.support.begin(), best.support.end());
  best.support.erase(std::unique(best.support.begin(), best.support.end()), best.support.end());
  return best;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
