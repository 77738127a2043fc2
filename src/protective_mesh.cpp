// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The only translation unit that instantiates Mesh_3 (about 100 s and 4 GB to
// compile); everything downstream sees plain arrays.
#include <CGAL/Content_aware_resizing_3/internal/nearest_point_tree.h>
#include <CGAL/Content_aware_resizing_3/protective_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <unordered_map>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace {

// degrees: where Mesh_3's perturbation and exudation stop
constexpr double min_dihedral_bound = 12;

using K = Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Box_surface = Surface_mesh<Point>;
using Domain = Polyhedral_mesh_domain_with_features_3<K, Box_surface>;
using Tr = Mesh_triangulation_3<Domain, Default, Sequential_tag>::type;
using C3t3 = Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = Mesh_criteria_3<Tr>;

// Mean tet volume per cubed cell_size bound, measured on Mesh_3 output with
// radius-edge ratio 3 after perturb + exude (see bench/RESULTS.md); used to
// pick the element size that gives the requested number of tets.
constexpr double tet_volume_per_cubed_size = 0.23;

Box_surface triangulated_box(const Axis_box& b) {
  Box_surface m;
  std::array<Box_surface::Vertex_index, 8> v;
  for (int i = 0; i < 8; ++i)
    v[i] = m.add_vertex(Point(i & 1 ? b.max[0] : b.min[0], i & 2 ? b.max[1] : b.min[1],
                              i & 4 ? b.max[2] : b.min[2]));
  // each face as two outward triangles (corner bits: x=1, y=2, z=4)
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    m.add_face(v[q[0]], v[q[1]], v[q[2]]);
    m.add_face(v[q[0]], v[q[2]], v[q[3]]);
  }
  return m;
}

// Element size: coarse far away, finer within reach of the model, finest at
// important samples, growing linearly with distance (the grading).
struct Sizing {
  std::shared_ptr<const internal::Nearest_point_tree> to_model, to_important;
  double coarse = 1, model_size = 1, important_size = 1, grading = 0.5;

  double operator()(const Point& p) const {
    const Vec3 q{p.x(), p.y(), p.z()};
    return graded(*to_model, model_size, q, graded(*to_important, important_size, q, coarse));
  }
  template <typename Index>
  double operator()(const Point& p, int, const Index&) const {
    return (*this)(p);
  }
  // the smaller of `h` and `size` graded by the distance to the nearest
  // point: the search stops a little beyond where the graded size reaches
  // `h`, so that a distance it returns below that bound is the exact one
  // (Mesh_3 asks about 180000 times for a 50k-tet mesh, mostly far from the
  // model)
  double graded(const internal::Nearest_point_tree& points, double size, const Vec3& q,
                double h) const {
    if (points.empty() || !(size < h)) return h;
    const double reach = (h - size) / grading, bound = reach * reach * (1 + 1e-12);
    const double d2 = points.squared_distance(q, bound);
    return d2 >= bound ? h : std::min(h, size + grading * std::sqrt(d2));
  }
};

// Sizing whose coarse size is `coarse`, the others in fixed ratio to it.
void set_scale(Sizing& s, double coarse, double refinement) {
  s.coarse = coarse;
  s.important_size = coarse / refinement;
  s.model_size = coarse / std::sqrt(refinement);
}

// Chooses the coarse size so that the expected number of tets, integrated
// over a grid of the box, meets the target (bisection on a log scale).
void fit_sizing_to_tet_count(Sizing& s, const Axis_box& box, std::size_t target,
                             double refinement) {
  constexpr int n = 20;
  std::vector<double> d_model, d_imp;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Point p(box.min[0] + (i + 0.5) / n * box.extent(0),
                      box.min[1] + (j + 0.5) / n * box.extent(1),
                      box.min[2] + (k + 0.5) / n * box.extent(2));
        const Vec3 q{p.x(), p.y(), p.z()};
        d_model.push_back(s.to_model->empty() ? 1e300 : std::sqrt(s.to_model->squared_distance(q)));
        d_imp.push_back(s.to_important->empty() ? 1e300
                                                : std::sqrt(s.to_important->squared_distance(q)));
      }
  const double cell_volume = box.extent(0) * box.extent(1) * box.extent(2) / (n * n * n);
  auto expected_tets = [&](double coarse) {
    set_scale(s, coarse, refinement);
    double count = 0;
    for (std::size_t c = 0; c < d_model.size(); ++c) {
      const double h = std::min({s.coarse, s.model_size + s.grading * d_model[c],
                                 s.important_size + s.grading * d_imp[c]});
      count += cell_volume / (tet_volume_per_cubed_size * h * h * h);
    }
    return count;
  };
  double lo = 1e-4 * box.diagonal(), hi = box.diagonal();
  for (int it = 0; it < 60; ++it) {
    const double mid = std::sqrt(lo * hi);
    (expected_tets(mid) > double(target) ? lo : hi) = mid;
  }
  set_scale(s, hi, refinement);
}

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Mesh_3 puts face vertices within an ulp of the face, sometimes outside:
// puts them on it and records which faces each vertex is on.
void snap_to_box_faces(Protective_mesh& mesh, const Axis_box& box) {
  const double tolerance = 1e-9 * box.diagonal();
  mesh.box_faces.assign(mesh.points.size(), 0);
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    for (int a = 0; a < 3; ++a) {
      double& x = mesh.points[v][a];
      if (std::abs(x - box.min[a]) <= tolerance) {
        x = box.min[a];
        mesh.box_faces[v] |= 1u << (2 * a);
      } else if (std::abs(x - box.max[a]) <= tolerance) {
        x = box.max[a];
        mesh.box_faces[v] |= 1u << (2 * a + 1);
      }
    }
}

// The mesh and its reflection about the plane x_axis = plane, which must be
// the max face of `half` along `axis`: the face's vertices are shared and
// the reflected tetrahedra reoriented.
Protective_mesh mirrored(const Protective_mesh& half, int axis, double plane) {
  Protective_mesh mesh = half;
  const std::size_t n = half.points.size();
  std::vector<std::size_t> image(n);
  for (std::size_t v = 0; v < n; ++v) {
    if (half.on_max_face(v, axis)) {  // on the plane: its own image
      image[v] = v;
      mesh.box_faces[v] &= static_cast<unsigned char>(~(1u << (2 * axis + 1)));
      continue;
    }
    image[v] = mesh.points.size();
    Vec3 p = half.points[v];
    p[axis] = 2 * plane - p[axis];
    mesh.points.push_back(p);
    unsigned char faces = half.box_faces[v];
    if (half.on_min_face(v, axis)) faces = static_cast<unsigned char>(faces ^ (3u << (2 * axis)));
    mesh.box_faces.push_back(faces);
  }
  for (const auto& t : half.tets)  // a reflection reverses orientation
    mesh.tets.push_back({image[t[0]], image[t[1]], image[t[3]], image[t[2]]});
  for (auto& other : mesh.mirror_vertex) {  // the mirrors commute
    if (other.empty()) continue;
    other.resize(mesh.points.size());
    for (std::size_t v = 0; v < n; ++v) other[image[v]] = image[other[v]];
  }
  auto& own = mesh.mirror_vertex[axis];
  own.resize(mesh.points.size());
  for (std::size_t v = 0; v < n; ++v) {
    own[v] = image[v];
    own[image[v]] = v;
  }
  mesh.box.max[axis] = 2 * plane - half.box.min[axis];
  return mesh;
}

}  // namespace

double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(cross(sub(b, a), sub(c, a)), sub(d, a)) / 6.0;
}

double min_dihedral_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 p[4] = {a, b, c, d};
  // outward-or-inward normal of the face opposite each vertex, consistently inward
  Vec3 n[4];
  for (int i = 0; i < 4; ++i) {
    const Vec3 &u = p[(i + 1) % 4], &v = p[(i + 2) % 4], &w = p[(i + 3) % 4];
    n[i] = cross(sub(v, u), sub(w, u));
    if (dot(n[i], sub(p[i], u)) < 0) n[i] = {-n[i][0], -n[i][1], -n[i][2]};
  }
  double smallest = 180;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const double cosine = -dot(n[i], n[j]) / std::sqrt(dot(n[i], n[i]) * dot(n[j], n[j]));
      smallest = std::min(smallest, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI);
    }
  return smallest;
}

double min_dihedral_angle_deg(const Protective_mesh& mesh) {
  double smallest = 180;
  for (const auto& t : mesh.tets) {
    const auto& P = mesh.points;
    smallest = std::min(smallest, min_dihedral_angle_deg(P[t[0]], P[t[1]], P[t[2]], P[t[3]]));
  }
  return smallest;
}

Protective_mesh make_protective_mesh(const Axis_box& box, double model_diagonal,
                                     const std::vector<Vec3>& samples,
                                     const std::vector<double>& sample_importance,
                                     const Protective_mesh_options& options) {
  if (!(options.refinement >= 1)) throw Input_error("refinement must be at least 1");
  if (options.target_tets < 100) throw Input_error("the protective mesh needs at least 100 tets");
  if (!(options.grading >= 0) || !std::isfinite(options.grading))
    throw Input_error("the grading of the protective mesh must be finite and not negative");
  // Mesh_3 is not scale-free (a model 1e-30 across crashed it), so it meshes
  // a copy scaled by a power of two, exact both ways, whose box diagonal
  // lies in [1, 2)
  int exponent = 0;
  std::frexp(box.diagonal(), &exponent);
  const double to_unit = std::ldexp(1.0, 1 - exponent), from_unit = std::ldexp(1.0, exponent - 1);
  auto unit_point = [&](const Vec3& p) -> Vec3 {
    return {p[0] * to_unit, p[1] * to_unit, p[2] * to_unit};
  };
  std::vector<Vec3> model_points, important_points;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    model_points.push_back(unit_point(samples[i]));
    if (sample_importance[i] >= 0.5) important_points.push_back(model_points.back());
  }
  // with mirror axes, only the part below each mid-plane is meshed
  Axis_box part = box;
  for (int a = 0; a < 3; ++a)
    if (options.mirror_axes[a]) part.max[a] = box.center(a);
  Axis_box unit_box = box, unit_part = part;
  for (int a = 0; a < 3; ++a) {
    unit_box.min[a] *= to_unit, unit_box.max[a] *= to_unit;
    unit_part.min[a] *= to_unit, unit_part.max[a] *= to_unit;
  }

  Sizing sizing;
  sizing.to_model = std::make_shared<const internal::Nearest_point_tree>(model_points);
  sizing.to_important = std::make_shared<const internal::Nearest_point_tree>(important_points);
  sizing.grading = options.grading;
  fit_sizing_to_tet_count(sizing, unit_box, options.target_tets, options.refinement);
  Box_surface surface = triangulated_box(unit_part);
  Domain domain(surface);
  domain.detect_features();
  namespace p = CGAL::parameters;
  Criteria criteria(p::edge_size = sizing, p::facet_angle = 25, p::facet_size = sizing,
                    p::facet_distance = 1e-3 * model_diagonal * to_unit, p::cell_radius_edge_ratio = 3,
                    p::cell_size = sizing);
  // Perturbation and exudation stop at a smallest dihedral angle of 12
  // degrees, not after some time: unset, Mesh_3 limits them by the
  // refinement's own wall time, so the mesh changed with the machine's load
  // (7763-7769 tets for one input in 8 runs side by side). 12 degrees is what
  // the time limits reached; without a bound they reach about the same at
  // twice the time (bench/RESULTS.md).
  C3t3 c3t3 = make_mesh_3<C3t3>(
      domain, criteria, p::perturb(p::time_limit = 0, p::sliver_bound = min_dihedral_bound),
      p::exude(p::time_limit = 0, p::sliver_bound = min_dihedral_bound), p::no_lloyd(),
      p::no_odt());

  Protective_mesh mesh;
  mesh.box = part;
  std::unordered_map<Tr::Vertex_handle, std::size_t> index;
  auto index_of = [&](Tr::Vertex_handle v) {
    auto [it, inserted] = index.emplace(v, mesh.points.size());
    if (inserted) {
      const Point& q = v->point().point();
      mesh.points.push_back({q.x() * from_unit, q.y() * from_unit, q.z() * from_unit});
    }
    return it->second;
  };
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    mesh.tets.push_back({index_of(c->vertex(0)), index_of(c->vertex(1)), index_of(c->vertex(2)),
                         index_of(c->vertex(3))});
  snap_to_box_faces(mesh, part);
  // A sliver lying on a box face, all four vertices on it, is flat once
  // snapped: its det J is 0/0 and turned a whole solve into NaN (random
  // scene 57, bench/RESULTS.md). It has no volume, and the tetrahedra on
  // its other two faces then bound the box there.
  mesh.tets.erase(std::remove_if(mesh.tets.begin(), mesh.tets.end(),
                                 [&](const auto& t) {
                                   return (mesh.box_faces[t[0]] & mesh.box_faces[t[1]] &
                                           mesh.box_faces[t[2]] & mesh.box_faces[t[3]]) != 0;
                                 }),
                  mesh.tets.end());
  for (auto& t : mesh.tets)
    if (signed_volume(mesh.points, t) < 0) std::swap(t[2], t[3]);
  for (int a = 0; a < 3; ++a)
    if (options.mirror_axes[a]) mesh = mirrored(mesh, a, part.max[a]);
  mesh.box = box;
  snap_to_box_faces(mesh, box);  // the reflected min faces, within rounding of the max ones

  double volume = 0;
  for (const auto& t : mesh.tets) volume += signed_volume(mesh.points, t);
  mesh.min_dihedral_deg = min_dihedral_angle_deg(mesh);
  const double box_volume = box.extent(0) * box.extent(1) * box.extent(2);
  if (mesh.tets.empty() || std::abs(volume - box_volume) > 1e-8 * box_volume) {
    std::ostringstream what;  // relative, so that huge or tiny models give a short line
    what << "the protective mesh does not fill its box (volume off by " << std::setprecision(3)
         << 100 * std::abs(volume - box_volume) / box_volume << "%)";
    throw Resizing_failure(what.str());
  }
  return mesh;
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
