// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/scene_generator.h>
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "render.h"
#include "report_pictures.h"

namespace CAR = CGAL::Content_aware_resizing_3;
using CAR::cli::Colour_binding;
using CAR::cli::Image;
using CAR::cli::Rgb;
using CAR::cli::View;
using Triangles = std::vector<std::array<std::size_t, 3>>;

namespace {

std::string temporary_path(const std::string& name) {
#ifdef CAR3_TEST_TMP_DIR
  const std::filesystem::path folder = CAR3_TEST_TMP_DIR;
#else
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "car3_test_render";
#endif
  std::filesystem::create_directories(folder);
  return (folder / name).string();
}

const Rgb white{{255, 255, 255}};
const View side{0, 0};  // looks along +y: x to the right, z up

std::size_t count_not(const Image& image, const Rgb& colour) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.pixel(x, y) != colour;
  return n;
}

bool contains(const Image& image, const Rgb& colour) {
  return count_not(image, colour) < std::size_t(image.width) * std::size_t(image.height);
}

// a quad in the plane y = `y` over [x0, x1] x [0, 1] in x and z, two triangles
void add_quad(std::vector<CAR::Vec3>& points, Triangles& triangles, double y, double x0,
              double x1) {
  const std::size_t base = points.size();
  points.insert(points.end(), {{x0, y, 0}, {x1, y, 0}, {x1, y, 1}, {x0, y, 1}});
  triangles.push_back({base, base + 1, base + 2});
  triangles.push_back({base, base + 2, base + 3});
}

// relative luminance of an sRGB colour (Rec. 709 primaries)
double luminance(const Rgb& c) {
  double linear[3];
  for (int i = 0; i < 3; ++i) {
    const double v = c[i] / 255.0;
    linear[i] = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  }
  return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2];
}

}  // namespace

TEST(Render, SingleTriangleCoversTheExpectedPixels) {
  // lower-left half of its frame: from the bottom-left, bottom-right and top-left corners
  const std::vector<CAR::Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  const Rgb colour{{200, 100, 50}};
  CAR::cli::Render_options options;
  const Image image = CAR::cli::render_mesh(points, {{0, 1, 2}}, {colour}, Colour_binding::per_face,
                                            CAR::bounding_box(points), side, 101, 101, options);
  ASSERT_EQ(image.width, 101);
  ASSERT_EQ(image.height, 101);
  ASSERT_EQ(image.rgb.size(), 3u * 101 * 101);
  // the frame spans pixels [4.04, 96.96] on both axes (margin 0.04)
  for (auto [x, y] : std::initializer_list<std::pair<int, int>>{
           {0, 0}, {100, 0}, {0, 100}, {100, 100}, {75, 25}, {50, 2}})
    EXPECT_EQ(image.pixel(x, y), white) << x << ", " << y;
  // the centroid: the triangle's colour, darkened by shading but of the same hue
  const Rgb centre = image.pixel(35, 66);
  const double k = centre[0] / 200.0;
  EXPECT_GE(k, 1 - options.colour_shading - 0.01);
  EXPECT_LE(k, 1.0);
  EXPECT_NEAR(centre[1] / 100.0, k, 0.02);
  EXPECT_NEAR(centre[2] / 50.0, k, 0.04);
  EXPECT_EQ(image.pixel(10, 90), centre);  // flat colour: same inside everywhere
  EXPECT_LT(centre[0], 200);               // lit at an angle
  options.colour_shading = 0;
  EXPECT_EQ(CAR::cli::render_mesh(points, {{0, 1, 2}}, {colour}, Colour_binding::per_face,
                                  CAR::bounding_box(points), side, 101, 101, options)
                .pixel(35, 66),
            colour);
  // covered area: half of 92.92^2 pixels, give or take the anti-aliased border
  const double covered = double(count_not(image, white));
  EXPECT_NEAR(covered, 92.92 * 92.92 / 2, 200);
}

TEST(Render, VertexColoursAreInterpolated) {
  const std::vector<CAR::Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  const std::vector<Rgb> colours = {{{255, 0, 0}}, {{0, 255, 0}}, {{0, 0, 255}}};
  CAR::cli::Render_options flat;
  flat.colour_shading = 0;
  flat.outlines = false;
  const Image image =
      CAR::cli::render_mesh(points, {{0, 1, 2}}, colours, Colour_binding::per_vertex,
                            CAR::bounding_box(points), side, 101, 101, flat);
  const Rgb near_red = image.pixel(7, 93), near_green = image.pixel(92, 94),
            near_blue = image.pixel(5, 9), middle = image.pixel(35, 66);
  EXPECT_GT(near_red[0], 220);
  EXPECT_GT(near_green[1], 200);
  EXPECT_GT(near_blue[2], 200);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(middle[k], 85, 4);  // a third of each
}

TEST(Render, NearerQuadWinsWhateverTheDrawingOrder) {
  // red at y = 0 over x in [0, 1], blue at y = 1 over x in [0.5, 1.5]; the picture's
  // centre (x = 0.75) sees both
  const Rgb red{{220, 30, 30}}, blue{{30, 30, 220}};
  for (bool red_first : {true, false}) {
    std::vector<CAR::Vec3> points;
    Triangles triangles;
    std::vector<Rgb> colours;
    for (int i = 0; i < 2; ++i) {
      const bool is_red = (i == 0) == red_first;
      add_quad(points, triangles, is_red ? 0 : 1, is_red ? 0 : 0.5, is_red ? 1 : 1.5);
      colours.insert(colours.end(), 2, is_red ? red : blue);
    }
    const CAR::Axis_box frame = CAR::bounding_box(points);
    // from the -y side red is in front; from the +y side (azimuth 180) blue is
    const Image front = CAR::cli::render_mesh(points, triangles, colours, Colour_binding::per_face,
                                              frame, side, 120, 80);
    const Image back = CAR::cli::render_mesh(points, triangles, colours, Colour_binding::per_face,
                                             frame, View{180, 0}, 120, 80);
    const Rgb a = front.pixel(60, 40), b = back.pixel(60, 40);
    EXPECT_GT(a[0], 2 * a[2]) << "red first: " << red_first;
    EXPECT_GT(b[2], 2 * b[0]) << "red first: " << red_first;
  }
}

TEST(Render, ClipsLargeTrianglesAndSkipsBadOnes) {
  const CAR::Axis_box frame{{{0, 0, 0}}, {{1, 1, 1}}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<CAR::Vec3> bad = {{0, 0, 0},   {1, 0, 0},          {2, 0, 0},    {0.5, 0, 1},
                                      {nan, 0, 0}, {1e300, 0, -1e300}, {0, 0, 1e300}};
  const Triangles skipped = {{0, 0, 3}, {0, 1, 2}, {0, 4, 3}, {0, 5, 6}, {5, 6, 3}};
  const Image empty =
      CAR::cli::render_mesh(bad, skipped, {}, Colour_binding::per_face, frame, side, 64, 48);
  EXPECT_EQ(count_not(empty, white), 0u);
  // far larger than the picture: every pixel covered, no outline along the picture's border
  const std::vector<CAR::Vec3> huge = {{-100, 0.5, -100}, {100, 0.5, -100}, {0, 0.5, 100}};
  const Image full =
      CAR::cli::render_mesh(huge, {{0, 1, 2}}, {}, Colour_binding::per_face, frame, side, 64, 48);
  const Rgb inside = full.pixel(32, 24);
  EXPECT_NE(inside, white);
  EXPECT_EQ(count_not(full, inside), 0u);
}

TEST(Render, ClipsTrianglesCrossingTheBorder) {
  // from inside the frame to far beyond its right and bottom edges
  const CAR::Axis_box frame{{{0, 0, 0}}, {{1, 1, 1}}};
  const std::vector<CAR::Vec3> points = {{0.5, 0, 0.9}, {9, 0, 0.9}, {1, 0, -9}};
  const Image image =
      CAR::cli::render_mesh(points, {{0, 1, 2}}, {}, Colour_binding::per_face, frame, side, 64, 48);
  EXPECT_NE(image.pixel(63, 47), white);
  EXPECT_NE(image.pixel(63, 8), white);
  for (int y = 0; y < image.height; ++y) EXPECT_EQ(image.pixel(0, y), white) << y;
  for (int x = 0; x < image.width; ++x) EXPECT_EQ(image.pixel(x, 0), white) << x;
  // with a tiny frame, a finite vertex projects beyond the range of double
  const CAR::Axis_box tiny{{{0, 0, 0}}, {{1e-300, 1e-300, 1e-300}}};
  const std::vector<CAR::Vec3> far = {{0, 0, 0}, {1e10, 0, 0}, {0, 0, 1}};
  EXPECT_EQ(count_not(CAR::cli::render_mesh(far, {{0, 1, 2}}, {}, Colour_binding::per_face, tiny,
                                            side, 64, 48),
                      white),
            0u);
}

TEST(Render, OutlinesMarkSilhouettesAndCreasesOnly) {
  auto brightness = [](const Rgb& c) { return int(c[0]) + c[1] + c[2]; };
  // a cube seen level from azimuth 35: its front vertical edge, a crease between two
  // visible faces, projects 0.1228 units right of the centre, at 132.1 pixels a unit
  const CAR::Polygon_soup cube = CAR::make_box({{{-0.5, -0.5, -0.5}}, {{0.5, 0.5, 0.5}}});
  const Triangles faces = CAR::triangulate_polygons(cube).triangles;
  CAR::cli::Render_options options;
  auto darkest_near_edge = [&](const Image& image) {
    int darkest = 3 * 255;
    for (int x = 114; x <= 118; ++x) darkest = std::min(darkest, brightness(image.pixel(x, 100)));
    return darkest;
  };
  for (bool outlines : {true, false}) {
    options.outlines = outlines;
    const Image image =
        CAR::cli::render_mesh(cube.points, faces, {}, Colour_binding::per_face,
                              CAR::bounding_box(cube.points), View{35, 0}, 200, 200, options);
    const int faces_darker =
        std::min(brightness(image.pixel(106, 100)), brightness(image.pixel(126, 100)));
    if (outlines)
      EXPECT_LT(darkest_near_edge(image), 0.8 * faces_darker);
    else
      EXPECT_GE(darkest_near_edge(image), faces_darker - 3);
  }
  // a tall flat quad of two triangles, drawn in several bands of rows: no line along
  // its diagonal or between bands, a line along its silhouette
  std::vector<CAR::Vec3> points;
  Triangles triangles;
  add_quad(points, triangles, 0, 0, 1);
  for (auto& p : points) p[2] *= 3;
  options.outlines = true;
  const Image tall = CAR::cli::render_mesh(points, triangles, {}, Colour_binding::per_face,
                                           CAR::bounding_box(points), side, 100, 300, options);
  // the quad spans x in [4, 96] and y in [12, 288]
  const Rgb inside = tall.pixel(50, 150);
  for (int y = 15; y <= 285; ++y)
    for (int x = 7; x <= 93; ++x) ASSERT_EQ(tall.pixel(x, y), inside) << x << ", " << y;
  EXPECT_LT(brightness(tall.pixel(4, 150)), 0.8 * brightness(inside));
  EXPECT_EQ(tall.pixel(3, 150), white);
  // a silhouette on the boundary between two bands (of 64 pixel rows) is drawn too:
  // with the frame mapped to rows [54, 146], z = 0.5 + 36 / 92 is at row 64
  std::vector<CAR::Vec3> low_points;
  Triangles low_triangles;
  add_quad(low_points, low_triangles, 0, 0.2, 0.8);
  for (auto& p : low_points) p[2] = p[2] > 0 ? 0.5 + 36.0 / 92 : 0.2;
  const Image banded =
      CAR::cli::render_mesh(low_points, low_triangles, {}, Colour_binding::per_face,
                            {{{0, 0, 0}}, {{1, 1, 1}}}, side, 100, 200, options);
  EXPECT_EQ(banded.pixel(50, 63), white);
  EXPECT_LT(brightness(banded.pixel(50, 64)), 0.8 * brightness(banded.pixel(50, 100)));
}

TEST(Render, FittingHeightKeepsTheFramesAspectRatio) {
  const CAR::Axis_box wide{{{0, 0, 0}}, {{2, 1, 1}}}, pole{{{0, 0, 0}}, {{0.01, 0.01, 1}}};
  EXPECT_EQ(CAR::cli::fitting_height(wide, side, 200), 100);
  EXPECT_EQ(CAR::cli::fitting_height(wide, View{0, 90}, 200), 100);   // from above: x by y
  EXPECT_EQ(CAR::cli::fitting_height(wide, View{90, 90}, 200), 400);  // x down the picture
  EXPECT_EQ(CAR::cli::fitting_height(pole, side, 200), 400);
}

TEST(Render, IsDeterministicAndChecksItsInput) {
  const CAR::Scene car = CAR::make_car();
  const Triangles triangles = CAR::triangulate_polygons(car.soup).triangles;
  const CAR::Axis_box frame = CAR::bounding_box(car.soup.points);
  auto render = [&] {
    return CAR::cli::render_mesh(car.soup.points, triangles, {}, Colour_binding::per_vertex, frame,
                                 View{}, 160, 120);
  };
  const Image first = render();
  EXPECT_EQ(first.rgb, render().rgb);
  EXPECT_GT(count_not(first, white), 160u * 120 / 10);

  const std::vector<Rgb> one_colour(1, white);
  EXPECT_THROW(CAR::cli::render_mesh(car.soup.points, triangles, one_colour,
                                     Colour_binding::per_vertex, frame, View{}, 16, 16),
               std::invalid_argument);
  EXPECT_THROW(CAR::cli::render_mesh(car.soup.points, {{0, 1, car.soup.points.size()}}, {},
                                     Colour_binding::per_vertex, frame, View{}, 16, 16),
               std::invalid_argument);
  EXPECT_THROW(CAR::cli::render_mesh(car.soup.points, triangles, {}, Colour_binding::per_vertex,
                                     frame, View{}, 0, 16),
               std::invalid_argument);
}

TEST(HeatColour, EndpointsAndMonotoneLuminance) {
  EXPECT_EQ(CAR::cli::heat_colour(0), (Rgb{{68, 1, 84}}));
  EXPECT_EQ(CAR::cli::heat_colour(1), (Rgb{{253, 231, 37}}));
  EXPECT_EQ(CAR::cli::heat_colour(-3), CAR::cli::heat_colour(0));
  EXPECT_EQ(CAR::cli::heat_colour(7), CAR::cli::heat_colour(1));
  EXPECT_EQ(CAR::cli::heat_colour(std::numeric_limits<double>::quiet_NaN()),
            (Rgb{{128, 128, 128}}));
  // lighter at every step of 1/100; at finer steps rounding each channel to 8 bits may
  // cost a hair of luminance (a unit of a falling channel, 4e-4), never a visible dip
  for (int steps : {100, 1000}) {
    const double tolerance = steps == 100 ? 0 : 1e-3;
    double previous = -1;
    for (int i = 0; i <= steps; ++i) {
      const double l = luminance(CAR::cli::heat_colour(i / double(steps)));
      EXPECT_GT(l, previous - tolerance) << "t = " << i / double(steps);
      previous = l;
    }
  }
  EXPECT_GT(luminance(CAR::cli::heat_colour(1)), 10 * luminance(CAR::cli::heat_colour(0)));

  const auto colours = CAR::cli::heat_colours({2, 4, 6}, 2, 6);
  EXPECT_EQ(colours[0], CAR::cli::heat_colour(0));
  EXPECT_EQ(colours[1], CAR::cli::heat_colour(0.5));
  EXPECT_EQ(colours[2], CAR::cli::heat_colour(1));
}

TEST(RenderText, DrawsInsideItsBox) {
  EXPECT_EQ(CAR::cli::text_width("", 3), 0);
  EXPECT_EQ(CAR::cli::text_width("ab", 2), 22);  // 2 cells of 6 columns, no trailing gap
  EXPECT_EQ(CAR::cli::text_height(2), 18);
  Image image(100, 40, white);
  const Rgb ink{{0, 0, 0}};
  CAR::cli::draw_text(image, 10, 5, "Hg", 2, ink);
  std::size_t inked = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool in_box = x >= 10 && x < 10 + 22 && y >= 5 && y < 5 + 18;
      if (image.pixel(x, y) == ink) {
        ++inked;
        EXPECT_TRUE(in_box) << x << ", " << y;
      }
    }
  EXPECT_GT(inked, 40u);
  CAR::cli::draw_text(image, 95, 35, "clipped \x7f\n", 4, ink);  // must not write out of bounds
}

TEST(RenderLayout, ComposePanelsHasTheDocumentedSize) {
  const Rgb red{{255, 0, 0}}, green{{0, 255, 0}};
  const std::vector<Image> panels = {Image(30, 20, red), Image(50, 40, green)};
  const CAR::cli::Layout layout;
  const int pad = layout.padding, line = CAR::cli::text_height(layout.title_scale) + pad;
  const Image plain = CAR::cli::compose_panels(panels, {"a", "b"});
  EXPECT_EQ(plain.width, 30 + 50 + 3 * pad);
  EXPECT_EQ(plain.height, pad + line + 40 + pad);
  EXPECT_EQ(plain.pixel(pad, pad + line), red);
  EXPECT_EQ(plain.pixel(pad + 29, pad + line + 19), red);
  EXPECT_EQ(plain.pixel(2 * pad + 30, pad + line), green);
  EXPECT_EQ(plain.pixel(pad + 10, pad + line + 30), layout.background);  // below the short panel
  EXPECT_TRUE(contains(plain, layout.ink));                              // the titles

  const Image headed = CAR::cli::compose_panels(panels, {"a", "b"}, "head");
  EXPECT_EQ(headed.width, plain.width);
  EXPECT_EQ(headed.height, plain.height + line);
  EXPECT_THROW(CAR::cli::compose_panels(panels, {"a"}), std::invalid_argument);
  // a heading wider than the panels widens the picture, the panels centred under it
  const std::string wide(40, 'w');
  const Image widened = CAR::cli::compose_panels(panels, {"a", "b"}, wide);
  EXPECT_EQ(widened.width, CAR::cli::text_width(wide, layout.title_scale) + 2 * pad);
  const int left = (widened.width - plain.width) / 2;
  EXPECT_EQ(widened.pixel(left + pad, pad + 2 * line), red);
  EXPECT_EQ(widened.pixel(left + 2 * pad + 30, pad + 2 * line), green);
}

TEST(RenderLayout, KeyShowsEveryColourBesideItsLabel) {
  const Rgb red{{255, 0, 0}}, green{{0, 255, 0}};
  const CAR::cli::Layout layout;
  const Image picture(600, 100, white);
  const Image keyed = CAR::cli::append_key(picture, {{red, "one"}, {green, "two"}});
  EXPECT_EQ(keyed.width, 600);
  EXPECT_EQ(keyed.height, 100 + CAR::cli::text_height(layout.label_scale) + 2 * layout.padding);
  EXPECT_TRUE(contains(keyed, red));
  EXPECT_TRUE(contains(keyed, green));
  EXPECT_TRUE(contains(keyed, layout.ink));
  // a key wider than the picture widens it
  const Image narrow = CAR::cli::append_key(Image(20, 20, white), {{red, "a long label"}});
  EXPECT_GT(narrow.width, CAR::cli::text_width("a long label", layout.label_scale));
  EXPECT_TRUE(contains(narrow, red));
}

TEST(RenderLayout, LegendShowsTheWholeColourRange) {
  const Image picture(600, 100, white);
  const CAR::cli::Layout layout;
  const Image with = CAR::cli::append_legend(picture, "importance", 0, 1);
  EXPECT_EQ(with.width, 600);
  EXPECT_EQ(with.height, 100 + CAR::cli::legend_height(layout) + layout.padding);
  EXPECT_TRUE(contains(with, CAR::cli::heat_colour(0)));
  EXPECT_TRUE(contains(with, CAR::cli::heat_colour(1)));
  EXPECT_TRUE(contains(with, layout.ink));
  // too narrow for the bar: widened rather than clipped
  const Image narrow = CAR::cli::append_legend(Image(40, 40, white), "x", -1234.5, 5678.25);
  EXPECT_GT(narrow.width, 40);
  EXPECT_TRUE(contains(narrow, CAR::cli::heat_colour(1)));
}

TEST(RenderPng, WrittenPixelsReadBackUnchanged) {
  Image image(37, 23, white);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      image.set_pixel(x, y, {{std::uint8_t(7 * x), std::uint8_t(11 * y), std::uint8_t(x ^ y)}});
  const std::string path = temporary_path("round_trip.png");
  CAR::cli::write_png(path, image);

  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&png, path.c_str())) << png.message;
  png.format = PNG_FORMAT_RGB;
  ASSERT_EQ(png.width, 37u);
  ASSERT_EQ(png.height, 23u);
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(png));
  ASSERT_TRUE(png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr)) << png.message;
  EXPECT_EQ(pixels, image.rgb);
}

TEST(RenderPng, UnwritablePathThrowsOneLine) {
  const std::string path = temporary_path("no_such_folder/picture.png");
  try {
    CAR::cli::write_png(path, Image(4, 4, white));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

// --- the report's pictures (report_pictures.h)

TEST(ReportPictures, DistortionScaleTopIsTheNaive98thPercentile) {
  std::vector<double> naive;
  for (int i = 0; i < 100; ++i) naive.push_back(i);
  naive.push_back(std::numeric_limits<double>::quiet_NaN());  // ignored
  EXPECT_EQ(CAR::cli::distortion_colour_max(naive), 97);
  // a uniform scaling distorts nothing: the scale still spans something
  EXPECT_EQ(CAR::cli::distortion_colour_max(std::vector<double>(10, 0.0)), 1);
  EXPECT_EQ(CAR::cli::distortion_colour_max({}), 1);
}

// pixels of the panels (above the key) of a hue well away from the others:
// orange-ish (red over blue) or blue-ish
std::size_t hued(const Image& image, int more, int less) {
  const CAR::cli::Layout layout;
  const int key = CAR::cli::text_height(layout.label_scale) + 2 * layout.padding;
  std::size_t n = 0;
  for (int y = 0; y < image.height - key; ++y)
    for (int x = 0; x < image.width; ++x)
      n += image.pixel(x, y)[more] > image.pixel(x, y)[less] + 80;
  return n;
}
std::size_t reddish(const Image& image) { return hued(image, 0, 2); }
std::size_t bluish(const Image& image) { return hued(image, 2, 0); }

TEST(ReportPictures, SymmetryPanelsColourEachSideOfAMirror) {
  // two quads in the plane y = 0, mirror images about x = 0
  std::vector<CAR::Vec3> points;
  Triangles triangles;
  add_quad(points, triangles, 0, -2, -1);
  add_quad(points, triangles, 0, 1, 2);
  CAR::Symmetry_relation mirror;
  mirror.support = {0, 1, 2, 3, 4, 5, 6, 7};
  const Image one = CAR::cli::symmetry_picture(points, triangles, {mirror});
  // the left quad's (x < 0) vertices orange, the right's blue, well apart
  CAR::Symmetry_relation left_mirror = mirror;
  left_mirror.support = {0, 1, 2, 3};
  const Image left = CAR::cli::symmetry_picture({points.begin(), points.begin() + 4},
                                                {triangles[0], triangles[1]}, {left_mirror});
  EXPECT_GT(reddish(left), 1000u);
  EXPECT_EQ(bluish(left), 0u);
  EXPECT_GT(bluish(one), 1000u);
  EXPECT_GT(reddish(one), 1000u);
  // a vertex the relation does not relate is grey
  mirror.support = {};
  const Image none_related = CAR::cli::symmetry_picture(points, triangles, {mirror});
  EXPECT_EQ(reddish(none_related) + bluish(none_related), 0u);
  // no relation: one plain panel, no key
  const Image plain = CAR::cli::symmetry_picture(points, triangles, {});
  EXPECT_EQ(reddish(plain) + bluish(plain), 0u);
  EXPECT_LT(plain.height, one.height);  // no key
  // at most max_panels panels
  const Image capped =
      CAR::cli::symmetry_picture(points, triangles, {mirror, mirror, mirror}, 2, 2);
  EXPECT_EQ(capped.width, CAR::cli::symmetry_picture(points, triangles, {mirror, mirror}).width);
}

TEST(ReportPictures, DistortionOfAShapeKeptIsDarkAndOfAStretchIsLight) {
  std::vector<CAR::Vec3> points;
  Triangles triangles;
  add_quad(points, triangles, 0, 0, 1);
  const std::vector<double> kept(2, 0.0), stretched(2, 1.0);
  const Image picture =
      CAR::cli::distortion_picture(points, points, triangles, stretched, kept, 1.0);
  // left panel (naive) in the light end of the scale, right panel (result) in the dark
  std::size_t light_left = 0, dark_right = 0;
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x) {
      const double l = luminance(picture.pixel(x, y));
      if (x < picture.width / 2 && l > 0.5 && picture.pixel(x, y)[2] < 100) ++light_left;
      if (x > picture.width / 2 && l < 0.05) ++dark_right;
    }
  EXPECT_GT(light_left, 1000u);  // yellow: light, little blue
  EXPECT_GT(dark_right, 1000u);
}

TEST(ReportPictures, ProtectiveMeshCutShowsTheImportantSideBright) {
  const CAR::Axis_box box{{{-1, -1, -1}}, {{1, 1, 1}}};
  const std::vector<CAR::Vec3> samples{{{0, 0, 0}}};
  CAR::Protective_mesh_options options;
  options.target_tets = 500;
  const CAR::Protective_mesh mesh =
      CAR::make_protective_mesh(box, box.diagonal(), samples, {0, 0, 0}, options);
  std::vector<CAR::Vec3> stretched = mesh.points;
  for (CAR::Vec3& p : stretched) p[0] *= 2;
  const auto bright = [](const Image& image) {  // above the legend
    const CAR::cli::Layout layout;
    std::size_t n = 0;
    for (int y = 0; y < image.height - CAR::cli::legend_height(layout) - layout.padding; ++y)
      for (int x = 0; x < image.width; ++x)
        n += luminance(image.pixel(x, y)) > 0.5 && image.pixel(x, y)[2] < 120;  // yellow-green
    return n;
  };
  std::vector<double> none(mesh.points.size(), 0.0), left(mesh.points.size(), 0.0);
  for (std::size_t v = 0; v < mesh.points.size(); ++v) left[v] = mesh.points[v][0] < 0 ? 1 : 0;
  const Image plain = CAR::cli::protective_mesh_picture(mesh, stretched, none);
  const Image marked = CAR::cli::protective_mesh_picture(mesh, stretched, left);
  EXPECT_EQ(marked.width, plain.width);
  EXPECT_GT(bright(marked), 5000u);  // the cut's important half, in both panels
  EXPECT_EQ(bright(plain), 0u);
}
