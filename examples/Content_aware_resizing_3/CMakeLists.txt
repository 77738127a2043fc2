# The package's examples, CGAL style: each a program of its own and a test.
function(car3_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE content_aware_resizing_3)
  add_test(NAME example_${name} COMMAND ${name} ${ARGN})
endfunction()

set(data ${PROJECT_SOURCE_DIR}/data)
car3_example(resize_with_defaults ${data}/barbell.off ${CMAKE_CURRENT_BINARY_DIR}/barbell_resized.off)
car3_example(importance_from_property_map ${data}/barbell.off
             ${CMAKE_CURRENT_BINARY_DIR}/barbell_wide.off)
car3_example(detect_symmetries ${data}/car.off)
car3_example(interactive_resizer ${data}/car.off)
car3_example(turn_a_part ${data}/car.off)
