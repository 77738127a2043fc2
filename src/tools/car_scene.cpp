// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a synthetic scene, and optionally the ids of its important vertices,
// so that resizing can be run and judged on models with known answers.
//
//   car_scene NAME OUTPUT [--important-ids FILE] [--parts DIR]
//   car_scene --list
//
// --parts DIR also writes each part as DIR/<part name>.off, the scene as an
// assembly exported part by part.

#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace car3 = CGAL::Content_aware_resizing_3;

namespace {

const char* const usage =
    "usage: car_scene NAME OUTPUT [--important-ids FILE] [--parts DIR] | car_scene --list";

// the vertices of part k of `scene`, with its polygons
car3::Polygon_soup part_soup(const car3::Scene& scene, std::size_t k) {
  car3::Polygon_soup part;
  std::vector<std::size_t> index(scene.soup.points.size(), 0);
  for (std::size_t v = 0; v < scene.soup.points.size(); ++v)
    if (scene.part_of_vertex[v] == k) {
      index[v] = part.points.size();
      part.points.push_back(scene.soup.points[v]);
    }
  for (const auto& polygon : scene.soup.polygons)
    if (scene.part_of_vertex[polygon[0]] == k) {
      part.polygons.push_back(polygon);
      for (std::size_t& v : part.polygons.back()) v = index[v];
    }
  return part;
}

// one 0-based id per line, written beside the target and renamed over it, as
// write_model does, so a failure never leaves a partial file
void write_ids(const std::string& path, const std::vector<std::size_t>& ids) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temporary =
      target.parent_path() / (".tmp-" + target.filename().string() + "-" + std::to_string(::getpid()));
  std::error_code ec;
  {
    std::ofstream out(temporary);
    for (std::size_t id : ids) out << id << '\n';
    out.close();
    if (!out) {
      fs::remove(temporary, ec);
      throw car3::Input_error(path + ": cannot be written");
    }
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw car3::Input_error(path + ": cannot be written (" + ec.message() + ")");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 1 && (args[0] == "-h" || args[0] == "--help")) {
    std::cout << usage << "\n";
    return EXIT_SUCCESS;
  }
  if (args.size() == 1 && args[0] == "--list") {
    for (const std::string& name : car3::scene_names()) std::cout << name << "\n";
    return EXIT_SUCCESS;
  }
  std::string ids_path, parts_dir;
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--important-ids") {
      if (i + 1 == args.size() || !ids_path.empty()) {
        std::cerr << usage << "\n";
        return 2;
      }
      ids_path = args[++i];
    } else if (args[i] == "--parts") {
      if (i + 1 == args.size() || !parts_dir.empty()) {
        std::cerr << usage << "\n";
        return 2;
      }
      parts_dir = args[++i];
    } else if (args[i].size() > 1 && args[i][0] == '-') {
      std::cerr << "car_scene: unknown option " << args[i] << "\n";
      return 2;
    } else {
      positional.push_back(args[i]);
    }
  }
  if (positional.size() != 2) {
    std::cerr << usage << "\n";
    return 2;
  }
  try {
    const car3::Scene scene = car3::make_scene(positional[0]);
    car3::write_model(positional[1], scene.soup);
    const std::vector<std::size_t> important = scene.important_vertices();
    if (!ids_path.empty()) write_ids(ids_path, important);
    std::error_code ec;  // a folder that cannot be made shows as a file that cannot be written
    if (!parts_dir.empty()) std::filesystem::create_directories(parts_dir, ec);
    for (std::size_t k = 0; k < scene.part_names.size() && !parts_dir.empty(); ++k)
      car3::write_model((std::filesystem::path(parts_dir) / (scene.part_names[k] + ".off")).string(),
                        part_soup(scene, k));
    std::cout << positional[0] << ": " << scene.soup.points.size() << " vertices, "
              << scene.soup.polygons.size() << " triangles, " << scene.part_names.size()
              << " parts, " << important.size() << " important vertices -> " << positional[1]
              << "\n";
  } catch (const car3::Input_error& e) {
    std::cerr << "car_scene: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "car_scene: " << e.what() << "\n";
    return 2;
  }
  return EXIT_SUCCESS;
}
