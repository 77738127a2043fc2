// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The paper's Table 1 (model, N-F, N-T, X:Y:Z, Init, Run, Inter), with a
// column per stage and the peak memory, for models and their Loop
// subdivisions, beside the peers measured in the same run on the same files:
// read + write alone (the floor), naive scaling, the paper's literal energy
// with PCG + incomplete Cholesky (the paper's solver), and CGAL's
// Surface_mesh_deformation (ARAP) pulled by handles at the model's extremes.
// Every figure is the median over RUNS child processes, each timed by the
// parent and reporting its own peak memory (VmHWM); car_resize reports its
// stages through --timings. Init is the median of each run's sum of the
// stages between reading and solving. Then the 1- against 2-thread speed-up and the log-log slope of
// every stage against the faces.
//
//   bench_table1 [--runs N] [--levels L] [--tets T] [--scale SX SY SZ]
//                [--arap-max-faces F] [--tets-sweep T1,T2,...] [--work DIR] MODEL...
//
// ARAP and the 1-thread runs are only made for models of at most F faces
// (400000): ARAP's factorisation of a million-vertex Laplacian takes minutes.
//
// `--tets-sweep` also runs the first model (unsubdivided) at each tet count.
//
// Printed as Markdown for bench/RESULTS.md; the scaling also as CSV and as
// log-log plots of time and memory, DIR/scaling.csv, DIR/scaling.png (against
// the faces) and DIR/tets.png (against the tets). The child modes (`--floor`, `--naive`, `--arap`) are this
// program run by itself.
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>
#include <CGAL/subdivision_method_3.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "child_output.h"
#include "huge_pages.h"
#include "median.h"
#include "render.h"
#include "report.h"

extern char** environ;

namespace CAR = CGAL::Content_aware_resizing_3;
using car3_bench::json_number;
using car3_bench::median;
using car3_bench::read_text;
using Clock = std::chrono::steady_clock;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ------------------------------------------------------------ child modes

CAR::Vec3 box_centre(const std::vector<CAR::Vec3>& points) {
  const CAR::Axis_box box = CAR::bounding_box(points);
  return {box.center(0), box.center(1), box.center(2)};
}

// what a child mode tells its parent: its seconds and its own peak memory
// (wait4's maxrss would also count the parent's, inherited through vfork)
void write_stats(const std::string& path, double init, double run) {
  std::ofstream(path) << "init " << init << " run " << run << " peak "
                      << CAR::cli::peak_memory_mb() << "\n";
}

// read + write: what no resizing can beat
int floor_mode(const std::string& in, const std::string& out, const std::string& stats) {
  CAR::write_model(out, CAR::read_model(in));
  write_stats(stats, 0, 0);
  return 0;
}

// naive non-uniform scaling about the box centre
int naive_mode(const std::string& in, const std::string& out, const CAR::Vec3& scale,
               const std::string& stats) {
  CAR::Polygon_soup soup = CAR::read_model(in);
  const CAR::Vec3 c = box_centre(soup.points);
  for (CAR::Vec3& p : soup.points)
    for (int a = 0; a < 3; ++a) p[a] = c[a] + scale[a] * (p[a] - c[a]);
  CAR::write_model(out, soup);
  write_stats(stats, 0, 0);
  return 0;
}

// CGAL's ARAP: every vertex in the region of interest, the vertices within
// 1% of the extent of a stretched axis's two extremes as handles, moved to
// their naively scaled places. Writes its preprocessing and deformation
// seconds and its peak memory to `stats`.
int arap_mode(const std::string& in, const std::string& out, const CAR::Vec3& scale,
              const std::string& stats) {
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(in, mesh) || is_empty(mesh)) {
    std::cerr << "arap: " << in << " is not a polygon mesh CGAL can read\n";
    return 3;
  }
  if (CGAL::Polygon_mesh_processing::connected_components(
          mesh, mesh.add_property_map<Mesh::Face_index, std::size_t>("f:c").first) != 1) {
    std::cerr << "arap: " << in << " has more than one component\n";
    return 3;
  }
  const auto t0 = Clock::now();
  std::vector<CAR::Vec3> points;
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    points.push_back({p.x(), p.y(), p.z()});
  }
  const CAR::Axis_box box = CAR::bounding_box(points);
  const CAR::Vec3 c = box_centre(points);
  CGAL::Surface_mesh_deformation<Mesh> deformation(mesh);
  deformation.insert_roi_vertices(mesh.vertices().begin(), mesh.vertices().end());
  std::vector<Mesh::Vertex_index> handles;
  for (Mesh::Vertex_index v : mesh.vertices())
    for (int a = 0; a < 3; ++a) {
      const double x = points[v.idx()][a], band = 0.01 * box.extent(a);
      if (scale[a] != 1 && (x <= box.min[a] + band || x >= box.max[a] - band)) {
        handles.push_back(v);
        break;
      }
    }
  deformation.insert_control_vertices(handles.begin(), handles.end());
  if (!deformation.preprocess()) {
    std::cerr << "arap: the factorisation failed\n";
    return 3;
  }
  const double init = seconds_since(t0);
  const auto t1 = Clock::now();
  for (Mesh::Vertex_index v : handles) {
    const CAR::Vec3& p = points[v.idx()];
    deformation.set_target_position(
        v, Kernel::Point_3(c[0] + scale[0] * (p[0] - c[0]), c[1] + scale[1] * (p[1] - c[1]),
                           c[2] + scale[2] * (p[2] - c[2])));
  }
  deformation.deform();  // CGAL's defaults: 5 iterations, tolerance 1e-4
  const double run = seconds_since(t1);
  CGAL::IO::write_polygon_mesh(out, mesh, CGAL::parameters::stream_precision(17));
  write_stats(stats, init, run);
  return 0;
}

// ------------------------------------------------------------ measuring

struct Child {
  double seconds = 0;
  int status = -1;
};

Child run_child(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  Child child;
  const auto t0 = Clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
    posix_spawn_file_actions_destroy(&actions);
    return child;
  }
  int status = 0;
  pid_t waited = 0;
  do waited = waitpid(pid, &status, 0);
  while (waited < 0 && errno == EINTR);
  child.seconds = seconds_since(t0);
  child.status = waited == pid && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  posix_spawn_file_actions_destroy(&actions);
  return child;
}

const std::vector<std::string> stages{"read",     "saliency", "vulnerability", "symmetry",
                                      "tetmesh",  "transfer", "embed",         "factor",
                                      "solve",    "interpolate", "write",      "total"};
// the paper's initialisation: everything between reading and solving,
// car_resize's "init" (its stages overlap: saliency, vulnerability and
// symmetry run side by side, and the tet mesh, the embedding and the
// transfer may run beside the symmetry); for builds without that key, the
// sum of these, "analysis" being the wall time of the first three
const std::vector<std::string> init_stages{"analysis", "tetmesh", "transfer", "embed", "factor"};

// car_resize's medians over `runs`: the stages, their initialisation sum
// ("init"), the wall time, the peak memory; the tets, retries and threads of
// the last run
struct Ours {
  std::map<std::string, double> stage;
  double wall = 0, peak_mb = 0, tets = 0, retries = 0, threads = 0;
  bool ok = false;
};

Ours run_ours(const std::string& car_resize, const std::string& in, const std::string& out,
              const CAR::Vec3& scale, std::size_t tets, int runs, const std::string& work,
              const std::vector<std::string>& extra) {
  const std::string timings = work + "/timings.json";
  std::map<std::string, std::vector<double>> samples;
  std::vector<double> wall, peak;
  Ours ours;
  for (int r = 0; r < runs; ++r) {
    std::vector<std::string> args{car_resize,  in,
                                  "-o",        out,
                                  "--scale",   std::to_string(scale[0]),
                                  std::to_string(scale[1]), std::to_string(scale[2]),
                                  "--tets",    std::to_string(tets),
                                  "--timings", timings,
                                  "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::filesystem::remove(timings);
    const Child child = run_child(args);
    if (child.status != 0) return ours;
    const std::string text = read_text(timings);
    for (const std::string& s : stages) samples[s].push_back(json_number(text, s));
    double init = json_number(text, "init");
    if (std::isnan(init)) {
      init = 0;
      for (const std::string& s : init_stages) init += json_number(text, s);
    }
    samples["init"].push_back(init);
    wall.push_back(child.seconds);
    peak.push_back(json_number(text, "peak_memory_mb"));
    ours.tets = json_number(text, "tets");
    ours.retries = json_number(text, "retries");
    ours.threads = json_number(text, "threads");
  }
  for (const auto& [s, values] : samples) ours.stage[s] = median(values);
  ours.wall = median(wall);
  ours.peak_mb = median(peak);
  ours.ok = true;
  return ours;
}

struct Peer {
  double seconds = std::nan(""), peak_mb = std::nan(""), init = std::nan(""), run = std::nan("");
};

// a child mode of this program, the last argument its stats file
Peer run_peer(const std::vector<std::string>& args, int runs) {
  std::vector<double> seconds, peak, init, run;
  for (int r = 0; r < runs; ++r) {
    std::filesystem::remove(args.back());
    const Child child = run_child(args);
    if (child.status != 0) return {};
    seconds.push_back(child.seconds);
    std::istringstream in(read_text(args.back()));
    std::string word;
    double i = 0, u = 0, m = 0;
    in >> word >> i >> word >> u >> word >> m;
    init.push_back(i);
    run.push_back(u);
    peak.push_back(m);
  }
  return {median(seconds), median(peak), median(init), median(run)};
}

std::string fixed(double v, int digits = 2) {
  if (std::isnan(v)) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// a table row's cells from the stages on: every stage, the peak memory, the retries
void print_stage_cells(const Ours& ours) {
  for (const std::string& s : stages)
    std::printf(" %s |", fixed(ours.stage.at(s), s == "interpolate" ? 4 : 3).c_str());
  std::printf(" %.0f | %.0f |\n", ours.peak_mb, ours.retries);
}

// least-squares slope of log y against log x
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(std::max(y[i], 1e-6));
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// ------------------------------------------------------------ the plot

void draw_line(CAR::cli::Image& image, double x0, double y0, double x1, double y1,
               const CAR::cli::Rgb& colour) {
  const int steps = int(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
  for (int k = 0; k <= steps; ++k) {
    const double t = double(k) / steps;
    const int x = int(std::lround(x0 + t * (x1 - x0))), y = int(std::lround(y0 + t * (y1 - y0)));
    image.fill_rectangle(x - 1, y - 1, 3, 3, colour);
  }
}

// One log-log panel: a line per series and model family (`x[m]`,
// `y.at(series)[m]`), coloured by series.
struct Panel {
  std::string title, unit;
  std::vector<std::vector<double>> x;
  std::map<std::string, std::vector<std::vector<double>>> y;
  std::vector<std::string> plotted;
};

void draw_panel(CAR::cli::Image& image, int x_offset, int width, const std::string& x_label,
                const Panel& panel) {
  using CAR::cli::Rgb;
  const int height = image.height, left = x_offset + 100, right = x_offset + width - 220;
  const int top = 40, bottom = 70;
  // the ranges of the points a log axis can show (positive and finite)
  auto shown = [](double v) { return v > 0 && std::isfinite(v); };
  double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
  for (std::size_t m = 0; m < panel.x.size(); ++m)
    for (std::size_t k = 0; k < panel.x[m].size(); ++k) {
      if (!shown(panel.x[m][k])) continue;
      x0 = std::min(x0, panel.x[m][k]);
      x1 = std::max(x1, panel.x[m][k]);
      for (const std::string& s : panel.plotted) {
        const double v = panel.y.at(s)[m][k];
        if (shown(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
      }
    }
  if (x0 > x1 || y0 > y1) return;  // nothing to draw
  const double lx0 = std::floor(std::log10(x0)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(x1)));
  const double ly0 = std::floor(std::log10(y0)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(y1)));
  auto px = [&](double v) { return left + (std::log10(v) - lx0) / (lx1 - lx0) * (right - left); };
  auto py = [&](double v) {
    return height - bottom - (std::log10(v) - ly0) / (ly1 - ly0) * (height - top - bottom);
  };
  const Rgb grey{{200, 200, 200}}, black{{0, 0, 0}};
  // decades, and for a span of one or two decades the 2 and 5 between them
  auto ticks = [](double e0, double e1) {
    std::vector<double> at;
    for (double e = e0; e <= e1; ++e)
      for (double f : {1.0, 2.0, 5.0})
        if ((f == 1 || e1 - e0 <= 2) && e + std::log10(f) <= e1) at.push_back(f * std::pow(10, e));
    return at;
  };
  auto label = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, v >= 1e4 || v < 1e-2 ? "%.0e" : "%g", v);
    return std::string(text);
  };
  for (double v : ticks(lx0, lx1)) {
    draw_line(image, px(v), top, px(v), height - bottom, grey);
    CAR::cli::draw_text(image, int(px(v)) - 20, height - bottom + 10, label(v), 2, black);
  }
  for (double v : ticks(ly0, ly1)) {
    draw_line(image, left, py(v), right, py(v), grey);
    CAR::cli::draw_text(image, x_offset + 8, int(py(v)) - 8, label(v) + " " + panel.unit, 2, black);
  }
  CAR::cli::draw_text(image, left + 150, height - 30, x_label + " (log)", 2, black);
  CAR::cli::draw_text(image, left, 10, panel.title, 2, black);
  const std::vector<Rgb> palette{{{214, 39, 40}},  {{31, 119, 180}}, {{44, 160, 44}},
                                 {{255, 127, 14}}, {{148, 103, 189}}, {{140, 86, 75}},
                                 {{227, 119, 194}}, {{127, 127, 127}}, {{188, 189, 34}},
                                 {{23, 190, 207}},  {{0, 0, 0}}};
  for (std::size_t k = 0; k < panel.plotted.size(); ++k) {
    const Rgb colour = palette[k % palette.size()];
    const auto& series = panel.y.at(panel.plotted[k]);
    for (std::size_t m = 0; m < panel.x.size(); ++m)
      for (std::size_t i = 0; i + 1 < panel.x[m].size(); ++i) {
        const double a = series[m][i], b = series[m][i + 1];
        if (shown(a) && shown(b) && shown(panel.x[m][i]) && shown(panel.x[m][i + 1]))
          draw_line(image, px(panel.x[m][i]), py(a), px(panel.x[m][i + 1]), py(b), colour);
      }
    image.fill_rectangle(right + 20, top + 30 * int(k) + 4, 20, 8, colour);
    CAR::cli::draw_text(image, right + 48, top + 30 * int(k), panel.plotted[k], 2, black);
  }
}

// the panels side by side, against `x_label`
void plot_loglog(const std::string& path, const std::string& x_label,
                 const std::vector<Panel>& panels) {
  const int panel_width = 1000;
  CAR::cli::Image image(panel_width * int(panels.size()), 700,
                        CAR::cli::Rgb{{255, 255, 255}});
  for (std::size_t k = 0; k < panels.size(); ++k)
    draw_panel(image, panel_width * int(k), panel_width, x_label, panels[k]);
  CAR::cli::write_png_file(path, image);
}

// the stages a time panel draws
const std::vector<std::string> plotted_stages{"read",     "saliency", "vulnerability", "symmetry",
                                              "tetmesh",  "transfer", "factor",        "solve",
                                              "write",    "total"};

// seconds per stage, and beside them the peak memory, against `against`
std::vector<Panel> time_and_memory(const std::string& against,
                                   const std::vector<std::vector<double>>& x,
                                   const std::map<std::string, std::vector<std::vector<double>>>& y) {
  Panel time{"seconds per stage against " + against + ", log-log", "s", x, y, plotted_stages};
  Panel memory{"peak memory against " + against + ", log-log", "MB", x, y, {"peak MB"}};
  return {time, memory};
}

struct Row {
  std::string name;
  std::size_t faces = 0;
  Ours ours, paper, one_thread, cached;
  Peer floor, naive, arap;
};

// Time and memory against the tets: the first model at each of `counts`,
// printed as a table with the slopes and plotted to DIR/tets.png.
void sweep_tets(const std::string& name, const std::string& file, const std::string& out,
                const CAR::Vec3& scale, const std::vector<std::size_t>& counts, int runs,
                const std::string& work) {
  std::printf("\n%s against the tets, stretch %.1f:%.1f:%.1f, medians of %d runs, seconds\n\n"
              "| --tets | N-T |",
              name.c_str(), scale[0], scale[1], scale[2], runs);
  for (const std::string& s : stages) std::printf(" %s |", s.c_str());
  std::printf(" peak MB | retries |\n|---|---|");
  for (std::size_t k = 0; k <= stages.size() + 1; ++k) std::printf("---|");
  std::printf("\n");
  std::vector<double> tets;
  std::map<std::string, std::vector<double>> y;
  for (std::size_t count : counts) {
    std::cerr << "bench_table1: " << name << " at --tets " << count << "\n";
    const Ours ours = run_ours(CAR3_CAR_RESIZE, file, out, scale, count, runs, work, {});
    if (!ours.ok) {
      std::printf("| %zu | failed |\n", count);
      continue;
    }
    std::printf("| %zu | %.0f |", count, ours.tets);
    print_stage_cells(ours);
    tets.push_back(ours.tets);
    for (const std::string& s : stages) y[s].push_back(ours.stage.at(s));
    y["peak MB"].push_back(ours.peak_mb);
  }
  if (tets.size() < 2) return;
  std::printf("| log-log slope | |");
  for (const std::string& s : stages) std::printf(" %.2f |", loglog_slope(tets, y[s]));
  std::printf(" %.2f | |\n", loglog_slope(tets, y["peak MB"]));
  std::map<std::string, std::vector<std::vector<double>>> family;
  for (const auto& [series, values] : y) family[series] = {values};
  plot_loglog(work + "/tets.png", "tets", time_and_memory("tets", {tets}, family));
  std::printf("\nplot: %s/tets.png\n", work.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  // as car_resize, and for the children it starts: the floor and the peers
  // are measured under the same allocation as the package
  CAR::cli::restart_with_huge_pages(argv);
  try {
    const std::string self = std::filesystem::canonical("/proc/self/exe").string();
    const std::string mode = argc > 1 ? argv[1] : "";
    auto scale_at = [&](int i) {
      return CAR::Vec3{std::stod(argv[i]), std::stod(argv[i + 1]), std::stod(argv[i + 2])};
    };
    if (mode == "--floor" && argc == 5) return floor_mode(argv[2], argv[3], argv[4]);
    if (mode == "--naive" && argc == 8) return naive_mode(argv[2], argv[3], scale_at(4), argv[7]);
    if (mode == "--arap" && argc == 8) return arap_mode(argv[2], argv[3], scale_at(4), argv[7]);

    int runs = 5, levels = 2;
    std::vector<std::size_t> tets_sweep;
    std::size_t tets = 50000, arap_max_faces = 400000;
    CAR::Vec3 scale{1.5, 1.0, 1.8};  // the paper's largest model (its Fig. 10)
    const CAR::Vec3 second_scale{1.2, 1.3, 1.0};  // the cached run's other target
    std::string work = "/tmp/car3_table1";
    std::vector<std::string> models;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--runs" && i + 1 < argc) runs = std::stoi(argv[++i]);
      else if (a == "--levels" && i + 1 < argc) levels = std::stoi(argv[++i]);
      else if (a == "--tets" && i + 1 < argc) tets = std::stoul(argv[++i]);
      else if (a == "--arap-max-faces" && i + 1 < argc) arap_max_faces = std::stoul(argv[++i]);
      else if (a == "--work" && i + 1 < argc) work = argv[++i];
      else if (a == "--tets-sweep" && i + 1 < argc) {
        std::istringstream list(argv[++i]);
        for (std::string t; std::getline(list, t, ',');) {
          std::size_t count = 0;
          const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), count);
          if (error != std::errc() || end != t.data() + t.size() || count < 100 ||
              std::find(tets_sweep.begin(), tets_sweep.end(), count) != tets_sweep.end()) {
            std::cerr << "bench_table1: --tets-sweep: distinct counts of at least 100 expected\n";
            return 2;
          }
          tets_sweep.push_back(count);
        }
      }
      else if (a == "--scale" && i + 3 < argc) {
        scale = scale_at(i + 1);
        i += 3;
      } else if (!a.empty() && a[0] == '-') {
        std::cerr << "bench_table1: unknown option " << a << "\n";
        return 2;
      } else {
        models.push_back(a);
      }
    }
    if (models.empty()) {
      std::cerr << "usage: bench_table1 [--runs N] [--levels L] [--tets T] [--scale SX SY SZ] "
                   "[--arap-max-faces F] [--tets-sweep T1,T2,...] [--work DIR] MODEL...\n";
      return 2;
    }
    std::filesystem::create_directories(work);
    const std::string out = work + "/out.off", stats = work + "/stats.txt";
    const std::vector<std::string> scale_args{std::to_string(scale[0]), std::to_string(scale[1]),
                                              std::to_string(scale[2])};

    // the models and their Loop subdivisions, written where the children read them
    struct Input {
      std::string name, file;
      std::size_t faces;
    };
    std::vector<Input> inputs;
    for (const std::string& model : models) {
      Mesh mesh;
      if (!CGAL::IO::read_polygon_mesh(model, mesh)) {
        std::cerr << "bench_table1: cannot read " << model << " as a polygon mesh\n";
        return 2;
      }
      const std::string stem = std::filesystem::path(model).stem().string();
      for (int level = 0; level <= levels; ++level) {
        if (level > 0)
          CGAL::Subdivision_method_3::Loop_subdivision(mesh,
                                                       CGAL::parameters::number_of_iterations(1));
        const std::string name = level == 0 ? stem : stem + " Loop " + std::to_string(level);
        const std::string file = work + "/" + stem + "_" + std::to_string(level) + ".off";
        CGAL::IO::write_polygon_mesh(file, mesh, CGAL::parameters::stream_precision(17));
        inputs.push_back({name, file, num_faces(mesh)});
      }
    }

    std::vector<Row> rows;
    for (const auto& [name, file, faces] : inputs) {
      Row row;
      row.name = name;
      row.faces = faces;
      std::cerr << "bench_table1: " << name << " (" << row.faces << " faces)\n";
      row.ours = run_ours(CAR3_CAR_RESIZE, file, out, scale, tets, runs, work, {});
      row.paper = run_ours(CAR3_CAR_RESIZE, file, out, scale, tets, runs, work,
                           {"--energy", "paper", "--linear-solver", "pcg"});
      // a second target on the cached model: the cache is made by one run
      // at the table's stretch, then each run resizes for another
      const std::string cache = work + "/cache";
      std::filesystem::remove_all(cache);
      run_ours(CAR3_CAR_RESIZE, file, out, scale, tets, 1, work, {"--cache", cache});
      row.cached = run_ours(CAR3_CAR_RESIZE, file, out, second_scale, tets, runs, work,
                            {"--cache", cache});
      row.floor = run_peer({self, "--floor", file, out, stats}, runs);
      std::vector<std::string> naive{self, "--naive", file, out};
      naive.insert(naive.end(), scale_args.begin(), scale_args.end());
      naive.push_back(stats);
      row.naive = run_peer(naive, runs);
      if (row.faces <= arap_max_faces) {
        std::vector<std::string> arap{self, "--arap", file, out};
        arap.insert(arap.end(), scale_args.begin(), scale_args.end());
        arap.push_back(stats);
        row.arap = run_peer(arap, runs);
        row.one_thread = run_ours(CAR3_CAR_RESIZE, file, out, scale, tets, runs, work,
                                  {"--threads", "1"});
      }
      rows.push_back(row);
    }

    std::printf("stretch %.1f:%.1f:%.1f, --tets %zu, medians of %d runs, seconds\n\n", scale[0],
                scale[1], scale[2], tets, runs);
    std::printf("| model | N-F | N-T | Init | Run | Inter | read | saliency | vulnerability | "
                "symmetry | tet mesh | transfer | embed | factor | solve | interpolate | write | "
                "total | peak MB | retries |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|"
                "---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
      if (!r.ours.ok) {
        std::printf("| %s | %zu | failed |\n", r.name.c_str(), r.faces);
        continue;
      }
      const auto& s = r.ours.stage;
      std::printf("| %s | %zu | %.0f | %s | %s | %s |", r.name.c_str(), r.faces, r.ours.tets,
                  fixed(s.at("init")).c_str(), fixed(s.at("solve"), 3).c_str(),
                  fixed(s.at("interpolate"), 4).c_str());
      print_stage_cells(r.ours);
    }

    std::printf("\nthe peers, wall seconds of the whole process (peak MB); cached: another "
                "target (%.1f:%.1f:%.1f) with --cache made by a run at the table's\n\n| model "
                "| N-F | read + write | naive scaling | ours | ours / floor | ours cached "
                "(its solve) | paper energy + PCG (its solve) | CGAL ARAP (init + deform) "
                "|\n|---|---|---|---|---|---|---|---|---|\n",
                second_scale[0], second_scale[1], second_scale[2]);
    for (const Row& r : rows)
      std::printf("| %s | %zu | %s (%.0f) | %s (%.0f) | %s (%.0f) | %s | %s (%s) (%.0f) | %s (%s) "
                  "(%.0f) | %s (%s + %s) (%.0f) |\n",
                  r.name.c_str(), r.faces, fixed(r.floor.seconds).c_str(), r.floor.peak_mb,
                  fixed(r.naive.seconds).c_str(), r.naive.peak_mb, fixed(r.ours.wall).c_str(),
                  r.ours.peak_mb, fixed(r.ours.wall / r.floor.seconds, 1).c_str(),
                  fixed(r.cached.ok ? r.cached.wall : std::nan("")).c_str(),
                  fixed(r.cached.ok ? r.cached.stage.at("solve") : std::nan(""), 3).c_str(),
                  r.cached.peak_mb,
                  fixed(r.paper.ok ? r.paper.wall : std::nan("")).c_str(),
                  fixed(r.paper.ok ? r.paper.stage.at("solve") : std::nan(""), 3).c_str(),
                  r.paper.peak_mb, fixed(r.arap.seconds).c_str(), fixed(r.arap.init).c_str(),
                  fixed(r.arap.run).c_str(), r.arap.peak_mb);

    std::printf("\n1 thread against the default (`--threads 1`; the default used %.0f), "
                "seconds and speed-up\n\n| model | N-F |",
                rows.empty() ? 0.0 : rows.front().ours.threads);
    for (const std::string& s : stages) std::printf(" %s |", s.c_str());
    std::printf("\n|---|---|");
    for (std::size_t k = 0; k < stages.size(); ++k) std::printf("---|");
    std::printf("\n");
    for (const Row& r : rows) {
      if (!r.ours.ok || !r.one_thread.ok) continue;
      std::printf("| %s | %zu |", r.name.c_str(), r.faces);
      for (const std::string& s : stages) {
        const double one = r.one_thread.stage.at(s), many = r.ours.stage.at(s);
        std::printf(" %s / %s = %s |", fixed(one, 3).c_str(), fixed(many, 3).c_str(),
                    many > 0 ? (fixed(one / many) + "x").c_str() : "-");
      }
      std::printf("\n");
    }

    // the log-log slopes of each stage against the faces, per model family
    std::ofstream csv(work + "/scaling.csv");
    csv << "model,faces,tets";
    for (const std::string& s : stages) csv << "," << s;
    csv << ",peak_mb\n";
    for (const Row& r : rows) {
      if (!r.ours.ok) continue;
      csv << '"' << r.name << "\"," << r.faces << "," << r.ours.tets;
      for (const std::string& s : stages) csv << "," << r.ours.stage.at(s);
      csv << "," << r.ours.peak_mb << "\n";
    }
    std::printf("\nlog-log slope of each stage against the faces, over a model's subdivisions\n\n"
                "| model | faces |");
    for (const std::string& s : stages) std::printf(" %s |", s.c_str());
    std::printf(" peak MB |\n|---|---|");
    for (std::size_t k = 0; k <= stages.size(); ++k) std::printf("---|");
    std::printf("\n");
    std::vector<std::vector<double>> family_faces;
    std::map<std::string, std::vector<std::vector<double>>> family_values;
    for (std::size_t begin = 0; begin < rows.size(); begin += std::size_t(levels) + 1) {
      std::vector<double> faces, peak;
      std::map<std::string, std::vector<double>> y;
      for (std::size_t k = begin; k < begin + std::size_t(levels) + 1 && k < rows.size(); ++k) {
        if (!rows[k].ours.ok) continue;
        faces.push_back(double(rows[k].faces));
        peak.push_back(rows[k].ours.peak_mb);
        for (const std::string& s : stages) y[s].push_back(rows[k].ours.stage.at(s));
      }
      if (faces.size() < 2) continue;
      std::printf("| %s | %.0f-%.0f |", rows[begin].name.c_str(), faces.front(), faces.back());
      for (const std::string& s : stages) std::printf(" %.2f |", loglog_slope(faces, y[s]));
      std::printf(" %.2f |\n", loglog_slope(faces, peak));
      family_faces.push_back(faces);
      for (const std::string& s : stages) family_values[s].push_back(y[s]);
      family_values["peak MB"].push_back(peak);
    }
    if (!family_faces.empty()) {
      plot_loglog(work + "/scaling.png", "faces",
                  time_and_memory("faces", family_faces, family_values));
      std::printf("\nplot: %s/scaling.png\n", work.c_str());
    }
    if (!tets_sweep.empty()) sweep_tets(inputs.front().name, inputs.front().file, out, scale,
                                         tets_sweep, runs, work);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_table1: " << e.what() << "\n";
    return 1;
  }
}
