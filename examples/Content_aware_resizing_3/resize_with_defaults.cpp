// Resizes a mesh to 1.5 x 1 x 1.2 with every default: the importance from
// the geometry (saliency and vulnerability to this stretch), the symmetries
// detected, a 30000-tetrahedron protective mesh. One call.
#include <CGAL/Content_aware_resizing_3/resize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace CAR = CGAL::Content_aware_resizing_3;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char* argv[]) {
  const std::string input = argc > 1 ? argv[1] : "data/barbell.off";
  const std::string output = argc > 2 ? argv[2] : "barbell_resized.off";
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(input, mesh) || mesh.is_empty()) {
    std::cerr << "Error: cannot read " << input << std::endl;
    return EXIT_FAILURE;
  }
  const CGAL::Bbox_3 before = PMP::bbox(mesh);
  try {
    const CAR::Resizing_result result = CAR::resize(mesh, {1.5, 1.0, 1.2});
    std::cout << "resized; smallest det J of the protective mesh: " << result.mesh.min_det_J
              << "\n";
  } catch (const std::exception& e) {
    std::cerr << "Error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  // the model fills the target box: its extent scaled by 1.5, 1, 1.2
  const CGAL::Bbox_3 after = PMP::bbox(mesh);
  const double scale[3] = {1.5, 1.0, 1.2};
  for (int a = 0; a < 3; ++a) {
    const double asked = scale[a] * (before.max(a) - before.min(a));
    std::cout << "xyz"[a] << " extent " << after.max(a) - after.min(a) << " (asked " << asked
              << ")\n";
    if (std::abs(after.max(a) - after.min(a) - asked) > 0.01 * asked) {
      std::cerr << "Error: the model does not fill the target box" << std::endl;
      return EXIT_FAILURE;
    }
  }
  if (!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "Error: cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
