// Detects the reflections and rigid motions of a model (Mitra et al. 2006)
// and prints them, in the model's coordinates: what car_resize keeps by
// default. With data/car.off: the planes x = 0 and y = 0, the translation
// between front and rear wheels, and the body's own partial symmetries.
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/symmetry_detection.h>

#include <cstdlib>
#include <iostream>

namespace CAR = CGAL::Content_aware_resizing_3;

int main(int argc, char* argv[]) {
  const std::string input = argc > 1 ? argv[1] : "data/car.off";
  try {
    const CAR::Polygon_soup model = CAR::read_model(input);
    const auto triangles = CAR::triangulate_polygons(model).triangles;
    const std::vector<CAR::Symmetry_relation> relations =
        CAR::detect_symmetries(model.points, triangles);
    std::cout << relations.size() << " relations, largest support first\n";
    for (const CAR::Symmetry_relation& r : relations) {
      if (r.type == CAR::Symmetry_type::reflection)
        std::cout << "reflection in the plane (" << r.normal[0] << ", " << r.normal[1] << ", "
                  << r.normal[2] << ") . x = " << r.offset;
      else
        std::cout << "rigid motion with translation (" << r.translation[0] << ", "
                  << r.translation[1] << ", " << r.translation[2] << ")";
      std::cout << ": " << r.support.size() << " vertices, pairs fit to RMS "
                << CAR::symmetry_residual(r, r.pairs) << "\n";
    }
    if (relations.empty()) {
      std::cerr << "Error: no symmetry found in " << input << std::endl;
      return EXIT_FAILURE;
    }
  } catch (const std::exception& e) {
    std::cerr << "Error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
