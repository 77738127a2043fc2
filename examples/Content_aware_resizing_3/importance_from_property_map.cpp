// Resizes a mesh 1.5x along x with the importance given as a vertex
// property map of the mesh: its components of 1280 triangles (the barbell's
// spheres in data/barbell.off) matter, nothing else.
#include <CGAL/Content_aware_resizing_3/resize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;

namespace CAR = CGAL::Content_aware_resizing_3;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char* argv[]) {
  const std::string input = argc > 1 ? argv[1] : "data/barbell.off";
  const std::string output = argc > 2 ? argv[2] : "barbell_wide.off";
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(input, mesh) || mesh.is_empty()) {
    std::cerr << "Error: cannot read " << input << std::endl;
    return EXIT_FAILURE;
  }

  // importance: the vertices of the spheres (components 1 and 2 by size)
  auto component = mesh.add_property_map<face_descriptor, std::size_t>("f:component", 0).first;
  PMP::connected_components(mesh, component);
  auto importance = mesh.add_property_map<vertex_descriptor, double>("v:importance", 0).first;
  std::vector<std::size_t> faces_per_component;
  for (face_descriptor f : mesh.faces()) {
    if (component[f] >= faces_per_component.size()) faces_per_component.resize(component[f] + 1);
    ++faces_per_component[component[f]];
  }
  for (face_descriptor f : mesh.faces())
    if (faces_per_component[component[f]] == 1280)  // the spheres have 1280 triangles each
      for (vertex_descriptor v : vertices_around_face(mesh.halfedge(f), mesh)) importance[v] = 1;

  try {
    const CAR::Resizing_result result =
        CAR::resize(mesh, {1.5, 1.0, 1.0}, CAR::parameters::importance_map(importance));
    std::cout << "resized; smallest det J of the protective mesh: " << result.mesh.min_det_J
              << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "Error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  if (!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "Error: cannot write " << output << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
