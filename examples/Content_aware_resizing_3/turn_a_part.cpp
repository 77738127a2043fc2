// Interactive user control on a prepared resizer: the car's rear left wheel
// turned on request while the car is stretched, then turned further and
// moved, each a re-solve of the same factorisation (the paper's Fig. 12).
// Prints where the wheel landed and what each change cost.
#include <CGAL/Content_aware_resizing_3/model_io.h>
#include <CGAL/Content_aware_resizing_3/model_resizer.h>
#include <CGAL/Content_aware_resizing_3/quality.h>

#include <cstdlib>
#include <iostream>

namespace CAR = CGAL::Content_aware_resizing_3;

int main(int argc, char* argv[]) {
  const std::string input = argc > 1 ? argv[1] : "data/car.off";
  try {
    const CAR::Polygon_soup model = CAR::read_model(input);
    const auto triangles = CAR::triangulate_polygons(model).triangles;
    // the rear left wheel of car_scene's car: below the body, behind the
    // middle, left of the body's side (y > 0.45)
    CAR::Region_target wheel;
    std::vector<double> importance(model.points.size(), 0.0);
    for (std::size_t v = 0; v < model.points.size(); ++v) {
      const CAR::Vec3& p = model.points[v];
      if (p[1] > 0.452 || p[1] < -0.452) importance[v] = 1;  // every wheel matters
      if (p[0] < 0 && p[1] > 0.452) wheel.points.push_back(v);
    }
    if (wheel.points.empty()) {
      std::cerr << "Error: " << input << " has no rear left wheel (use data/car.off)" << std::endl;
      return EXIT_FAILURE;
    }
    CAR::Model_resizer resizer(model.points, triangles, importance);
    const CAR::Vec3 longer{1.4, 1, 1};
    const char* cost[] = {"re-solve", "refactor", "rebuild"};
    for (const double degrees : {10.0, 20.0}) {
      wheel.rotation = CAR::axis_rotation({0, 1, 0}, degrees);  // about the axle
      const CAR::Update_cost c = resizer.set_region_targets({wheel});
      const CAR::Resizing_result r = resizer.resize(longer);
      const auto e = CAR::region_target_error(model.points, r.points, wheel, longer);
      std::cout << "wheel turned " << degrees << " degrees (" << cost[int(c)] << "): off by "
                << e.angle_deg << " degrees, centroid off by " << e.centroid
                << " of the diagonal, shape error " << e.shape << "\n";
      if (e.angle_deg > 1 || e.centroid > 0.01) {
        std::cerr << "Error: the wheel did not land where asked" << std::endl;
        return EXIT_FAILURE;
      }
    }
    wheel.translation = {0.05, 0, 0};  // and moved back a little
    std::cout << "wheel moved too (" << cost[int(resizer.set_region_targets({wheel}))]
              << "): centroid off by "
              << CAR::region_target_error(model.points, resizer.resize(longer).points, wheel,
                                          longer)
                     .centroid
              << " of the diagonal\n";
  } catch (const std::exception& e) {
    std::cerr << "Error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
