find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(car_tests
  test_geometry.cpp
  test_scene_generator.cpp
  test_mean_value_coordinates_3.cpp
  test_protective_mesh.cpp
  test_resizing.cpp
  test_mesh_saliency.cpp
  test_stretch_vulnerability.cpp
  test_model_importance.cpp
  test_mean_value_interpolation.cpp
  test_render.cpp
  test_symmetry.cpp
  test_symmetry_detection.cpp
  test_triangle_aabb_traits.cpp
  test_user_control.cpp
  test_fuzz_regressions.cpp
  test_progress.cpp
  test_fold_repair.cpp
  test_deformation_energy.cpp)
target_link_libraries(car_tests PRIVATE content_aware_resizing_3 car_tools GTest::gtest_main)
target_compile_definitions(car_tests PRIVATE
  CAR3_CGAL_DATA_ARCHIVE="${CAR3_CGAL_DATA_ARCHIVE}"
  CAR3_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
if(CAR3_HAS_CHOLMOD)
  target_compile_definitions(car_tests PRIVATE CAR3_HAS_CHOLMOD)
endif()
# The tests' CTest timeouts are scaled for slow builds: scripts/sanitize.sh
# sets 10 (its cli_contract took 34 min on a loaded machine, 6 CPU-minutes).
set(CAR3_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on the tests' CTest timeouts")
math(EXPR car3_test_timeout "600 * ${CAR3_TEST_TIMEOUT_SCALE}")
math(EXPR car3_cli_timeout "900 * ${CAR3_TEST_TIMEOUT_SCALE}")
# a threaded OpenBLAS at one thread, as car_resize sets it: the solvers run
# their three axes at once (Solver_options::concurrent_axes)
gtest_discover_tests(car_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT ${car3_test_timeout} ENVIRONMENT OPENBLAS_NUM_THREADS=1)

# The command-line contract, exercised through the real executables.
add_test(NAME cli_contract
  COMMAND ${CMAKE_COMMAND} -E env
    CAR_RESIZE=$<TARGET_FILE:car_resize> CAR_SCENE=$<TARGET_FILE:car_scene>
    CGAL_DATA_ARCHIVE=${CAR3_CGAL_DATA_ARCHIVE}
    bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.sh ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(cli_contract PROPERTIES TIMEOUT ${car3_cli_timeout})

# the documentation builds without a warning (doc/Doxyfile.in fails on any)
if(DOXYGEN_FOUND)
  add_test(NAME doc_builds_without_warnings
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target doc)
endif()

# cmake --install, then an outside project built against the installed tree
# (not in the sanitizer and fuzzer builds: their flags are not exported)
if(NOT CAR3_SANITIZE AND NOT CAR3_BUILD_FUZZERS)
add_test(NAME install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${CMAKE_BINARY_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/install_consumer ${PROJECT_SOURCE_DIR}/data/barbell.off)
set_tests_properties(install_consumer PROPERTIES TIMEOUT ${car3_test_timeout})
endif()

# No fold-over on random scenes: the first 20 seeds (200 in the long run,
# bench/CMakeLists.txt).
add_test(NAME random_folds
  COMMAND bench_random_folds 20 1 ${CMAKE_CURRENT_BINARY_DIR}/random_folds)
set_tests_properties(random_folds PROPERTIES TIMEOUT ${car3_test_timeout})
