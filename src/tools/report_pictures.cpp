// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "report_pictures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {
namespace {

constexpr int panel_width = 520;
const View camera;  // the report's one camera
const Rgb grey{{200, 200, 200}}, orange{{240, 140, 30}}, blue{{40, 110, 220}};

// `points` turned rigidly so that axis `up` points up the pictures (the
// camera's z): y up turns about x, x up about y
std::vector<Vec3> upright(const std::vector<Vec3>& points, int up) {
  std::vector<Vec3> turned(points);
  if (up == 1)
    for (Vec3& p : turned) p = {p[0], -p[2], p[1]};
  if (up == 0)
    for (Vec3& p : turned) p = {-p[2], p[1], p[0]};
  return turned;
}

Axis_box frame_of(const std::vector<const std::vector<Vec3>*>& models) {
  Axis_box frame = bounding_box(*models[0]);
  for (const auto* model : models) {
    const Axis_box box = bounding_box(*model);
    for (int a = 0; a < 3; ++a) {
      frame.min[a] = std::min(frame.min[a], box.min[a]);
      frame.max[a] = std::max(frame.max[a], box.max[a]);
    }
  }
  return frame;
}

// `value` in at most `digits` significant digits: 1.5, 0.012, 2e+03
std::string number(double value, int digits = 3) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

// `value` rounded to a thousandth of `size`, so that -0.000393 on a model 2
// across reads 0
double rounded(double value, double size) {
  const double step = 1e-3 * size;
  return step > 0 ? std::round(value / step) * step + 0.0 : value;
}

// a short name of the relation, to fit over a panel of a model `size` across
std::string relation_title(const Symmetry_relation& r, double size) {
  if (r.type == Symmetry_type::reflection) {
    for (int a = 0; a < 3; ++a)
      if (std::abs(r.normal[a]) > 0.9999)
        return std::string("mirror ") + "xyz"[a] + " = " +
               number(rounded(r.offset * r.normal[a], size));
    return "mirror, normal (" + number(r.normal[0], 2) + ", " + number(r.normal[1], 2) + ", " +
           number(r.normal[2], 2) + ")";
  }
  const double trace = r.rotation[0][0] + r.rotation[1][1] + r.rotation[2][2];
  const double degrees = std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0)) * 180 / M_PI;
  const Vec3& t = r.translation;
  const double shift = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  return degrees < 0.5 ? "rigid: shift " + number(rounded(shift, size))
                       : "rigid: turn " + number(std::round(degrees)) + " deg";
}

// The vertices a relation relates, coloured as symmetry_picture() says. The
// sides of a rigid motion: those its support's centroid c moves away from
// (orange) and towards (blue), split by the plane through c across the
// centroid's motion; all orange if it hardly moves (a turn about c).
std::vector<Rgb> relation_colours(const std::vector<Vec3>& input, const Symmetry_relation& r,
                                  double size) {
  Vec3 normal = r.normal, c{{0, 0, 0}};
  double offset = r.offset;
  if (r.type == Symmetry_type::rigid) {
    for (std::size_t v : r.support)
      for (int a = 0; a < 3; ++a) c[a] += input[v][a] / double(r.support.size());
    double length = 0;
    for (int a = 0; a < 3; ++a) {
      normal[a] = r.translation[a] - c[a];
      for (int b = 0; b < 3; ++b) normal[a] += r.rotation[a][b] * c[b];
      length += normal[a] * normal[a];
    }
    length = std::sqrt(length);
    for (int a = 0; a < 3; ++a) normal[a] = length > 1e-3 * size ? normal[a] / length : 0;
    offset = normal[0] * c[0] + normal[1] * c[1] + normal[2] * c[2];
  }
  std::vector<Rgb> colours(input.size(), grey);
  for (std::size_t v : r.support) {
    if (v >= input.size()) continue;  // not a vertex of this model
    const Vec3& p = input[v];
    const double side = normal[0] * p[0] + normal[1] * p[1] + normal[2] * p[2] - offset;
    colours[v] = side > 0 ? blue : orange;
  }
  return colours;
}

}  // namespace

Image fields_picture(const std::vector<Vec3>& model, const Triangles& triangles,
                     const std::vector<Field>& fields, int up) {
  const std::vector<Vec3> points = upright(model, up);
  const Axis_box frame = bounding_box(points);
  const int height = fitting_height(frame, camera, panel_width);
  std::vector<Image> panels;
  std::vector<std::string> titles;
  for (const Field& f : fields) {
    panels.push_back(render_mesh(points, triangles, heat_colours(*f.values, 0, 1),
                                 Colour_binding::per_vertex, frame, camera, panel_width, height));
    titles.push_back(f.name);
  }
  return append_legend(compose_panels(panels, titles), "per-vertex value", 0, 1);
}

Image resizing_picture(const std::vector<Vec3>& input_model, const std::vector<Vec3>& naive_model,
                       const std::vector<Vec3>& result_model, const Triangles& triangles,
                       const Vec3& scale, int up) {
  const std::vector<Vec3> input = upright(input_model, up), naive = upright(naive_model, up),
                          result = upright(result_model, up);
  const Axis_box frame = frame_of({&input, &naive, &result});
  const int height = fitting_height(frame, camera, panel_width);
  std::vector<Image> panels;
  for (const auto* model : {&input, &naive, &result})
    panels.push_back(render_mesh(*model, triangles, {}, Colour_binding::per_vertex, frame, camera,
                                 panel_width, height));
  return compose_panels(
      panels, {"input", "naive scaling", "content-aware"},
      "resized " + number(scale[0]) + " x " + number(scale[1]) + " x " + number(scale[2]));
}

double distortion_colour_max(const std::vector<double>& naive_anisotropy) {
  std::vector<double> sorted;
  for (double a : naive_anisotropy)
    if (std::isfinite(a)) sorted.push_back(a);
  if (sorted.empty()) return 1;
  const auto rank = sorted.begin() + std::ptrdiff_t(0.98 * double(sorted.size() - 1));
  std::nth_element(sorted.begin(), rank, sorted.end());
  return *rank > 1e-6 ? *rank : 1.0;
}

Image distortion_picture(const std::vector<Vec3>& naive_model,
                         const std::vector<Vec3>& result_model, const Triangles& triangles,
                         const std::vector<double>& naive_anisotropy,
                         const std::vector<double>& result_anisotropy, double colour_max, int up) {
  const std::vector<Vec3> naive = upright(naive_model, up), result = upright(result_model, up);
  const Axis_box frame = frame_of({&naive, &result});
  const int height = fitting_height(frame, camera, panel_width);
  std::vector<Image> panels;
  for (const auto& [model, anisotropy] :
       {std::pair{&naive, &naive_anisotropy}, std::pair{&result, &result_anisotropy}})
    panels.push_back(render_mesh(*model, triangles, heat_colours(*anisotropy, 0, colour_max),
                                 Colour_binding::per_face, frame, camera, panel_width, height));
  return append_legend(
      compose_panels(panels, {"naive scaling", "content-aware"}, "distortion: dark kept its shape"),
      "per-face anisotropy s1/s2 - 1", 0, colour_max);
}

Image protective_mesh_picture(const Protective_mesh& mesh, const std::vector<Vec3>& deformed,
                              const std::vector<double>& importance, int up) {
  // the tets beyond the mid-plane of the box across the horizontal axis that
  // faces the camera most, chosen at rest, and the faces where they meet
  // the removed ones: the cut runs through the middle of the model
  const std::vector<Vec3> rest = upright(mesh.points, up);
  const Axis_box box = bounding_box(rest);
  const Vec3 towards_camera = view_direction(camera);
  const int across = std::abs(towards_camera[0]) > std::abs(towards_camera[1]) ? 0 : 1;
  std::vector<std::array<std::size_t, 3>> faces;
  for (const auto& t : mesh.tets) {
    const double centroid =
        (rest[t[0]][across] + rest[t[1]][across] + rest[t[2]][across] + rest[t[3]][across]) / 4;
    if ((centroid - box.center(across)) * towards_camera[across] > 0) continue;
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::size_t, 3> face;
      for (int k = 0, i = 0; k < 4; ++k)
        if (k != skip) face[std::size_t(i++)] = t[std::size_t(k)];
      std::sort(face.begin(), face.end());
      faces.push_back(face);
    }
  }
  std::sort(faces.begin(), faces.end());
  Triangles boundary;  // the faces of one kept tet only
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j] == faces[i]) ++j;
    if (j - i == 1) boundary.push_back(faces[i]);
    i = j;
  }
  const std::vector<Vec3> moved = upright(deformed, up);
  const Axis_box frame = frame_of({&rest, &moved});
  const int height = fitting_height(frame, camera, panel_width);
  const std::vector<Rgb> colours = heat_colours(importance, 0, 1);
  std::vector<Image> panels;
  for (const auto* points : {&rest, &moved})
    panels.push_back(render_mesh(*points, boundary, colours, Colour_binding::per_vertex, frame,
                                 camera, panel_width, height));
  return append_legend(
      compose_panels(panels, {"at rest", "deformed"}, "protective mesh, cut through the middle"),
      "importance of the mesh's vertices", 0, 1);
}

Image symmetry_picture(const std::vector<Vec3>& model, const Triangles& triangles,
                       const std::vector<Symmetry_relation>& relations, int up,
                       std::size_t max_panels) {
  const std::vector<Vec3> input = upright(model, up);  // shown; the relations act on `model`
  const Axis_box frame = bounding_box(input);
  const double size = frame.diagonal();
  const int height = fitting_height(frame, camera, panel_width);
  std::vector<Image> panels;
  std::vector<std::string> titles;
  for (std::size_t k = 0; k < relations.size() && k < max_panels; ++k) {
    panels.push_back(render_mesh(input, triangles, relation_colours(model, relations[k], size),
                                 Colour_binding::per_vertex, frame, camera, panel_width, height));
    titles.push_back(relation_title(relations[k], size));
  }
  if (panels.empty()) {
    panels.push_back(render_mesh(input, triangles, {}, Colour_binding::per_vertex, frame, camera,
                                 panel_width, height));
    return compose_panels(panels, {"input"}, "no symmetry detected or given");
  }
  std::string heading = "symmetries found or given";
  if (relations.size() > panels.size())
    heading = "the first " + std::to_string(panels.size()) + " of " +
              std::to_string(relations.size()) + " symmetries found or given";
  return append_key(compose_panels(panels, titles, heading),
                    {{orange, "one side"}, {blue, "its image"}, {grey, "not related"}});
}

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL
