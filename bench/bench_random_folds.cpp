// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// No fold-over on random scenes (issue 8): every seed gives a scene of a few
// random parts (boxes, spheres, cylinders, solids of revolution, placed and
// sized at random, possibly touching or overlapping), random
// important parts (or none: importance from the geometry) and a random
// target in [0.5, 3] per axis, and is resized by car_resize itself (its
// default options, a small protective mesh). The property: exit 0 with no
// inverted tetrahedron (the report's count) and no face flipped against the
// naive scaling (quality.h, on the written file), or the documented failure,
// exit 1 "no fold-free result" with nothing written. Anything else (another
// exit, a crash, another error, a folded result) is a failure.
//   bench_random_folds N FIRST_SEED [WORK_DIR]
// runs the seeds FIRST_SEED .. FIRST_SEED + N - 1, prints one line per case
// and a summary, keeps the files of the cases that did not succeed in
// WORK_DIR (default random_folds/), and exits 1 if any case failed. The
// test suite runs 20 seeds, `cmake --build build --target long` 200.
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>
#include <CGAL/Content_aware_resizing_3/scene_generator.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "child_output.h"
#include "median.h"

namespace CAR = CGAL::Content_aware_resizing_3;
namespace fs = std::filesystem;

extern char** environ;

using car3_bench::json_number;
using car3_bench::read_text;

namespace {

// Protective-mesh size of every case: a few thousand tets keep a case
// within seconds on two cores.
constexpr int case_tets = 4000;

// Numbers from a seed alone, the same on every platform: std::mt19937_64 is
// specified exactly, the standard distributions are not.
class Random {
 public:
  explicit Random(std::uint64_t seed) : m_engine(seed) {}
  double uniform(double a, double b) { return a + (b - a) * double(m_engine() >> 11) * 0x1p-53; }
  int integer(int a, int b) { return a + int(m_engine() % std::uint64_t(b - a + 1)); }
  bool chance(double p) { return uniform(0, 1) < p; }

 private:
  std::mt19937_64 m_engine;
};

struct Random_case {
  CAR::Scene scene;
  CAR::Vec3 scale;
};

// 1 to 4 parts with centres in the unit cube, each important with
// probability 0.4; a target scale in [0.5, 3] per axis.
Random_case random_case(std::uint64_t seed) {
  Random random(seed);
  Random_case c;
  const int parts = random.integer(1, 4);
  for (int k = 0; k < parts; ++k) {
    const CAR::Vec3 centre{random.uniform(0, 1), random.uniform(0, 1), random.uniform(0, 1)};
    CAR::Polygon_soup part;
    std::string name;
    switch (random.integer(0, 3)) {
      case 0: {
        CAR::Axis_box box;
        for (int a = 0; a < 3; ++a) {
          const double half = random.uniform(0.03, 0.5);
          box.min[a] = centre[a] - half;
          box.max[a] = centre[a] + half;
        }
        part = CAR::make_box(box, random.integer(0, 2) * 0.05);
        name = "box";
        break;
      }
      case 1:
        part = CAR::make_icosphere(centre, random.uniform(0.05, 0.4), random.integer(1, 3));
        name = "sphere";
        break;
      case 2:
        part = CAR::make_cylinder(centre, random.integer(0, 2), random.uniform(0.03, 0.3),
                                  random.uniform(0.05, 0.6), random.integer(6, 48),
                                  random.integer(1, 12));
        name = "cylinder";
        break;
      default: {
        const double height = random.uniform(0.1, 0.8);
        std::vector<std::array<double, 2>> profile;
        for (int p = 0; p < 4; ++p)
          profile.push_back({random.uniform(0.02, 0.3), height * p / 3});
        part = CAR::make_surface_of_revolution(centre, profile, random.integer(8, 48));
        name = "revolution";
      }
    }
    c.scene.part_of_vertex.insert(c.scene.part_of_vertex.end(), part.points.size(),
                                  c.scene.part_names.size());
    c.scene.part_names.push_back(name + std::to_string(k));
    c.scene.part_is_important.push_back(random.chance(0.4));
    CAR::append(c.scene.soup, part);
  }
  for (double& s : c.scale) s = random.uniform(0.5, 3);
  return c;
}

std::string describe(const Random_case& c) {
  std::ostringstream s;
  s << "scale " << c.scale[0] << " " << c.scale[1] << " " << c.scale[2] << ", parts";
  for (std::size_t k = 0; k < c.scene.part_names.size(); ++k)
    s << " " << c.scene.part_names[k] << (c.scene.part_is_important[k] ? "*" : "");
  return s.str();
}

// the exit status of `argv` run with stderr to `err`, or 128 + the signal
int run(const std::vector<std::string>& argv, const fs::path& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid;
  int status = 0;
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0 || waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

enum class Outcome { success, clean_failure, failure };

struct Case_result {
  Outcome outcome = Outcome::failure;
  std::string detail;
  bool extent_missed = false;  // a success whose extent is off by more than the tolerance
};

// Runs car_resize on the case in `dir`, as a user would, and judges it.
Case_result resize_case(const Random_case& c, const fs::path& dir) {
  fs::remove_all(dir);  // an earlier run's output would count as written
  fs::create_directories(dir);
  const fs::path input = dir / "scene.off", output = dir / "resized.off", report = dir / "report";
  CAR::write_model(input.string(), c.scene.soup);
  std::vector<std::string> argv{CAR3_CAR_RESIZE, input.string(), "-o", output.string(),
                                "--scale"};
  for (double s : c.scale) {
    std::ostringstream text;
    text.precision(17);
    text << s;
    argv.push_back(text.str());
  }
  const std::vector<std::size_t> important = c.scene.important_vertices();
  if (!important.empty()) {
    std::ofstream ids(dir / "important.txt");
    for (std::size_t v : important) ids << v << "\n";
    argv.insert(argv.end(), {"--important", "ids:" + (dir / "important.txt").string()});
  }
  argv.insert(argv.end(), {"--tets", std::to_string(case_tets), "--report", report.string(),
                           "--quiet"});
  std::ofstream(dir / "command.txt") << [&] {
    std::string line;
    for (const std::string& a : argv) line += a + " ";
    return line + "\n";
  }();
  const int status = run(argv, dir / "stderr.txt");
  std::string message = read_text(dir / "stderr.txt");
  if (!message.empty() && message.back() == '\n') message.pop_back();
  const bool wrote = fs::exists(output) || fs::exists(report / "report.json");
  if (status == 1 && message.find("no fold-free result") != std::string::npos)
    return {wrote ? Outcome::failure : Outcome::clean_failure,
            wrote ? "exit 1 but files written" : "exit 1, nothing written"};
  if (status != 0) return {Outcome::failure, "exit " + std::to_string(status) + ": " + message};
  const std::string json = read_text(report / "report.json");
  const double inverted = json_number(json, "inverted_tets");
  const std::vector<CAR::Vec3> result = CAR::read_model(output.string()).points;
  if (result.size() != c.scene.soup.points.size())
    return {Outcome::failure, "the output has another vertex count"};
  const std::size_t flipped =
      CAR::flipped_faces(CAR::naive_scaling(c.scene.soup.points, c.scale), result,
                         CAR::triangulate_polygons(c.scene.soup).triangles);
  std::ostringstream detail;
  const CAR::Vec3 extent = CAR::extent_error(
      result, CAR::bounding_box(c.scene.soup.points).scaled(c.scale));
  const double worst = std::max({extent[0], extent[1], extent[2]});
  detail << json_number(json, "tets") << " tets, retries " << json_number(json, "retries")
         << ", " << inverted << " inverted, " << flipped << " flipped, extent error " << worst;
  return {inverted == 0 && flipped == 0 ? Outcome::success : Outcome::failure, detail.str(),
          worst > CAR::Resizing_options().extent_tolerance};
}

}  // namespace

int main(int argc, char** argv) {
  CAR::use_one_blas_thread();  // as car_resize: the three axes factorised at once
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_random_folds N FIRST_SEED [WORK_DIR]\n");
    return EXIT_FAILURE;
  }
  const int cases = std::atoi(argv[1]);
  const std::uint64_t first = std::strtoull(argv[2], nullptr, 10);
  const fs::path work = argc > 3 ? argv[3] : "random_folds";
  const char* outcome_name[] = {"success", "clean failure", "FAILURE"};
  std::vector<int> counts(3, 0);
  int extent_missed = 0;
  std::vector<std::string> seeds(3);
  std::vector<double> seconds;
  for (std::uint64_t seed = first; seed < first + std::uint64_t(cases); ++seed) {
    const Random_case c = random_case(seed);
    const fs::path dir = work / ("seed_" + std::to_string(seed));
    const auto t0 = std::chrono::steady_clock::now();
    Case_result r;
    try {
      r = resize_case(c, dir);
    } catch (const std::exception& e) {  // an unreadable output, for example
      r = {Outcome::failure, e.what()};
    }
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::printf("seed %llu: %s: %s (%s) %.1f s\n", (unsigned long long)seed, describe(c).c_str(),
                outcome_name[int(r.outcome)], r.detail.c_str(), seconds.back());
    std::fflush(stdout);
    ++counts[int(r.outcome)];
    extent_missed += r.extent_missed;
    seeds[int(r.outcome)] += " " + std::to_string(seed);
    if (r.outcome == Outcome::success) fs::remove_all(dir);
  }
  std::printf(
      "\n| cases | successes | of them, extent missed | clean failures | failures | median s "
      "per case |\n|---|---|---|---|---|---|\n| %d | %d | %d | %d | %d | %.1f |\n\n"
      "clean failures (exit 1, nothing written):%s\nfailures:%s\n",
      cases, counts[0], extent_missed, counts[1], counts[2], car3_bench::median(seconds),
      seeds[1].c_str(), seeds[2].c_str());
  if (counts[2] > 0)
    std::printf("replay one: bench_random_folds 1 SEED (files and command.txt in %s)\n",
                work.c_str());
  return counts[2] == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
