// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "render.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "bitmap_font.h"

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {
namespace {

const double pi = 3.14159265358979323846;
const double infinity = std::numeric_limits<double>::infinity();

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 minus(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

Vec3 normalized(const Vec3& v) {
  const double n = std::sqrt(dot(v, v));
  return {{v[0] / n, v[1] / n, v[2] / n}};
}

// Clamps before converting: a projected coordinate may be far outside int's range.
int clamped_index(double v, int lo, int hi) {
  if (!(v > lo)) return lo;
  return v >= hi ? hi : int(v);
}

std::uint8_t to_byte(double v) { return std::uint8_t(std::clamp(v, 0.0, 255.0) + 0.5); }

// Orthographic projection to the sample grid: x right, y down, depth growing
// towards the camera.
struct Camera {
  Vec3 centre{}, right{}, up{}, toward{};
  double scale = 1;  // samples per model unit
  double x0 = 0, y0 = 0;

  std::array<double, 3> project(const Vec3& p) const {
    const Vec3 d = minus(p, centre);
    return {{x0 + scale * dot(d, right), y0 - scale * dot(d, up), dot(d, toward)}};
  }
};

// The camera axes of `view`; `right` is horizontal whatever the elevation, so
// that looking straight down is not degenerate.
Camera oriented_camera(const View& view) {
  Camera camera;
  camera.toward = view_direction(view);
  const double azimuth = view.azimuth_deg * pi / 180;
  camera.right = {{std::cos(azimuth), std::sin(azimuth), 0}};
  camera.up = cross(camera.toward, camera.right);
  return camera;
}

// Half the width and height of the box as `camera` sees it: the box is
// symmetric about its centre, and so is its projection.
std::array<double, 2> projected_half_extents(const Axis_box& box, const Camera& camera) {
  std::array<double, 2> half{{0, 0}};
  for (int corner = 0; corner < 8; ++corner) {
    Vec3 d;
    for (int i = 0; i < 3; ++i) d[i] = ((corner >> i) & 1 ? 0.5 : -0.5) * box.extent(i);
    half[0] = std::max(half[0], std::abs(dot(d, camera.right)));
    half[1] = std::max(half[1], std::abs(dot(d, camera.up)));
  }
  return half;
}

double usable_part(double margin) { return 1 - 2 * std::clamp(margin, 0.0, 0.45); }

Camera frame_camera(const Axis_box& frame, const View& view, int width, int height, double margin) {
  Camera camera = oriented_camera(view);
  for (int i = 0; i < 3; ++i) camera.centre[i] = frame.center(i);
  const auto [half_x, half_y] = projected_half_extents(frame, camera);
  double scale = infinity;
  if (half_x > 0) scale = std::min(scale, usable_part(margin) * width / (2 * half_x));
  if (half_y > 0) scale = std::min(scale, usable_part(margin) * height / (2 * half_y));
  camera.scale = std::isfinite(scale) ? scale : 1;  // any scale shows a point
  camera.x0 = 0.5 * width;
  camera.y0 = 0.5 * height;
  return camera;
}

// A band of rows of the supersampled picture. The picture is drawn band by
// band in one small buffer: a full-size one costs more in fresh memory pages
// than the drawing itself.
struct Samples {
  int width, first_row = 0, rows = 0;
  Rgb background;
  std::vector<float> depth;  // -infinity where nothing is drawn
  std::vector<Rgb> colour;
  std::vector<std::uint32_t> face;  // triangle drawn at each sample (models have < 2^32)

  Samples(int w, int max_rows, const Rgb& background_colour)
      : width(w),
        background(background_colour),
        depth(std::size_t(w) * std::size_t(max_rows)),
        colour(depth.size()),
        face(depth.size()) {}

  // clears the buffer to hold rows [first, last)
  void reset(int first, int last) {
    first_row = first;
    rows = last - first;
    const std::size_t n = std::size_t(width) * std::size_t(rows);
    std::fill_n(depth.begin(), n, -float(infinity));
    std::fill_n(colour.begin(), n, background);
  }
  std::size_t index(int x, int y) const {
    return std::size_t(y - first_row) * std::size_t(width) + std::size_t(x);
  }
};

using Shaded = std::array<float, 3>;

// Scan-converts one projected triangle: each row's span is solved from the
// three barycentric inequalities, which clips to the grid for free.
void rasterize(Samples& out, std::uint32_t face, const std::array<std::array<double, 3>, 3>& v,
               const std::array<Shaded, 3>& c) {
  const double d1x = v[1][0] - v[0][0], d1y = v[1][1] - v[0][1];
  const double d2x = v[2][0] - v[0][0], d2y = v[2][1] - v[0][1];
  const double area = d1x * d2y - d2x * d1y;
  if (!(std::abs(area) > 1e-12)) return;  // seen edge-on
  const double min_y = std::min({v[0][1], v[1][1], v[2][1]});
  const double max_y = std::max({v[0][1], v[1][1], v[2][1]});
  const int last_row = out.first_row + out.rows;
  const int y_begin = clamped_index(std::ceil(min_y - 0.5), out.first_row, last_row);
  const int y_end = clamped_index(std::floor(max_y - 0.5) + 1, out.first_row, last_row);
  // barycentrics of v1 and v2 at offset (u, w) from v0: l1 = a1 u + b1, l2 = a2 u + b2
  const double a1 = d2y / area, a2 = -d1y / area;
  // tolerance so that no pixel falls between two triangles sharing an edge
  const double tolerance = 1e-9;
  for (int y = y_begin; y < y_end; ++y) {
    const double w = y + 0.5 - v[0][1];
    const double b1 = -w * d2x / area, b2 = w * d1x / area;
    double lo = -infinity, hi = infinity;
    auto keep_non_negative = [&](double a, double b) {
      b += tolerance;
      if (a > 0)
        lo = std::max(lo, -b / a);
      else if (a < 0)
        hi = std::min(hi, -b / a);
      else if (b < 0)
        hi = -infinity;
    };
    keep_non_negative(a1, b1);
    keep_non_negative(a2, b2);
    keep_non_negative(-a1 - a2, 1 - b1 - b2);
    if (!(lo <= hi)) continue;
    const int x_begin = clamped_index(std::ceil(lo + v[0][0] - 0.5), 0, out.width);
    const int x_end = clamped_index(std::floor(hi + v[0][0] - 0.5) + 1, 0, out.width);
    for (int x = x_begin; x < x_end; ++x) {
      const double u = x + 0.5 - v[0][0];
      const double l1 = std::clamp(a1 * u + b1, 0.0, 1.0), l2 = std::clamp(a2 * u + b2, 0.0, 1.0);
      const double l0 = std::max(0.0, 1 - l1 - l2);
      const float depth = float(l0 * v[0][2] + l1 * v[1][2] + l2 * v[2][2]);
      const std::size_t i = out.index(x, y);
      if (!(depth > out.depth[i])) continue;
      out.depth[i] = depth;
      out.face[i] = face;
      for (int k = 0; k < 3; ++k)
        out.colour[i][k] = to_byte(l0 * c[0][k] + l1 * c[1][k] + l2 * c[2][k]);
    }
  }
}

// Darkens the samples that have, `reach` or fewer steps away in one of the
// four directions, the background or a surface more than `jump` behind them
// (the near side of a silhouette), or a triangle whose plane is at more than
// about 40 degrees to theirs (a crease, marked on the side of the lower
// triangle index so that its line is as thin as a silhouette's). Planes, not
// normals, are compared: orientation is unreliable.
// Rows [top, bottom) are drawn; the buffer holds `reach` more rows on each side
// except at the picture's border.
void draw_outlines(Samples& s, const std::vector<std::array<float, 3>>& normals, int reach,
                   float jump, int top, int bottom) {
  const Rgb ink{{35, 35, 40}};
  const float silhouette_weight = 0.8f, crease_weight = 0.5f, crease_cosine = 0.77f;
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  // only depths and triangles are read, so colours can be changed in place
  for (int y = top; y < bottom; ++y)
    for (int x = 0; x < s.width; ++x) {
      const std::size_t i = s.index(x, y);
      if (s.depth[i] == -float(infinity)) continue;
      const auto& n = normals[s.face[i]];
      float weight = 0;
      for (int k = 1; k <= reach && weight < silhouette_weight; ++k)
        for (int d = 0; d < 4; ++d) {
          const int qx = x + k * dx[d], qy = y + k * dy[d];
          if (qx < 0 || qy < s.first_row || qx >= s.width || qy >= s.first_row + s.rows) continue;
          const std::size_t q = s.index(qx, qy);
          if (s.depth[q] < s.depth[i] - jump) {
            weight = silhouette_weight;
          } else if (s.face[q] > s.face[i]) {
            const auto& m = normals[s.face[q]];
            if (std::abs(n[0] * m[0] + n[1] * m[1] + n[2] * m[2]) < crease_cosine)
              weight = std::max(weight, crease_weight);
          }
        }
      if (weight > 0)
        for (int k = 0; k < 3; ++k)
          s.colour[i][k] = to_byte((1 - weight) * s.colour[i][k] + weight * ink[k]);
    }
}

// Averages the samples of sample rows [top, bottom) into pixels.
void average(const Samples& s, int factor, int top, int bottom, Image& image) {
  const double n = double(factor) * factor;
  for (int y = top / factor; y < bottom / factor; ++y)
    for (int x = 0; x < image.width; ++x) {
      double sum[3] = {0, 0, 0};
      for (int sy = y * factor; sy < (y + 1) * factor; ++sy)
        for (int sx = x * factor; sx < (x + 1) * factor; ++sx)
          for (int k = 0; k < 3; ++k) sum[k] += s.colour[s.index(sx, sy)][k];
      image.set_pixel(x, y, {{to_byte(sum[0] / n), to_byte(sum[1] / n), to_byte(sum[2] / n)}});
    }
}

// The legend's numbers, with as many decimals as show three digits of the
// range, trailing zeros dropped; "%.3g" for huge or degenerate ranges.
std::vector<std::string> legend_numbers(const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double span = *hi - *lo, largest = std::max(std::abs(*lo), std::abs(*hi));
  const int decimals = span > 0 ? std::max(0, 2 - int(std::floor(std::log10(span)))) : -1;
  std::vector<std::string> text;
  for (double v : values) {
    char buffer[64];
    if (!std::isfinite(span) || largest >= 1e7 || decimals < 0 || decimals > 8) {
      std::snprintf(buffer, sizeof buffer, "%.3g", v);
      text.push_back(buffer);
      continue;
    }
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    std::string s = buffer;
    if (s.find('.') != std::string::npos) {
      s.erase(s.find_last_not_of('0') + 1);
      if (s.back() == '.') s.pop_back();
    }
    text.push_back(s == "-0" ? "0" : s);
  }
  return text;
}

}  // namespace

Image::Image(int w, int h, const Rgb& fill) : width(w), height(h) {
  if (w < 0 || h < 0) throw std::invalid_argument("Image: negative size");
  rgb.resize(3 * std::size_t(w) * std::size_t(h));
  for (std::size_t i = 0; i < rgb.size(); i += 3) std::copy(fill.begin(), fill.end(), &rgb[i]);
}

Rgb Image::pixel(int x, int y) const {
  const std::size_t i = 3 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
  return {{rgb[i], rgb[i + 1], rgb[i + 2]}};
}

void Image::set_pixel(int x, int y, const Rgb& colour) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  std::copy(colour.begin(), colour.end(),
            &rgb[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x))]);
}

void Image::fill_rectangle(int x, int y, int w, int h, const Rgb& colour) {
  for (int j = std::max(y, 0); j < std::min(y + h, height); ++j)
    for (int i = std::max(x, 0); i < std::min(x + w, width); ++i) set_pixel(i, j, colour);
}

void Image::paste(const Image& other, int x, int y) {
  for (int j = 0; j < other.height; ++j)
    for (int i = 0; i < other.width; ++i) set_pixel(x + i, y + j, other.pixel(i, j));
}

Vec3 view_direction(const View& view) {
  const double azimuth = view.azimuth_deg * pi / 180, elevation = view.elevation_deg * pi / 180;
  return {{std::cos(elevation) * std::sin(azimuth), -std::cos(elevation) * std::cos(azimuth),
           std::sin(elevation)}};
}

int fitting_height(const Axis_box& frame, const View& view, int width) {
  const auto [half_x, half_y] = projected_half_extents(frame, oriented_camera(view));
  // the margins take the same part of both sizes, so only the aspect ratio matters
  const double height = half_x > 0 ? std::round(width * half_y / half_x) : width;
  return int(std::clamp(height, 1.0, 2.0 * width));
}

Image render_mesh(const std::vector<Vec3>& points,
                  const std::vector<std::array<std::size_t, 3>>& triangles,
                  const std::vector<Rgb>& colours, Colour_binding binding, const Axis_box& frame,
                  const View& view, int width, int height, const Render_options& options) {
  auto fail = [](const std::string& why) { throw std::invalid_argument("render_mesh: " + why); };
  if (width < 1 || height < 1) fail("picture size below 1");
  if (options.supersampling < 1) fail("supersampling below 1");
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(frame.min[i]) || !std::isfinite(frame.max[i])) fail("non-finite frame");
  if (!colours.empty()) {
    const std::size_t expected =
        binding == Colour_binding::per_vertex ? points.size() : triangles.size();
    if (colours.size() != expected)
      fail(std::to_string(colours.size()) + " colours for " + std::to_string(expected) +
           (binding == Colour_binding::per_vertex ? " vertices" : " triangles"));
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t v : triangles[t])
      if (v >= points.size())
        fail("triangle " + std::to_string(t) + " has vertex " + std::to_string(v) +
             " out of range");

  const int factor = options.supersampling;
  const Camera camera = frame_camera(frame, view, width * factor, height * factor, options.margin);
  // a key light above and left of the camera: it tells apart the faces of a box (top
  // brightest, then the side facing the viewer) which a light at the eye lights alike
  Vec3 light;
  for (int i = 0; i < 3; ++i)
    light[i] = camera.toward[i] + 0.8 * camera.up[i] - 0.4 * camera.right[i];
  light = normalized(light);
  const double shading =
      std::clamp(colours.empty() ? options.plain_shading : options.colour_shading, 0.0, 1.0);

  const int sample_height = height * factor, band = 64 * factor, reach = factor;
  const int bands = (sample_height + band - 1) / band;
  // every vertex projected once; per triangle its unit normal (for creases) and its
  // brightness; per band the triangles it needs, in input order so that depth ties
  // resolve alike in every band
  std::vector<std::array<double, 3>> projected(points.size());
  for (std::size_t v = 0; v < points.size(); ++v) projected[v] = camera.project(points[v]);
  std::vector<std::array<float, 3>> normals(triangles.size(), {{0, 0, 0}});
  std::vector<float> intensity(triangles.size());
  std::vector<std::vector<std::uint32_t>> triangles_of_band(static_cast<std::size_t>(bands));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& f = triangles[t];
    const Vec3 n = cross(minus(points[f[1]], points[f[0]]), minus(points[f[2]], points[f[0]]));
    const double length = std::sqrt(dot(n, n));
    if (!(length > 0) || !std::isfinite(length)) continue;  // degenerate or non-finite
    // skipped here rather than left to NaN comparisons in the rasterizer
    bool finite = true;
    for (std::size_t v : f)
      for (double x : projected[v]) finite = finite && std::isfinite(x);
    if (!finite) continue;
    for (int k = 0; k < 3; ++k) normals[t][k] = float(n[k] / length);
    intensity[t] = float(1 - shading + shading * std::abs(dot(n, light)) / length);
    // a band holds `reach` rows more on each side, for the outlines
    const auto [low, high] =
        std::minmax({projected[f[0]][1], projected[f[1]][1], projected[f[2]][1]});
    const int first = clamped_index(std::floor((low - reach) / band), 0, bands);
    const int last = clamped_index(std::floor((high + reach) / band) + 1, 0, bands);
    for (int b = first; b < last; ++b)
      triangles_of_band[std::size_t(b)].push_back(std::uint32_t(t));
  }

  Image image(width, height, options.background);
  const float jump = float(0.02 * frame.diagonal());
  Samples samples(width * factor, band + 2 * reach, options.background);
  for (int top = 0; top < sample_height; top += band) {
    const int bottom = std::min(top + band, sample_height);
    // the outlines of the band's rows look `reach` rows beyond it
    samples.reset(std::max(0, top - reach), std::min(sample_height, bottom + reach));
    for (std::uint32_t t : triangles_of_band[std::size_t(top / band)]) {
      const auto& f = triangles[t];
      const std::array<std::array<double, 3>, 3> v = {
          {projected[f[0]], projected[f[1]], projected[f[2]]}};
      std::array<Shaded, 3> shaded;
      for (int i = 0; i < 3; ++i) {
        const Rgb& c = colours.empty()                         ? options.surface
                       : binding == Colour_binding::per_vertex ? colours[f[i]]
                                                               : colours[t];
        for (int k = 0; k < 3; ++k) shaded[i][k] = c[k] * intensity[t];
      }
      rasterize(samples, t, v, shaded);
    }
    if (options.outlines) draw_outlines(samples, normals, reach, jump, top, bottom);
    average(samples, factor, top, bottom, image);
  }
  return image;
}

Rgb heat_colour(double t) {
  // viridis at t = k / 9 (matplotlib's map as sampled by viridisLite), interpolated
  static const Rgb samples[10] = {
      {{68, 1, 84}},    {{72, 40, 120}},  {{62, 74, 137}},  {{49, 104, 142}}, {{38, 130, 142}},
      {{31, 158, 137}}, {{53, 183, 121}}, {{109, 205, 89}}, {{180, 222, 44}}, {{253, 231, 37}}};
  if (std::isnan(t)) return {{128, 128, 128}};
  const double s = std::clamp(t, 0.0, 1.0) * 9;
  const int k = std::min(int(s), 8);
  const double f = s - k;
  Rgb c;
  for (int i = 0; i < 3; ++i)
    c[i] = to_byte(samples[k][i] + f * (samples[k + 1][i] - samples[k][i]));
  return c;
}

std::vector<Rgb> heat_colours(const std::vector<double>& values, double min_value,
                              double max_value) {
  std::vector<Rgb> colours;
  colours.reserve(values.size());
  for (double v : values)
    colours.push_back(
        heat_colour(max_value > min_value ? (v - min_value) / (max_value - min_value) : 0));
  return colours;
}

int text_width(const std::string& text, int scale) {
  return text.empty() ? 0 : (int(text.size()) * bitmap_font::advance - 1) * scale;
}

int text_height(int scale) { return bitmap_font::glyph_height * scale; }

void draw_text(Image& image, int x, int y, const std::string& text, int scale, const Rgb& colour) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::uint8_t* rows = bitmap_font::glyph(text[i]);
    const int left = x + int(i) * bitmap_font::advance * scale;
    for (int r = 0; r < bitmap_font::glyph_height; ++r)
      for (int c = 0; c < bitmap_font::glyph_width; ++c)
        if (rows[r] & (0x10 >> c))
          image.fill_rectangle(left + c * scale, y + r * scale, scale, scale, colour);
  }
}

Image compose_panels(const std::vector<Image>& panels, const std::vector<std::string>& titles,
                     const std::string& heading, const Layout& layout) {
  if (titles.size() != panels.size())
    throw std::invalid_argument("compose_panels: " + std::to_string(titles.size()) +
                                " titles for " + std::to_string(panels.size()) + " panels");
  const int pad = layout.padding, line = text_height(layout.title_scale) + pad;
  int panels_width = pad, tallest = 0;
  for (const Image& p : panels) {
    panels_width += p.width + pad;
    tallest = std::max(tallest, p.height);
  }
  const int width = std::max(panels_width, text_width(heading, layout.title_scale) + 2 * pad);
  const int top = pad + (heading.empty() ? 0 : line);
  Image out(width, top + line + tallest + pad, layout.background);
  draw_text(out, (width - text_width(heading, layout.title_scale)) / 2, pad, heading,
            layout.title_scale, layout.ink);
  int x = pad + (width - panels_width) / 2;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int w = panels[i].width;
    draw_text(out, x + (w - text_width(titles[i], layout.title_scale)) / 2, top, titles[i],
              layout.title_scale, layout.ink);
    out.paste(panels[i], x, top + line);
    x += w + pad;
  }
  return out;
}

int legend_height(const Layout& layout) {
  const int tick = layout.legend_bar_height / 4;
  return 2 * text_height(layout.label_scale) + layout.padding + layout.legend_bar_height + tick;
}

void draw_legend(Image& image, int x, int y, int width, const std::string& label, double min_value,
                 double max_value, const Layout& layout) {
  const int text = text_height(layout.label_scale), gap = layout.padding / 2;
  const int bar = layout.legend_bar_height, tick = bar / 4;
  draw_text(image, x + (width - text_width(label, layout.label_scale)) / 2, y, label,
            layout.label_scale, layout.ink);
  const int bar_y = y + text + gap;
  // a frame one pixel outside the bar keeps its dark and light ends visible
  image.fill_rectangle(x - 1, bar_y - 1, width + 2, bar + 2, layout.ink);
  for (int i = 0; i < width; ++i)
    image.fill_rectangle(x + i, bar_y, 1, bar, heat_colour(width > 1 ? i / double(width - 1) : 0));
  const std::vector<std::string> numbers =
      legend_numbers({min_value, 0.5 * (min_value + max_value), max_value});
  for (int j = 0; j < 3; ++j) {
    const int at = x + j * (width - 1) / 2;
    image.fill_rectangle(at - 1, bar_y + bar, 2, tick, layout.ink);
    draw_text(image, at - text_width(numbers[std::size_t(j)], layout.label_scale) / 2,
              bar_y + bar + tick + gap, numbers[std::size_t(j)], layout.label_scale, layout.ink);
  }
}

Image append_legend(const Image& picture, const std::string& label, double min_value,
                    double max_value, const Layout& layout) {
  const std::vector<std::string> numbers =
      legend_numbers({min_value, 0.5 * (min_value + max_value), max_value});
  // room for half of the wider end number beyond each end of the bar
  const int side = layout.padding + std::max(text_width(numbers[0], layout.label_scale),
                                             text_width(numbers[2], layout.label_scale)) /
                                        2;
  const int bar = std::min(layout.legend_bar_width,
                           std::max(picture.width - 2 * side, layout.legend_bar_width / 4));
  const int width = std::max(picture.width, bar + 2 * side);
  Image out(width, picture.height + legend_height(layout) + layout.padding, layout.background);
  out.paste(picture, (width - picture.width) / 2, 0);
  draw_legend(out, (width - bar) / 2, picture.height, bar, label, min_value, max_value, layout);
  return out;
}

Image append_key(const Image& picture, const std::vector<std::pair<Rgb, std::string>>& entries,
                 const Layout& layout) {
  const int text = text_height(layout.label_scale), pad = layout.padding;
  int key_width = 0;  // swatch, a space, the label; entries apart by two paddings
  for (const auto& [colour, label] : entries)
    key_width += text + text_width(" " + label, layout.label_scale) + 2 * pad;
  key_width -= entries.empty() ? 0 : 2 * pad;
  const int width = std::max(picture.width, key_width + 2 * pad);
  Image out(width, picture.height + text + 2 * pad, layout.background);
  out.paste(picture, (width - picture.width) / 2, 0);
  int x = (width - key_width) / 2;
  const int y = picture.height + pad;
  for (const auto& [colour, label] : entries) {
    // a frame one pixel outside the swatch keeps a light colour visible
    out.fill_rectangle(x - 1, y - 1, text + 2, text + 2, layout.ink);
    out.fill_rectangle(x, y, text, text, colour);
    x += text;
    draw_text(out, x, y, " " + label, layout.label_scale, layout.ink);
    x += text_width(" " + label, layout.label_scale) + 2 * pad;
  }
  return out;
}

void write_png(const std::string& path, const Image& image) {
  if (image.width < 1 || image.height < 1 ||
      image.rgb.size() != 3 * std::size_t(image.width) * std::size_t(image.height))
    throw std::invalid_argument("write_png: " + path + ": empty or malformed picture");
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGB;
  // libpng's simplified API reports errors in `png.message` and removes a partial file
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw Input_error(path + ": cannot write PNG file (" + why + ")");
  }
}

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL
