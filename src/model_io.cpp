// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Content_aware_resizing_3/internal/plain_off.h>
#include <CGAL/Content_aware_resizing_3/internal/whole_file.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OFF/File_scanner_OFF.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace {

using Point = Exact_predicates_inexact_constructions_kernel::Point_3;

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

double twice_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const Vec3 v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

void validate(const std::string& path, const Polygon_soup& soup) {
  if (soup.points.empty() || soup.polygons.empty())
    throw Input_error(path + ": no faces could be read (empty, truncated or not a mesh)");
  for (std::size_t i = 0; i < soup.points.size(); ++i)
    for (double c : soup.points[i])
      if (!std::isfinite(c))
        throw Input_error(path + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  bool some_area = false;
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& p = soup.polygons[f];
    if (p.size() < 3)
      throw Input_error(path + ": face " + std::to_string(f) + " has fewer than 3 vertices");
    for (std::size_t v : p)
      if (v >= soup.points.size())
        throw Input_error(path + ": face " + std::to_string(f) + " references missing vertex " +
                          std::to_string(v));
    for (std::size_t k = 1; k + 1 < p.size() && !some_area; ++k)
      some_area = twice_area(soup.points[p[0]], soup.points[p[k]], soup.points[p[k + 1]]) > 0;
  }
  if (!some_area) throw Input_error(path + ": every face is degenerate (zero area)");
}

// The scalar types of CGAL 5.5's PLY reader, the integers first.
enum class Ply_scalar { unknown, int8, uint8, int16, uint16, int32, uint32, float32, float64 };

// the type of either of its PLY names (char or int8, ...)
Ply_scalar ply_scalar(const std::string& name) {
  using S = Ply_scalar;
  static const std::pair<const char*, S> names[] = {
      {"char", S::int8},      {"int8", S::int8},       {"uchar", S::uint8},
      {"uint8", S::uint8},    {"short", S::int16},     {"int16", S::int16},
      {"ushort", S::uint16},  {"uint16", S::uint16},   {"int", S::int32},
      {"int32", S::int32},    {"uint", S::uint32},     {"uint32", S::uint32},
      {"float", S::float32},  {"float32", S::float32}, {"double", S::float64},
      {"float64", S::float64}};
  for (const auto& [known, scalar] : names)
    if (name == known) return scalar;
  return S::unknown;
}

bool is_integer(Ply_scalar s) { return s != Ply_scalar::unknown && s <= Ply_scalar::uint32; }

// A PLY body as CGAL 5.5's reader reads it: per element, the item count and
// the properties it reads, in order (a property of a type it does not know it
// skips: reads nothing for it).
struct Ply_layout {
  enum Format { ascii, binary_little_endian, binary_big_endian } format = ascii;
  struct Property {
    std::string count_type;  // empty for a scalar
    std::string value_type;
    std::string name;
    Ply_scalar count = Ply_scalar::unknown, value = Ply_scalar::unknown;  // the types resolved
  };
  struct Element {
    std::string name;
    std::size_t items = 0;
    std::vector<Property> properties;
  };
  std::vector<Element> elements;
};

// CGAL 5.5 reads the colours of a vertex or face element as uchar when it has
// a uchar red or r, green or g, and blue or b, then looks red, green, blue
// (or r, g, b if red is not a uchar) up by name, as uchar: one of another type
// it reads through a null pointer. The colour of that kind, or empty.
std::string ply_colour_problem(const Ply_layout::Element& element) {
  const auto type_of = [&](const std::string& name) -> std::string {
    for (const auto& p : element.properties)  // the first of the name, as CGAL finds it
      if (p.name == name) return p.count_type.empty() ? p.value_type : "list";
    return "";
  };
  const auto is_uchar = [&](const std::string& name) {
    return type_of(name) == "uchar" || type_of(name) == "uint8";
  };
  if (!((is_uchar("red") || is_uchar("r")) && (is_uchar("green") || is_uchar("g")) &&
        (is_uchar("blue") || is_uchar("b"))))
    return "";
  using Names = std::array<const char*, 3>;
  const Names names = is_uchar("red") ? Names{"red", "green", "blue"} : Names{"r", "g", "b"};
  for (const char* name : names)
    if (!type_of(name).empty() && !is_uchar(name))
      return element.name + " colour " + name + " of type " + type_of(name);
  return "";
}

// CGAL 5.5's PLY reader fails on these malformed headers, refused here: a
// `property` line before any `element` (added to the back() of the empty
// element list); a vertex coordinate x, y or z that is not a float or a
// double, a halfedge's source or target that is not a uint, or a colour as
// ply_colour_problem() says (each read as one through a null pointer); an
// element counting more items than the file has bytes (an element without
// properties is counted through, for ever); a header without its end. Reads
// the header from `in` into `layout`, leaving `in` at the body; the problem,
// or empty.
std::string read_ply_header(std::istream& in, std::uintmax_t bytes, Ply_layout& layout) {
  std::string line, keyword, element;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    if (number == 1) continue;  // the signature: CGAL checks it
    if (number == 2) {          // the format line for CGAL, whatever it holds
      std::string tag, format;
      words >> tag >> format;
      if (format == "binary_little_endian") layout.format = Ply_layout::binary_little_endian;
      if (format == "binary_big_endian") layout.format = Ply_layout::binary_big_endian;
      continue;
    }
    if (!(words >> keyword)) return "an empty header line";
    if (keyword == "end_header") {
      for (const Ply_layout::Element& e : layout.elements)
        if (e.name == "vertex" || e.name == "vertices" || e.name == "face" || e.name == "faces")
          if (const std::string problem = ply_colour_problem(e); !problem.empty()) return problem;
      return "";
    }
    if (keyword == "element") {
      std::size_t items = 0;  // read as CGAL reads it
      if (!(words >> element >> items)) return "an element without its count";
      if (items > bytes) return "element " + element + " of " + std::to_string(items) + " items";
      layout.elements.push_back({element, items, {}});
    } else if (keyword == "property") {
      if (layout.elements.empty()) return "a property outside any element";
      Ply_layout::Property property;
      std::string& name = property.name;
      words >> property.value_type >> name;
      const bool list = property.value_type == "list";
      if (list) {  // list COUNT_TYPE VALUE_TYPE NAME
        property.count_type = name;
        words >> property.value_type >> name;
      }
      property.value = ply_scalar(property.value_type);
      if (list) property.count = ply_scalar(property.count_type);
      const bool real =
          !list && (property.value == Ply_scalar::float32 || property.value == Ply_scalar::float64);
      const std::string type = list ? std::string("list") : property.value_type;
      if ((element == "vertex" || element == "vertices") &&
          (name == "x" || name == "y" || name == "z") && !real)
        return "vertex coordinate " + name + " of type " + type;
      if (element == "halfedge" && (name == "source" || name == "target") &&
          (list || property.value != Ply_scalar::uint32))
        return "halfedge " + name + " of type " + type;
      // CGAL counts lists in integer types only
      if (property.value != Ply_scalar::unknown && (!list || is_integer(property.count)))
        layout.elements.back().properties.push_back(property);
    }
  }
  // CGAL then reads the body from the failed stream, values it never set
  return "no end_header line";
}

// The next value of C++ type T from a PLY body, read as CGAL 5.5's
// PLY_read_number::read() reads it; false once the stream fails.
template <typename T>
bool read_ply_value(std::istream& in, Ply_layout::Format format, double& value) {
  T t{};
  if (format == Ply_layout::ascii) {
    if constexpr (sizeof(T) == 1) {  // CGAL reads a char type through a short
      std::conditional_t<std::is_signed_v<T>, short, unsigned short> wide;
      if (in >> wide) t = T(wide);
    } else if constexpr (std::is_floating_point_v<T>) {
      in >> CGAL::IO::iformat(t);
    } else {
      in >> t;
    }
  } else {
    char raw[sizeof(T)];
    in.read(raw, sizeof(T));
    if (format == Ply_layout::binary_big_endian) std::reverse(raw, raw + sizeof(T));
    std::memcpy(&t, raw, sizeof(T));
  }
  value = double(t);
  return bool(in);
}

bool read_ply_value(std::istream& in, Ply_layout::Format format, Ply_scalar type, double& value) {
  switch (type) {
    case Ply_scalar::int8:
      return read_ply_value<std::int8_t>(in, format, value);
    case Ply_scalar::uint8:
      return read_ply_value<std::uint8_t>(in, format, value);
    case Ply_scalar::int16:
      return read_ply_value<std::int16_t>(in, format, value);
    case Ply_scalar::uint16:
      return read_ply_value<std::uint16_t>(in, format, value);
    case Ply_scalar::int32:
      return read_ply_value<std::int32_t>(in, format, value);
    case Ply_scalar::uint32:
      return read_ply_value<std::uint32_t>(in, format, value);
    case Ply_scalar::float32:
      return read_ply_value<float>(in, format, value);
    case Ply_scalar::float64:
    case Ply_scalar::unknown:  // not in a layout: read_ply_header() drops such properties
      break;
  }
  return read_ply_value<double>(in, format, value);
}

// CGAL 5.5's PLY reader sizes each list by its count before reading what it
// counts: a binary count of 2^31 in a 200-byte file allocated 8 GB, and a
// count cut off by the end of the file is a value it never set. Walks the
// body as CGAL reads it and names the first list count that is negative or
// beyond the file size (every value takes a byte at least), or a body that
// ends early; empty if neither.
std::string ply_body_problem(std::istream& in, std::uintmax_t bytes, const Ply_layout& layout) {
  const std::string truncated = "the body ends early or holds a value that does not parse";
  double count = 1, value = 0;
  for (const Ply_layout::Element& element : layout.elements)
    for (std::size_t item = 0; item < element.items && !element.properties.empty(); ++item)
      for (const Ply_layout::Property& property : element.properties) {
        const bool list = !property.count_type.empty();
        if (list) {
          if (!read_ply_value(in, layout.format, property.count, count)) return truncated;
          if (!(count >= 0 && count <= double(bytes)))
            return "a list of " + (std::ostringstream() << std::setprecision(17) << count).str() +
                   " values";
        }
        for (std::size_t i = 0; i < (list ? std::size_t(count) : 1); ++i)
          if (!read_ply_value(in, layout.format, property.value, value)) return truncated;
      }
  return "";
}

// What makes CGAL 5.5's PLY reader fail in the header or the body (above);
// empty if nothing does.
std::string ply_problem(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  Ply_layout layout;
  const std::string header = read_ply_header(in, bytes, layout);
  return header.empty() ? ply_body_problem(in, bytes, layout) : header;
}

// The numbers of one ASCII OFF line as File_scanner_OFF reads them: up to a
// '#', as doubles, up to the first that is not one.
std::vector<double> off_numbers(const std::string& line) {
  std::istringstream numbers(line.substr(0, line.find('#')));
  std::vector<double> values;
  double value = 0;
  while (numbers >> CGAL::IO::iformat(value)) values.push_back(value);
  return values;
}

// Whether File_scanner_OFF::scan_color() stays within the `values` of a
// vertex or face line whose colour, if any, starts at `first`: it reads 1
// value (a colour map index, cast to int) or 3, once any earlier line of the
// kind had a colour (`coloured`, updated), and counts the colour's values in
// size_t, so a line too short for what precedes the colour has one too.
bool off_colour_fits(const std::vector<double>& values, std::size_t first, bool& coloured) {
  const std::size_t colour = values.size() - first;  // wraps as CGAL's count does
  coloured = coloured || colour != 0;
  if (!coloured) return true;
  if (colour == 1) return values[first] >= 0 && values[first] < 2147483648.0;
  return values.size() >= first + 3;
}

// What the pre-check of an OFF file found: a problem refuses it; a file
// CGAL 5.5 would misread the colours or texture coordinates of is read
// without them (`read_model` keeps neither).
struct Off_check {
  std::string problem;
  bool read_plain = false;
};

// CGAL 5.5's OFF reader trusts the counts in the file: it allocates the
// header's vertex and face counts, and each ASCII face's vertex count, before
// reading what they count, and converts that face count and the face's
// indices (read as doubles) to size_t unchecked (undefined behaviour for a
// negative or huge value; a 30-byte file could ask for terabytes). As every
// vertex, face and index takes a byte at least, counts beyond the file size
// are refused. In an ASCII COFF it reads each vertex's and face's colour from
// the line's values unchecked once one line had a colour (a line without one,
// legal for faces, or too short, is read beyond its values), and texture
// coordinates without colours from indices it never set: such files are read
// as plain OFF. The lines are found as CGAL's read_OFF() finds them: the
// vertices one a line, then the faces, the count first
// (File_scanner_OFF::scan_vertex(), scan_facet()).
Off_check check_off(const std::string& path) {
  std::error_code ec;
  const double bytes = double(std::filesystem::file_size(path, ec));
  std::ifstream in(path, std::ios::binary);
  CGAL::File_scanner_OFF scanner(in);
  Off_check check;
  if (!in) return check;  // CGAL refuses the header itself
  const std::string too_large = "a count larger than the file";
  if (double(scanner.size_of_vertices()) + double(scanner.size_of_facets()) > bytes)
    return {too_large, false};
  if (scanner.binary()) return check;  // counts read as int32: no conversion to check
  check.read_plain = scanner.has_textures() && !scanner.has_colors();
  const std::size_t h = scanner.is_homogeneous() ? 1 : 0;
  const std::size_t first_colour = 3 + h + (scanner.has_normals() ? 3 + h : 0);
  const std::size_t texture = scanner.has_textures() ? 2 + h : 0;
  bool coloured = false;
  std::string line;
  for (std::size_t i = 0;
       i < scanner.size_of_vertices() && CGAL::skip_comment_OFF(in) && std::getline(in, line);
       ++i) {
    if (!scanner.has_colors() || check.read_plain) continue;
    std::vector<double> values = off_numbers(line);
    values.resize(values.size() >= texture ? values.size() - texture : 0);  // after the colour
    check.read_plain = !off_colour_fits(values, first_colour, coloured);
  }
  coloured = false;
  for (std::size_t i = 0;
       i < scanner.size_of_facets() && CGAL::skip_comment_OFF(in) && std::getline(in, line); ++i) {
    const std::vector<double> values = off_numbers(line);
    if (values.empty()) continue;
    const double count = values[0];
    if (!(count >= 0 && count <= bytes)) return {too_large, false};
    for (std::size_t j = 1; j <= std::size_t(count) && j < values.size(); ++j)
      if (!(values[j] >= 0 && values[j] <= bytes)) return {too_large, false};
    if (values.size() < std::size_t(count) + 1) continue;  // an index missing: CGAL stops there
    if (scanner.has_colors() && !check.read_plain)
      check.read_plain = !off_colour_fits(values, std::size_t(count) + 1, coloured);
  }
  return check;
}

// The OFF file at `path` read as plain OFF: its header keyword without the
// colour and texture flags (COFF, STOFF, STCNOFF... become OFF, NOFF), so
// CGAL ignores the values after the coordinates and after the indices.
bool read_plain_off(const std::string& path, std::vector<Point>& points,
                    std::vector<std::vector<std::size_t>>& polygons) {
  std::optional<std::string> read = internal::read_whole_file(path);
  if (!read) return false;
  std::string& text = *read;
  std::size_t at = 0;
  while (at < text.size() && (std::isspace((unsigned char)text[at]) || text[at] == '#'))
    at = text[at] == '#' ? text.find('\n', at) : at + 1;  // blanks and comment lines
  const std::size_t keyword_end = text.find("OFF", std::min(at, text.size()));
  if (keyword_end == std::string::npos) return false;
  for (std::size_t k = at; k < keyword_end; ++k)
    if (text[k] == 'S' || text[k] == 'T' || text[k] == 'C') text[k] = ' ';
  std::istringstream in(text);
  return CGAL::IO::read_OFF(in, points, polygons, CGAL::parameters::verbose(false));
}

// internal::read_plain_off_text() with std::from_chars: 0.20 s for a
// 302k-face model, where CGAL's stream reader and the pre-check above took
// 0.59 s (bench/RESULTS.md). What it does not take is left to CGAL's
// reader, so that its checks and messages stay the reference.
class Plain_off_reader {
 public:
  explicit Plain_off_reader(const std::string& text)
      : m_at(text.data()), m_end(text.data() + text.size()) {}

  std::optional<Polygon_soup> read() {
    std::size_t vertices = 0, faces = 0, edges = 0;
    if (!keyword() || !line_end() || !number(vertices) || !number(faces) || !number(edges) ||
        !line_end() || vertices == 0 || faces == 0)
      return std::nullopt;
    constexpr std::size_t int_max = std::size_t(std::numeric_limits<int>::max());
    if (vertices > int_max || faces > int_max || edges > int_max) return std::nullopt;
    const std::size_t bytes = std::size_t(m_end - m_at);
    if (vertices > bytes || faces > bytes) return std::nullopt;
    Polygon_soup soup;
    soup.points.resize(vertices);
    for (Vec3& p : soup.points)
      if (!number(p[0]) || !number(p[1]) || !number(p[2]) || !line_end()) return std::nullopt;
    soup.polygons.resize(faces);
    for (std::vector<std::size_t>& polygon : soup.polygons) {
      std::size_t count = 0;
      if (!number(count) || count < 3 || count > bytes) return std::nullopt;
      polygon.resize(count);
      for (std::size_t& v : polygon)
        if (!number(v) || v >= vertices) return std::nullopt;
      if (!line_end()) return std::nullopt;
    }
    skip_blanks();
    if (m_at != m_end) return std::nullopt;
    return soup;
  }

 private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
  void skip_blanks() {
    while (m_at != m_end && (is_blank(*m_at) || *m_at == '\n')) ++m_at;
  }
  bool keyword() {
    skip_blanks();
    if (m_end - m_at < 3 || std::memcmp(m_at, "OFF", 3) != 0) return false;
    m_at += 3;
    return true;
  }
  // the end of a line (or of the file) after blanks, and the blank lines after it
  bool line_end() {
    while (m_at != m_end && is_blank(*m_at)) ++m_at;
    if (m_at != m_end && *m_at != '\n') return false;
    skip_blanks();
    return true;
  }
  // a value on the current line, ended by a blank, a line end or the file's end
  template <class T>
  bool number(T& value) {
    while (m_at != m_end && is_blank(*m_at)) ++m_at;
    const auto [next, error] = std::from_chars(m_at, m_end, value);
    if (error != std::errc() || next == m_at ||
        (next != m_end && !is_blank(*next) && *next != '\n'))
      return false;
    m_at = next;
    if constexpr (std::is_floating_point_v<T>) return std::isfinite(value);
    return true;
  }

  const char* m_at;
  const char* m_end;
};

// OFF with every coordinate in its shortest form that reads back exactly
// (std::to_chars): 0.24 s for 603k vertices, where CGAL's 17-digit stream
// output took 0.78 s (bench/RESULTS.md)
bool write_off(const std::string& path, const Polygon_soup& soup) {
  std::ofstream out(path, std::ios::binary);
  // written in pieces: one string of the whole file (60 MB at 1.2M faces)
  // cost more in page faults than the formatting
  constexpr std::size_t piece = 1 << 20;
  std::string text = "OFF\n" + std::to_string(soup.points.size()) + " " +
                     std::to_string(soup.polygons.size()) + " 0\n";
  text.reserve(piece + 64);
  char buffer[32];
  auto append = [&](auto value, char after) {
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    (void)error;  // 32 characters hold any double and any size_t
    text.append(buffer, end);
    text.push_back(after);
    if (text.size() >= piece) {
      out.write(text.data(), std::streamsize(text.size()));
      text.clear();
    }
  };
  for (const Vec3& p : soup.points) {
    append(p[0], ' ');
    append(p[1], ' ');
    append(p[2], '\n');
  }
  for (const std::vector<std::size_t>& polygon : soup.polygons) {
    append(polygon.size(), polygon.empty() ? '\n' : ' ');
    for (std::size_t k = 0; k < polygon.size(); ++k)
      append(polygon[k], k + 1 == polygon.size() ? '\n' : ' ');
  }
  out.write(text.data(), std::streamsize(text.size()));
  out.close();
  return !out.fail();
}

}  // namespace

namespace internal {
std::optional<Polygon_soup> read_plain_off_text(const std::string& text) {
  return Plain_off_reader(text).read();
}

std::optional<std::string> read_whole_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const std::streamoff size = in.tellg();
  if (size < 0) return std::nullopt;
  std::string bytes(std::size_t(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), std::streamsize(bytes.size()))) return std::nullopt;
  return bytes;
}
}  // namespace internal

bool is_supported_model_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

void check_polygon_soup(const Polygon_soup& soup, const std::string& name) {
  validate(name, soup);
}

Polygon_soup read_model(const std::string& path) {
  if (!is_supported_model_path(path))
    throw Input_error(path + ": unknown model format (use .off, .obj, .ply or .stl)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Input_error(path + ": no such file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Input_error(path + ": cannot be opened for reading");
  }
  if (lower_extension(path) == ".ply") {
    const std::string problem = ply_problem(path);
    if (!problem.empty()) throw Input_error(path + ": unreadable mesh (PLY: " + problem + ")");
  }
  bool plain_off = false;
  if (lower_extension(path) == ".off") {
    if (const std::optional<std::string> text = internal::read_whole_file(path))
      if (std::optional<Polygon_soup> soup = internal::read_plain_off_text(*text)) {
        validate(path, *soup);
        return std::move(*soup);
      }
    const Off_check check = check_off(path);
    if (!check.problem.empty())
      throw Input_error(path + ": unreadable mesh (OFF: " + check.problem + ")");
    plain_off = check.read_plain;
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = plain_off ? read_plain_off(path, points, polygons)
                   : CGAL::IO::read_polygon_soup(path, points, polygons,
                                                 CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    throw Input_error(path + ": unreadable mesh (" + e.what() + ")");
  }
  if (!ok) throw Input_error(path + ": unreadable mesh (malformed or truncated file)");
  Polygon_soup soup;
  soup.points.reserve(points.size());
  for (const Point& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
  soup.polygons = std::move(polygons);
  validate(path, soup);
  return soup;
}

void write_model(const std::string& path, const Polygon_soup& soup) {
  if (!is_supported_model_path(path))
    throw Input_error(path + ": unknown output format (use .off, .obj, .ply or .stl)");
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Input_error(path + ": output folder does not exist");
  // same folder, so the final rename is atomic; same extension, so CGAL picks the format
  const fs::path temporary = folder / (".tmp-" + target.stem().string() + "-" +
                                       std::to_string(::getpid()) + target.extension().string());
  bool ok = false;
  try {
    if (lower_extension(path) == ".off") {
      ok = write_off(temporary.string(), soup);
    } else {
      std::vector<Point> points;
      points.reserve(soup.points.size());
      for (const Vec3& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
      ok = CGAL::IO::write_polygon_soup(temporary.string(), points, soup.polygons,
                                        CGAL::parameters::stream_precision(17));
    }
  } catch (const std::exception&) {
    ok = false;
  }
  replace_with_temporary(temporary.string(), path, ok && fs::exists(temporary, ec));
}

void replace_with_temporary(const std::string& temporary, const std::string& path, bool written) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (written) fs::rename(temporary, path, ec);
  if (!written || ec) {
    const std::string reason = ec ? " (" + ec.message() + ")" : "";
    fs::remove(temporary, ec);
    throw Input_error(path + ": cannot be written" + reason);
  }
}

}  // namespace Content_aware_resizing_3
}  // namespace CGAL
