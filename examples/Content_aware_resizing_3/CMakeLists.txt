add_executable(resize_surface_mesh resize_surface_mesh.cpp)
target_link_libraries(resize_surface_mesh PRIVATE content_aware_resizing_3)
add_test(NAME example_resize_surface_mesh
  COMMAND resize_surface_mesh ${PROJECT_SOURCE_DIR}/data/barbell.off ${CMAKE_CURRENT_BINARY_DIR}/barbell_wide.off)
add_executable(detect_symmetries detect_symmetries.cpp)
target_link_libraries(detect_symmetries PRIVATE content_aware_resizing_3)
add_test(NAME example_detect_symmetries
  COMMAND detect_symmetries ${PROJECT_SOURCE_DIR}/data/car.off)
add_executable(turn_a_part turn_a_part.cpp)
target_link_libraries(turn_a_part PRIVATE content_aware_resizing_3)
add_test(NAME example_turn_a_part
  COMMAND turn_a_part ${PROJECT_SOURCE_DIR}/data/car.off)
