// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Pictures for the reports of car_resize: a z-buffered software rasterizer for
// triangle meshes, a heat map, labelled panels and PNG output. Headless and
// self-contained (libpng only) so a report can be written on any machine.

#ifndef CAR3_TOOLS_RENDER_H
#define CAR3_TOOLS_RENDER_H

#include <CGAL/Content_aware_resizing_3/types.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {

using Rgb = std::array<std::uint8_t, 3>;

/// An 8-bit RGB picture.
struct Image {
  int width = 0;
  int height = 0;
  /// 3 bytes per pixel, row-major, top row first
  std::vector<std::uint8_t> rgb;

  Image() = default;
  /// a `width` x `height` picture filled with `fill`; throws std::invalid_argument if a
  /// size is negative
  Image(int width, int height, const Rgb& fill);
  /// @pre 0 <= x < width, 0 <= y < height
  Rgb pixel(int x, int y) const;
  /// does nothing outside the picture, so that drawing code need not clip
  void set_pixel(int x, int y, const Rgb& colour);
  /// fills the part of the rectangle [x, x + w) x [y, y + h) inside the picture
  void fill_rectangle(int x, int y, int w, int h, const Rgb& colour);
  /// copies `other` with its top-left corner at (x, y), clipped to this picture
  void paste(const Image& other, int x, int y);
};

/// An orthographic camera looking at the centre of the frame box, z up.
struct View {
  /// turn of the camera about the vertical: 0 looks along +y from the -y side (x to the
  /// right of the picture), 90 looks along -x from the +x side; degrees
  double azimuth_deg = 35;
  /// height of the camera above the horizontal plane: 0 level, 90 straight down; degrees
  double elevation_deg = 25;
};

/// unit vector from the scene towards the camera of `view`
Vec3 view_direction(const View& view);

/// whether the colours of render_mesh() belong to the vertices or to the triangles
enum class Colour_binding { per_vertex, per_face };

struct Render_options {
  Rgb background{{255, 255, 255}};
  /// colour of every triangle when no colours are given: a light neutral grey-blue
  Rgb surface{{190, 198, 212}};
  /// part of the picture's width and height left empty on each side of the frame box
  double margin = 0.04;
  /// how much the light darkens a triangle turned away from it, from 0 (flat colours) to
  /// 1 (pure Lambert, black at grazing light): strong for a plain surface, whose shape
  /// only shading shows, weak for given colours, which must stay close to their legend
  double plain_shading = 0.45;
  double colour_shading = 0.25;
  /// dark lines about one pixel wide along silhouettes, depth jumps and creases (planes
  /// meeting at more than about 40 degrees): they separate parts of one colour and parts
  /// in front of each other, and show the edges of flat faces
  bool outlines = true;
  /// samples per pixel along each axis, averaged (anti-aliasing); at least 1
  int supersampling = 2;
};

/// @brief draws a triangle mesh seen from `view`, scaled so that `frame` fits the picture
/// with `options.margin` on each side, keeping the aspect ratio. Pictures rendered with
/// the same frame, view and size share one camera, so models can be compared in them.
///
/// Orientation is not used: shading is two-sided Lambert with a light near the camera
/// (a little above and to the left) plus ambient light. `colours` has one entry per
/// vertex (interpolated over each triangle) or per triangle (flat), as `binding` says,
/// or is empty to draw every triangle in `options.surface`. Triangles of zero area or
/// with a vertex that is not finite (in the model or once projected) are skipped.
///
/// Throws std::invalid_argument for a vertex index out of range, a colour count that
/// does not match `binding`, a non-finite frame, a size below 1 or a supersampling
/// below 1.
Image render_mesh(const std::vector<Vec3>& points,
                  const std::vector<std::array<std::size_t, 3>>& triangles,
                  const std::vector<Rgb>& colours, Colour_binding binding, const Axis_box& frame,
                  const View& view, int width, int height, const Render_options& options = {});

/// the height at which render_mesh() fills `width` with `frame` (margins included): the
/// picture size that wastes no space for this frame and view; at least 1 and at most
/// `2 * width`, so that a tall thin model does not make a huge picture
int fitting_height(const Axis_box& frame, const View& view, int width);

/// @brief the colour of `t` in [0, 1] (clamped) on the viridis map of matplotlib
/// (interpolated between ten samples): dark purple (0) through blue and green to yellow
/// (1). Its lightness increases steadily, so a value reads the same in colour, in grey
/// and to most colour-blind people, and equal steps look about equally different; a
/// rainbow map has neither property. NaN gives mid grey.
Rgb heat_colour(double t);

/// heat_colour() of every value rescaled from [min_value, max_value] to [0, 1];
/// the lowest colour everywhere if `max_value <= min_value`
std::vector<Rgb> heat_colours(const std::vector<double>& values, double min_value,
                              double max_value);

/// width in pixels of `text` in the built-in font magnified `scale` times
int text_width(const std::string& text, int scale);
/// height in pixels of a line of text, descenders included
int text_height(int scale);
/// @brief writes `text` with the top-left corner of its first character at (x, y), each
/// font pixel a `scale` x `scale` square; clipped to the picture
void draw_text(Image& image, int x, int y, const std::string& text, int scale, const Rgb& colour);

/// Sizes of the labelled layouts, in pixels.
struct Layout {
  Rgb background{{255, 255, 255}};
  Rgb ink{{30, 30, 30}};
  /// space around everything and between panels
  int padding = 16;
  /// magnification of the font for headings and titles
  int title_scale = 3;
  /// magnification of the font for the legend's label and numbers
  int label_scale = 2;
  /// widest colour bar append_legend() draws, and the bar's height
  int legend_bar_width = 480;
  int legend_bar_height = 22;
};

/// @brief puts `panels` side by side, top-aligned, each under its centred title, with
/// `heading` (if not empty) on a line above them all. The result is
/// `sum(widths) + (n + 1) * padding` wide (or, panels centred, as wide as the heading
/// and a padding each side) and `padding + [heading line] + title line + max(heights) +
/// padding` high, each line `text_height(title_scale) + padding`.
/// Throws std::invalid_argument unless there are as many titles as panels.
Image compose_panels(const std::vector<Image>& panels, const std::vector<std::string>& titles,
                     const std::string& heading = "", const Layout& layout = {});

/// height of the strip draw_legend() fills
int legend_height(const Layout& layout = {});
/// @brief draws the key of heat_colour(): `label` centred above a colour bar going from
/// `min_value` on the left to `max_value` on the right, numbers under both ends and the
/// middle. (x, y) is the top-left corner of a strip `width` wide and legend_height()
/// high; the numbers at the ends are centred on the bar's ends, so they reach half
/// their width beyond the strip.
void draw_legend(Image& image, int x, int y, int width, const std::string& label, double min_value,
                 double max_value, const Layout& layout = {});
/// `picture` with a strip below it holding a centred legend, its bar at most
/// `layout.legend_bar_width` wide
Image append_legend(const Image& picture, const std::string& label, double min_value,
                    double max_value, const Layout& layout = {});

/// `picture` with a strip below it holding a centred key of named colours, a swatch
/// and its label each, on one line; widened (the picture centred) if the key is wider
Image append_key(const Image& picture, const std::vector<std::pair<Rgb, std::string>>& entries,
                 const Layout& layout = {});

/// writes `image` as an 8-bit RGB PNG file; throws Input_error (a std::runtime_error)
/// with a one-line message naming the file if it cannot, and std::invalid_argument for
/// an empty picture or one whose `rgb` does not hold 3 bytes per pixel
void write_png(const std::string& path, const Image& image);

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
