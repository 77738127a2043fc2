// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_options.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {
namespace {

double parse_number(const std::string& text, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  // an overflow gives infinity; an underflow (ERANGE too) a tiny number, accepted
  if (text.empty() || end != begin + text.size() || !std::isfinite(value))
    throw Input_error(what + ": '" + text + "' is not a finite number");
  return value;
}

std::vector<double> parse_numbers(const std::string& list, std::size_t count,
                                  const std::string& what) {
  std::vector<double> values;
  std::stringstream stream(list);
  std::string item;
  while (std::getline(stream, item, ',')) values.push_back(parse_number(item, what));
  if (values.size() != count || (!list.empty() && list.back() == ','))
    throw Input_error(what + ": expected " + std::to_string(count) + " comma-separated numbers");
  return values;
}

long parse_integer(const std::string& text, const std::string& what, long low, long high) {
  const double v = parse_number(text, what);
  if (v != std::floor(v) || v < double(low) || v > double(high))
    throw Input_error(what + ": '" + text + "' must be an integer in [" + std::to_string(low) +
                      ", " + std::to_string(high) + "]");
  return long(v);
}

}  // namespace

Region_spec parse_region_spec(const std::string& text, const std::string& flag) {
  const std::string what = flag + " " + text;
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw Input_error(what + ": expected box:, sphere:, ids: or component:");
  const std::string kind = text.substr(0, colon), rest = text.substr(colon + 1);
  Region_spec spec;
  spec.text = text;
  spec.flag = flag;
  if (kind == "box") {
    spec.kind = Region_spec::Kind::box;
    spec.numbers = parse_numbers(rest, 6, what);
    for (int a = 0; a < 3; ++a)
      if (!(spec.numbers[a] <= spec.numbers[a + 3]))
        throw Input_error(what + ": the first corner must be below the second on every axis");
  } else if (kind == "sphere") {
    spec.kind = Region_spec::Kind::sphere;
    spec.numbers = parse_numbers(rest, 4, what);
    if (!(spec.numbers[3] > 0)) throw Input_error(what + ": the radius must be positive");
  } else if (kind == "ids") {
    spec.kind = Region_spec::Kind::ids;
    if (rest.empty()) throw Input_error(what + ": missing file name");
    spec.file = rest;
  } else if (kind == "component") {
    spec.kind = Region_spec::Kind::component;
    spec.numbers = {double(parse_integer(rest, what, 0, 1L << 40))};
  } else {
    throw Input_error(what + ": unknown region kind '" + kind +
                      "' (expected box, sphere, ids or component)");
  }
  return spec;
}

std::vector<std::size_t> select_region(const Region_spec& spec, const Polygon_soup& soup,
                                       const std::vector<std::size_t>& component,
                                       std::size_t number_of_components) {
  const std::string what = spec.flag + " " + spec.text;
  std::vector<std::size_t> selected;
  const auto& n = spec.numbers;
  switch (spec.kind) {
    case Region_spec::Kind::box:
      for (std::size_t i = 0; i < soup.points.size(); ++i) {
        const Vec3& p = soup.points[i];
        if (p[0] >= n[0] && p[0] <= n[3] && p[1] >= n[1] && p[1] <= n[4] && p[2] >= n[2] &&
            p[2] <= n[5])
          selected.push_back(i);
      }
      break;
    case Region_spec::Kind::sphere:
      for (std::size_t i = 0; i < soup.points.size(); ++i) {
        const Vec3& p = soup.points[i];
        if (std::hypot(p[0] - n[0], p[1] - n[1], p[2] - n[2]) <= n[3]) selected.push_back(i);
      }
      break;
    case Region_spec::Kind::ids: {
      std::ifstream in(spec.file);
      if (!in) throw Input_error(what + ": cannot read " + spec.file);
      std::string token;
      std::vector<bool> seen(soup.points.size(), false);
      while (in >> token) {
        const long id = parse_integer(token, what, 0, 1L << 40);
        if (std::size_t(id) >= soup.points.size())
          throw Input_error(what + ": vertex id " + token + " out of range (the model has " +
                            std::to_string(soup.points.size()) + " vertices)");
        if (!seen[std::size_t(id)]) selected.push_back(std::size_t(id));
        seen[std::size_t(id)] = true;
      }
      break;
    }
    case Region_spec::Kind::component: {
      const std::size_t k = std::size_t(n[0]);
      if (k >= number_of_components)
        throw Input_error(what + ": the model has " + std::to_string(number_of_components) +
                          " components (0-based)");
      for (std::size_t i = 0; i < soup.points.size(); ++i)
        if (component[i] == k) selected.push_back(i);
      break;
    }
  }
  if (selected.empty()) throw Input_error(what + ": selects no vertex");
  return selected;
}

Options parse_command_line(int argc, const char* const* argv) {
  Options o;
  o.arguments.assign(argv + 1, argv + argc);
  bool have_source = false;
  double region_weight = 1;
  auto value = [&](int& i, const std::string& flag) -> std::string {
    if (i + 1 >= argc) throw Input_error(flag + ": missing value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--version") {
      o.version = true;
      return o;
    }
    if (arg == "-h" || arg == "--help") {
      o.help = true;
      return o;
    } else if (arg == "-o" || arg == "--output") {
      o.output = value(i, arg);
    } else if (arg == "--scale") {
      if (o.have_scale) throw Input_error("--scale given twice (use --then for further steps)");
      for (int a = 0; a < 3; ++a) o.scale[a] = parse_number(value(i, arg), "--scale");
      o.have_scale = true;
    } else if (arg == "--then") {
      if (!o.have_scale) throw Input_error("--then: give --scale first");
      Vec3 step;
      for (int a = 0; a < 3; ++a) step[a] = parse_number(value(i, arg), arg);
      validate_scale(step);
      o.then.push_back(step);
    } else if (arg == "--translate" || arg == "--rotate" || arg == "--scale-region" ||
               arg == "--pin") {
      Region_operation op;
      op.region = parse_region_spec(value(i, arg), arg);
      op.step = o.then.size();
      if (arg == "--translate") {
        const auto d = parse_numbers(value(i, arg), 3, arg);
        op.target.translation = {d[0], d[1], d[2]};
      } else if (arg == "--rotate") {
        const auto r = parse_numbers(value(i, arg), 4, arg);
        if (!(std::hypot(r[0], r[1], r[2]) > 0))
          throw Input_error("--rotate: the axis AX,AY,AZ must not be zero");
        op.target.rotation = axis_rotation({r[0], r[1], r[2]}, r[3]);
      } else if (arg == "--scale-region") {
        op.target.scale = parse_number(value(i, arg), arg);
        if (!(op.target.scale > 0) || op.target.scale > 1000)
          throw Input_error("--scale-region: the factor must lie in (0, 1000]");
      }
      o.region_targets.push_back(op);
    } else if (arg == "--region-weight") {
      region_weight = parse_number(value(i, arg), arg);
      if (!(region_weight > 0) || region_weight > 1e6)
        throw Input_error("--region-weight: must lie in (0, 1e6]");
    } else if (arg == "--also") {
      o.also.push_back(value(i, arg));
    } else if (arg == "--important") {
      o.important.push_back(parse_region_spec(value(i, arg)));
    } else if (arg == "--importance") {
      const std::string source = value(i, arg);
      if (source == "auto")
        o.importance.source = Importance_source::automatic;
      else if (source == "user")
        o.importance.source = Importance_source::user;
      else if (source == "saliency")
        o.importance.source = Importance_source::saliency;
      else if (source == "vulnerability")
        o.importance.source = Importance_source::vulnerability;
      else
        throw Input_error("--importance: '" + source +
                          "' (expected auto, user, saliency or vulnerability)");
      have_source = true;
    } else if (arg == "--importance-weights") {
      const auto w = parse_numbers(value(i, arg), 2, arg);
      if (!(w[0] >= 0) || !(w[1] >= 0) || !(w[0] + w[1] > 0))
        throw Input_error("--importance-weights: WS,WV must be non-negative and not both 0");
      o.importance.saliency_weight = w[0];
      o.importance.vulnerability_weight = w[1];
    } else if (arg == "--transfer") {
      const std::string t = value(i, arg);
      if (t == "mean-value")
        o.resizing.transfer = Importance_transfer::mean_value;
      else if (t == "paper")
        o.resizing.transfer = Importance_transfer::paper;
      else if (t == "neighbourhood")
        o.resizing.transfer = Importance_transfer::neighbourhood;
      else
        throw Input_error("--transfer: '" + t + "' (expected mean-value, paper or neighbourhood)");
    } else if (arg == "--symmetry") {
      const std::string mode = value(i, arg);
      if (mode != "auto" && mode != "none")
        throw Input_error("--symmetry: '" + mode + "' (expected auto or none)");
      o.detect_symmetry = mode == "auto";
    } else if (arg == "--reflect") {
      const auto p = parse_numbers(value(i, arg), 4, arg);
      if (!(std::hypot(p[0], p[1], p[2]) > 0))
        throw Input_error("--reflect: the normal NX,NY,NZ must not be zero");
      o.reflections.push_back({p[0], p[1], p[2], p[3]});
    } else if (arg == "--rigid-pair") {
      const std::string a = value(i, arg), b = value(i, arg);
      o.rigid_pairs.push_back({parse_region_spec(a, arg), parse_region_spec(b, arg)});
    } else if (arg == "--symmetry-weight") {
      o.resizing.symmetry_weight = parse_number(value(i, arg), arg);
      if (!(o.resizing.symmetry_weight >= 0) || o.resizing.symmetry_weight > 1e6)
        throw Input_error("--symmetry-weight: must lie in [0, 1e6]");
    } else if (arg == "--analyze") {
      o.analyze = true;
    } else if (arg == "--contrast") {
      o.resizing.contrast = parse_number(value(i, arg), arg);
      if (!(o.resizing.contrast >= 1) || o.resizing.contrast > 1e6)
        throw Input_error("--contrast: must lie in [1, 1e6]");
    } else if (arg == "--tets") {
      o.resizing.protective_mesh.target_tets =
          std::size_t(parse_integer(value(i, arg), arg, 100, 5000000));
    } else if (arg == "--margin") {
      o.resizing.protective_mesh.margin = parse_number(value(i, arg), arg);
      if (!(o.resizing.protective_mesh.margin > 0) || o.resizing.protective_mesh.margin > 10)
        throw Input_error("--margin: must lie in (0, 10] (fraction of the bounding-box diagonal)");
    } else if (arg == "--steps") {
      o.resizing.solver.steps = int(parse_integer(value(i, arg), arg, 1, 1000));
    } else if (arg == "--iterations") {
      o.resizing.solver.iterations = int(parse_integer(value(i, arg), arg, 1, 1000));
    } else if (arg == "--rotations") {
      o.resizing.solver.rotations = true;
    } else if (arg == "--energy") {
      const std::string e = value(i, arg);
      if (e == "similarity")
        o.resizing.solver.energy = Energy::similarity;
      else if (e == "paper")
        o.resizing.solver.energy = Energy::paper;
      else
        throw Input_error("--energy: '" + e + "' (expected similarity or paper)");
    } else if (arg == "--linear-solver") {
      const std::string l = value(i, arg);
      if (l == "cholmod")
        o.resizing.solver.linear_solver = Linear_solver::cholmod;
      else if (l == "ldlt")
        o.resizing.solver.linear_solver = Linear_solver::simplicial_ldlt;
      else if (l == "pcg")
        o.resizing.solver.linear_solver = Linear_solver::pcg;
      else
        throw Input_error("--linear-solver: '" + l + "' (expected cholmod, ldlt or pcg)");
      validate_linear_solver(o.resizing.solver.linear_solver);
    } else if (arg == "--report") {
      o.report_dir = value(i, arg);
    } else if (arg == "--report-up") {
      const std::string axis = value(i, arg);
      if (axis != "x" && axis != "y" && axis != "z")
        throw Input_error("--report-up: expected x, y or z, got '" + axis + "'");
      o.report_up = axis[0] - 'x';
    } else if (arg == "--timings") {
      o.timings_file = value(i, arg);
      if (o.timings_file.empty()) throw Input_error("--timings: empty file name");
    } else if (arg == "--cache") {
      o.cache_dir = value(i, arg);
      if (o.cache_dir.empty()) throw Input_error("--cache: empty folder name");
    } else if (arg == "--threads") {
      o.threads = int(parse_integer(value(i, arg), arg, 1, 1024));
    } else if (arg == "--quiet" || arg == "-q") {
      o.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      throw Input_error("unknown option " + arg + " (see --help)");
    } else {
      o.inputs.push_back(arg);
    }
  }
  if (o.inputs.empty()) throw Input_error("missing INPUT (see --help)");
  for (Region_operation& op : o.region_targets) op.target.weight = region_weight;
  // the paper's free space: 1/4 to 1/3 of the mean surface importance
  o.resizing.exterior_importance = o.resizing.transfer == Importance_transfer::paper ? 0.3 : 0.0;
  if (!have_source)
    o.importance.source =
        o.important.empty() ? Importance_source::automatic : Importance_source::user;
  if (o.importance.source == Importance_source::user && o.important.empty())
    throw Input_error("--importance user: give at least one --important region");
  if (o.analyze) {
    if (o.report_dir.empty()) throw Input_error("--analyze: missing --report DIR");
    if (!o.output.empty()) throw Input_error("--analyze writes no model: drop -o");
    if (!o.cache_dir.empty()) throw Input_error("--analyze prepares no resizing: drop --cache");
    if (!o.then.empty() || !o.region_targets.empty() || !o.also.empty())
      throw Input_error("--analyze resizes nothing: drop --then, region targets and --also");
  } else {
    if (o.output.empty()) throw Input_error("missing -o OUTPUT");
    if (!o.have_scale) throw Input_error("missing --scale SX SY SZ");
  }
  if (o.have_scale) validate_scale(o.scale);
  return o;
}

const char* usage() {
  return R"(usage: car_resize INPUT -o OUTPUT --scale SX SY SZ [options]
       car_resize PART1 PART2 ... -o OUTDIR --scale SX SY SZ [options]
       car_resize INPUT --analyze --report DIR [--scale SX SY SZ] [options]

Content-aware resizing: INPUT (.off .obj .ply .stl, any polygon soup) is
resized by SX, SY, SZ along x, y, z; important regions keep their shape
while unimportant space absorbs the stretch. OUTPUT has the input's
vertices (same order, moved) and faces, in the format of its extension.
Several inputs are the parts of one scene, resized together in one
protective mesh; each is written under its own name in the existing folder
OUTDIR (so is each --also mesh, and -o is then a folder too).

resizing steps:
  --then SX SY SZ    resize the result again (repeatable, the paper's
                     repeated resizing): the deformed protective mesh and
                     the symmetries are carried over, the importance is
                     computed for the new stretch
  --also FILE        carry another mesh (an animation frame, a proxy)
                     through the same deformation, unresized for; it must
                     lie within the protective box (repeatable)

region targets (the paper's user constraints; soft, repeatable; SPEC as
for --important, selected on the input; each applies to the step it
follows, the first if it comes before any --then; a targeted region is
also important; in the resized frame, its centroid goes where naive
scaling puts it):
  --translate SPEC DX,DY,DZ   and moved by DX,DY,DZ (input units)
  --rotate SPEC AX,AY,AZ,DEG  turned by DEG degrees about the axis through
                              its centroid (rotation-aware iterations then)
  --scale-region SPEC F       scaled uniformly by F about its centroid
  --pin SPEC                  kept as it is, in shape and size
  --region-weight L  pull of each region, the paper's lambda1 (1)

options:
  --important SPEC   mark a region as important (repeatable); SPEC is
                       box:x0,y0,z0,x1,y1,z1   vertices inside the box
                       sphere:cx,cy,cz,r       vertices inside the ball
                       ids:FILE                0-based vertex ids, one per line
                       component:K             K-th connected component by
                                               decreasing vertex count (0-based)
  --importance S     what is important: auto (saliency and vulnerability to
                     the stretch; the default without --important), user
                     (the --important regions only; the default with them),
                     saliency, or vulnerability; regions add to any of them
  --importance-weights WS,WV
                     weights of saliency and vulnerability in auto (0.1,0.9)
  --symmetry M       auto (default): detect reflections and rigid motions
                     between parts (Mitra et al. 2006) and keep them while
                     resizing; none: only the relations given below
  --reflect NX,NY,NZ,D
                     keep the model symmetric about the plane n . x = d
                     (input coordinates; repeatable)
  --rigid-pair SPEC_A SPEC_B
                     keep two congruent regions (SPEC as for --important)
                     related by one rigid motion (repeatable)
  --symmetry-weight W  weight of the symmetry term, the paper's lambda3 (2)
  --analyze          compute the importance and write the report, no resizing
                     (vulnerability for --scale if given, else for any axis)
  --transfer T       how importance reaches the tetrahedra: mean-value
                     (default: inside closed parts by mean value
                     interpolation, plus every tetrahedron the surface
                     crosses), paper (mean value inside, 0.3 of the mean
                     surface importance outside, as the paper does; it
                     leaves the surface unprotected and free space stiff),
                     or neighbourhood (the crossed tetrahedra only)
  --contrast R       importance ratio of marked to unmarked regions (1000)
  --tets N           tetrahedra in the protective mesh (30000)
  --margin F         space around the model, fraction of its diagonal (0.1)
  --steps K          progressive steps from scale 1 to the target (1)
  --iterations N     local/global iterations per step (1; 3 protects about
                     20% better and costs about 20x more per target)
  --rotations        fit rotations in the local step (for parts that turn)
  --energy E         similarity (default) or paper (the paper's literal
                     energy, which reproduces naive scaling)
  --linear-solver L  how the linear systems are solved: cholmod (the
                     default where built with CHOLMOD), ldlt (Eigen's
                     SimplicialLDLT, the default otherwise) or pcg (conjugate
                     gradients with incomplete Cholesky, relative residual
                     1e-10, warm-started; bench/RESULTS.md compares them)
  --report DIR       write into DIR (made if missing):
                       report.json     sizes, timings, peak memory, quality
                                       against naive scaling, symmetries
                       importance.png  importance, saliency, vulnerability
                       importance.ply  the same as vertex properties and
                                       colours (MeshLab, ParaView)
                       symmetry.png    each symmetry kept, its two sides
                     and, when resizing:
                       resizing.png    input | naive scaling | result
                       distortion.png  per-face anisotropy of naive
                                       scaling and of the result
                       distortion.ply  the result with both as face
                                       properties, coloured by its own
                       protective_mesh.png  the tet mesh cut through the
                                       middle, at rest and deformed
  --report-up A      the axis x, y or z that points up in the report's
                     pictures (z; many scanned models have y up)
  --cache DIR        keep what does not depend on the target in DIR (made
                     if missing): the parsed model, its importance and
                     symmetries, the protective mesh, the model's place in
                     it and the systems' factorisations, in one file per
                     model and options (those not about the target or the
                     output); a later run with another --scale skips them. The vulnerability is then measured
                     for a stretch along any axis, as --analyze does without
                     --scale, so that one analysis serves every target
  --timings FILE     write the seconds of every stage, the peak memory and
                     the sizes to FILE as JSON (as report.json has them,
                     without the report's pictures)
  --threads N        worker threads (default: all cores)
  --quiet            no progress on stderr
  -h, --help         this text
  --version          the version of car_resize and of its libraries

exit status: 0 success, 2 bad usage or input, 1 no valid result (e.g. a
fold-over that survived every retry).

examples:
  car_resize data/barbell.off -o barbell_wide.off --scale 1.5 1 1 --report report
  car_resize data/barbell.off -o barbell_wide.off --scale 1.5 1 1 \
      --important sphere:-1,0,0.45,0.36 --important sphere:1,0,0.45,0.36
  car_resize car.off -o car_long.off --scale 1.4 1 1 --symmetry none \
      --reflect 0,1,0,0 --rigid-pair component:2 component:3
  car_resize car.off -o car_long.off --scale 1.4 1 1 \
      --rotate box:-0.9,0.452,0,-0.4,0.7,0.5 0,1,0,20
  car_resize car.off -o car_tall.off --scale 1 0.8 1 --then 1 1 1.3
  car_resize top.stl legs.stl vase.stl -o resized/ --scale 1.5 1 1
  car_resize bunny.off --analyze --report bunny_analysis
)";
}

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL
