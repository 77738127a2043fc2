// Interactive resizing: a `Resizer` prepares a mesh once (importance,
// symmetries, protective mesh, embedding, factorisation); each new target,
// as from a slider, is then a re-solve of milliseconds. Drags the width of
// data/car.off from 1 to 2 and prints what each target cost.
#include <CGAL/Content_aware_resizing_3/resize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace CAR = CGAL::Content_aware_resizing_3;
namespace PMP = CGAL::Polygon_mesh_processing;
using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

int main(int argc, char* argv[]) {
  const std::string input = argc > 1 ? argv[1] : "data/car.off";
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(input, mesh) || mesh.is_empty()) {
    std::cerr << "Error: cannot read " << input << std::endl;
    return EXIT_FAILURE;
  }
  const double length = PMP::bbox(mesh).xmax() - PMP::bbox(mesh).xmin();
  // a threaded OpenBLAS at one thread: the solvers factorise the three axes at once
  CAR::use_one_blas_thread();
  try {
    auto start = Clock::now();
    // without a scale, the vulnerability is measured for a stretch along any
    // axis, so that one resizer serves every target
    const CAR::Resizer<Mesh> resizer(mesh);
    std::cout << "prepared in " << milliseconds_since(start) << " ms\n";
    Mesh resized = mesh;  // the copy the slider moves; `mesh` stays the input
    for (const double sx : {1.0, 1.25, 1.5, 1.75, 2.0}) {
      start = Clock::now();
      resizer.resize(resized, {sx, 1, 1});
      const double ms = milliseconds_since(start);
      const double reached = PMP::bbox(resized).xmax() - PMP::bbox(resized).xmin();
      std::cout << "x " << sx << ": " << ms << " ms, length " << reached / length << "x\n";
      if (std::abs(reached / length - sx) > 0.01 * sx) {
        std::cerr << "Error: the model does not fill the target box" << std::endl;
        return EXIT_FAILURE;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "Error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
