// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Inputs the fuzzers of test/fuzz found (scripts/fuzz.sh), one test each:
// what they did wrong shows under the sanitizers of the fuzz build; here
// each checks the documented outcome.
#include <CGAL/Content_aware_resizing_3/embedding.h>
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/protective_mesh.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace CAR = CGAL::Content_aware_resizing_3;

namespace {

// `text` in a file of the test folder, under `name`
std::string model_file(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(CAR3_TEST_TMP_DIR);
  const std::string path = std::string(CAR3_TEST_TMP_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// what read_model() made of the file at `path`: its points and faces, or
// its error message after the path
std::string outcome(const std::string& path) {
  try {
    const CAR::Polygon_soup soup = CAR::read_model(path);
    std::ostringstream out;
    for (const CAR::Vec3& p : soup.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << ", ";
    for (const auto& f : soup.polygons) out << f.size() << " faces' vertices, ";
    return out.str();
  } catch (const CAR::Input_error& e) {
    return std::string(e.what()).substr(path.size());
  }
}

// a coarse protective mesh of a model without an important vertex
CAR::Protective_mesh unimportant_mesh() {
  const CAR::Axis_box box{{{-1, -1, -1}}, {{1, 1, 1}}};
  const std::vector<CAR::Vec3> samples{{{0, 0, 0}}, {{0.5, 0, 0}}, {{0, 0.5, 0}}};
  CAR::Protective_mesh_options options;
  options.target_tets = 300;
  return CAR::make_protective_mesh(box, box.diagonal(), samples, {0, 0, 0}, options);
}

}  // namespace

// fuzz_model_reader: a `property` line before any `element` made CGAL's
// PLY reader take the back() of its empty element list
TEST(FuzzRegressions, PlyPropertyBeforeAnyElementIsAnInputError) {
  const std::string path = model_file(
      "property_first.ply",
      "ply\nformat ascii 1.0\nproperty float x\nelement vertex 3\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THROW(CAR::read_model(path), CAR::Input_error);
  // the second line is the format line for CGAL, whatever it holds
  const std::string second = model_file(
      "element_as_format.ply",
      "ply\nelement binary_little_endian 1.0\nproperty float x\nelement vertex 3\nend_header\n");
  EXPECT_THROW(CAR::read_model(second), CAR::Input_error);
}

// fuzz_model_reader: a vertex coordinate of another type than float or
// double (here a list), or a halfedge's source not a uint, was read as one
// through a null pointer
TEST(FuzzRegressions, PlyVertexCoordinateOfAnotherTypeIsAnInputError) {
  const std::string path = model_file(
      "list_coordinate.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty list uchar int y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 1 0 0\n1 1 0 0\n0 1 1 0\n3 0 1 2\n");
  EXPECT_THROW(CAR::read_model(path), CAR::Input_error);
  // the same for a halfedge's source or target, read as a uint
  const std::string halfedge =
      model_file("float_halfedge.ply",
                 "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                 "element halfedge 1\nproperty float source\nproperty uint target\nend_header\n"
                 "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 1\n");
  EXPECT_THROW(CAR::read_model(halfedge), CAR::Input_error);
}

// fuzz_model_reader: an element without properties of 10^15 items kept
// CGAL's PLY reader counting through them
TEST(FuzzRegressions, PlyElementCountBeyondTheFileIsAnInputError) {
  const std::string path = model_file(
      "huge_element.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement padding 1000000000000000\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THROW(CAR::read_model(path), CAR::Input_error);
}

// fuzz_model_reader: CGAL's PLY reader sized a binary face list by its
// int32 count of 2^31 - 1 before reading it (8 GB for a 200-byte file), and
// by a count it never read in a header without end_header (3 GB)
TEST(FuzzRegressions, PlyListCountsBeyondTheFileAreInputErrors) {
  const std::string header =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list int int vertex_indices\nend_header\n";
  std::string vertices(9 * sizeof(float), '\0');
  const float one = 1;
  std::memcpy(&vertices[3 * sizeof(float)], &one, sizeof one);  // (0 0 0) (1 0 0) (0 1 0)
  std::memcpy(&vertices[7 * sizeof(float)], &one, sizeof one);
  const auto face = [](std::int32_t count) {
    const std::int32_t values[4] = {count, 0, 1, 2};
    return std::string(reinterpret_cast<const char*>(values), sizeof values);
  };
  // refused before CGAL reads them: CGAL would allocate first, then fail
  const std::string binary = "ply\nformat binary_little_endian 1.0\n" + header + vertices;
  EXPECT_EQ(outcome(model_file("huge_list.ply", binary + face(2147483647))),
            ": unreadable mesh (PLY: a list of 2147483647 values)");
  EXPECT_EQ(outcome(model_file("negative_list.ply", binary + face(-1))),
            ": unreadable mesh (PLY: a list of -1 values)");
  // read as an unsigned count, an ASCII -1 is 2^32 - 1
  std::string unsigned_header = header;
  unsigned_header.replace(unsigned_header.find("list int"), 8, "list uint");
  const std::string ascii = "ply\nformat ascii 1.0\n" + unsigned_header + "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(outcome(model_file("minus_one_list.ply", ascii + "-1 0 1 2\n")),
            ": unreadable mesh (PLY: a list of 4294967295 values)");
  // cut off at a count, or without an end to its header, CGAL reads values it never set
  EXPECT_EQ(outcome(model_file("cut_at_count.ply", binary)),
            ": unreadable mesh (PLY: the body ends early or holds a value that does not parse)");
  std::string endless = ascii;
  endless.erase(endless.find("end_header"), 11);  // and its newline
  EXPECT_EQ(outcome(model_file("no_end_header.ply", endless)),
            ": unreadable mesh (PLY: no end_header line)");
  // an element count too large for size_t: CGAL refuses the line, the walk must not
  // count to SIZE_MAX
  std::string overflow = ascii;
  overflow.insert(overflow.find("element face"), "element padding " + std::string(40, '9') + "\n");
  EXPECT_EQ(outcome(model_file("count_overflow.ply", overflow)),
            ": unreadable mesh (PLY: an element without its count)");
  // the same files with the true count read
  EXPECT_EQ(CAR::read_model(model_file("good_binary.ply", binary + face(3))).polygons.size(), 1u);
  EXPECT_EQ(CAR::read_model(model_file("good_ascii.ply", ascii + "3 0 1 2\n")).polygons.size(), 1u);
}

// fuzz_model_reader: CGAL's OFF reader converted a face's vertex count of
// 5.6e72 to size_t (undefined) and allocated what the header counts
TEST(FuzzRegressions, OffCountsBeyondTheFileAreInputErrors) {
  const std::string face = model_file(
      "huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n" + std::string(70, '5') + " 0 1 2\n");
  EXPECT_THROW(CAR::read_model(face), CAR::Input_error);
  const std::string negative =
      model_file("negative_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n");
  EXPECT_THROW(CAR::read_model(negative), CAR::Input_error);
  const std::string index =
      model_file("negative_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -3\n");
  EXPECT_THROW(CAR::read_model(index), CAR::Input_error);
  const std::string header =
      model_file("huge_header.off", "OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THROW(CAR::read_model(header), CAR::Input_error);
  // the same with true counts, and a comment, reads
  const std::string good =
      model_file("good.off", "OFF\n# a triangle\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 # face\n");
  EXPECT_EQ(CAR::read_model(good).polygons.size(), 1u);
}

// fuzz_model_reader: in an ASCII COFF, CGAL's OFF scanner reads a vertex's
// or face's colour beyond the line's values once an earlier line had one
// (a line without a colour, or too short: here a null vector's data), and
// an STOFF's texture coordinates from indices it never set. Such files are
// read as plain OFF: their geometry, without colours or textures.
TEST(FuzzRegressions, OffColoursCgalWouldMisreadAreLeftOut) {
  const auto outcome = [](const std::string& name, const std::string& text) {
    return ::outcome(model_file(name, text));
  };
  const std::string triangle = "0 0 0, 1 0 0, 0 1 0, 3 faces' vertices, ";
  EXPECT_EQ(outcome("found.off", "COFF\n9  4 0?4 0?\x9c\n.`"),
            ": unreadable mesh (malformed or truncated file)");
  const std::string vertices = "COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0 0 255 0\n";
  EXPECT_EQ(outcome("vertex_uncoloured.off", vertices + "0 1 0\n3 0 1 2\n"), triangle);
  EXPECT_EQ(outcome("vertex_two_values.off", vertices + "0 1 0 7 7\n3 0 1 2\n"), triangle);
  EXPECT_EQ(outcome("negative_index.off", vertices + "0 1 0 -4\n3 0 1 2\n"), triangle);
  EXPECT_EQ(
      outcome("face_uncoloured.off", "COFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 9\n3 0 2 1\n"),
      triangle + "3 faces' vertices, ");
  EXPECT_EQ(outcome("texture_only.off",
                    "# textured\nSTOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"),
            triangle);
  // colours on every line, or on none, read as they are
  EXPECT_EQ(outcome("coloured.off", vertices + "0 1 0 0 0 255\n3 0 1 2 0.5 0.5 0.5 1\n"), triangle);
  EXPECT_EQ(outcome("indexed.off", "COFF\n3 1 0\n0 0 0 7\n1 0 0 8\n0 1 0 9\n3 0 1 2\n"), triangle);
  EXPECT_EQ(outcome("plain.off", "COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), triangle);
}

// fuzz_model_reader review: a vertex colour of another type than uchar, when
// CGAL reads the colours as uchar (here red and b are uchar, green a float
// and g a uchar), was read as one through a null pointer
TEST(FuzzRegressions, PlyColourOfAnotherTypeIsAnInputError) {
  const std::string path = model_file(
      "float_green.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nproperty float green\nproperty uchar g\n"
      "property uchar b\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n");
  EXPECT_EQ(outcome(path), ": unreadable mesh (PLY: vertex colour green of type float)");
  // float colours alone CGAL leaves unread: the model reads
  std::string floats = std::string("ply\nformat ascii 1.0\nelement vertex 3\n") +
                       "property float x\nproperty float y\nproperty float z\n" +
                       "property float red\nproperty float green\nproperty float blue\n" +
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                       "0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2\n";
  EXPECT_EQ(CAR::read_model(model_file("float_colours.ply", floats)).polygons.size(), 1u);
}

// fuzz_pipeline: a model without an important vertex built CGAL's k-d tree
// of the important points with none (Kd_tree::build() reads the first)
TEST(FuzzRegressions, ProtectiveMeshWithoutImportantVertices) {
  EXPECT_GT(unimportant_mesh().tets.size(), 0u);
}

// fuzz_pipeline: the paper's transfer on a model with no open part embedded
// no samples, through CGAL's make_property_map of an empty vector (&v[0])
TEST(FuzzRegressions, EmbeddingNoPoints) {
  const CAR::Protective_mesh mesh = unimportant_mesh();
  EXPECT_EQ(CAR::embed_points(mesh, CAR::tet_neighbors(mesh.tets), {}).size(), 0u);
}
