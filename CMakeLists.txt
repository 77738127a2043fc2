cmake_minimum_required(VERSION 3.16)
project(Content_aware_resizing_3 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer for every target (library,
# tools, tests, examples, benches); any UB report aborts. scripts/sanitize.sh
# builds and runs the suite this way in build-sanitize/.
option(CAR3_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(CAR3_SANITIZE)
  set(CAR3_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
  add_compile_options(${CAR3_SANITIZE_FLAGS})
  add_link_options(${CAR3_SANITIZE_FLAGS})
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)

# Fuzzing (scripts/fuzz.sh): everything instrumented for libFuzzer with
# AddressSanitizer and UndefinedBehaviorSanitizer, which needs clang.
option(CAR3_BUILD_FUZZERS "Build the libFuzzer harnesses of test/fuzz (clang only)" OFF)
if(CAR3_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CAR3_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # undefined behaviour aborts, so that the fuzzer reports it as a crash
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# CHOLMOD (SuiteSparse) is optional: Eigen's SimplicialLDLT is the fallback.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)

# --- the compiled library: every heavy template (Mesh_3, the sparse solvers)
# lives in one of these translation units, instantiated for double / Epick.
add_library(content_aware_resizing_3
  src/geometry.cpp
  src/surface_geometry.cpp
  src/mesh_saliency.cpp
  src/stretch_vulnerability.cpp
  src/model_importance.cpp
  src/mean_value_interpolation.cpp
  src/scene_generator.cpp
  src/mean_value_coordinates_3.cpp
  src/protective_mesh.cpp
  src/embedding.cpp
  src/importance_transfer.cpp
  src/deformation_energy.cpp
  src/resizing_solver.cpp
  src/fold_repair.cpp
  src/sparse_spd_solver.cpp
  src/quality.cpp
  src/symmetry.cpp
  src/symmetry_detection.cpp
  src/model_resizer.cpp
  src/model_io.cpp
  src/surface_mesh_instantiation.cpp)
add_library(Content_aware_resizing_3::content_aware_resizing_3 ALIAS content_aware_resizing_3)
# version.h, generated from project()'s version into the build tree's include/
set(CAR3_GENERATED_INCLUDE_DIR "${CMAKE_CURRENT_BINARY_DIR}/include")
configure_file(cmake/version.h.in
               "${CAR3_GENERATED_INCLUDE_DIR}/CGAL/Content_aware_resizing_3/version.h" @ONLY)
include(GNUInstallDirs)
target_include_directories(content_aware_resizing_3 PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CAR3_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(content_aware_resizing_3 PUBLIC CGAL::CGAL Eigen3::Eigen TBB::tbb Threads::Threads)
# dlsym: OpenBLAS's thread controls, looked up when the program runs
target_link_libraries(content_aware_resizing_3 PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(content_aware_resizing_3 PUBLIC CGAL_EIGEN3_ENABLED)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  target_include_directories(content_aware_resizing_3 PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(content_aware_resizing_3 PRIVATE ${CHOLMOD_LIBRARY})
  target_compile_definitions(content_aware_resizing_3 PRIVATE CAR3_HAS_CHOLMOD)
  set(CAR3_HAS_CHOLMOD ON)  # for the tests of the default
  message(STATUS "Content_aware_resizing_3: CHOLMOD found, the default linear solver")
else()
  message(STATUS "Content_aware_resizing_3: CHOLMOD not found, Eigen SimplicialLDLT is the default")
endif()

# what the command-line tools share: options, reports, pictures (libpng)
add_library(car_tools STATIC src/tools/cache.cpp src/tools/cli_options.cpp src/tools/report.cpp src/tools/render.cpp
                             src/tools/report_pictures.cpp src/tools/progress.cpp src/tools/huge_pages.cpp)
target_include_directories(car_tools PUBLIC src/tools)
target_link_libraries(car_tools PUBLIC content_aware_resizing_3 PNG::PNG)
add_executable(car_resize src/tools/car_resize.cpp)
target_link_libraries(car_resize PRIVATE car_tools)
add_executable(car_scene src/tools/car_scene.cpp)
target_link_libraries(car_scene PRIVATE content_aware_resizing_3)

# --- cmake --install: the headers, the library, the tools, the licence and a
# package configuration, so that another project does
#   find_package(Content_aware_resizing_3 REQUIRED)
#   target_link_libraries(app PRIVATE Content_aware_resizing_3::content_aware_resizing_3)
# (test/install_consumer.sh builds such a project against an installed tree)
include(CMakePackageConfigHelpers)
set(CAR3_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Content_aware_resizing_3")
install(TARGETS content_aware_resizing_3 EXPORT Content_aware_resizing_3Targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS car_resize car_scene RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ "${CAR3_GENERATED_INCLUDE_DIR}/"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT Content_aware_resizing_3Targets NAMESPACE Content_aware_resizing_3::
        DESTINATION ${CAR3_CMAKE_DIR})
configure_package_config_file(cmake/Content_aware_resizing_3Config.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/Content_aware_resizing_3Config.cmake"
  INSTALL_DESTINATION ${CAR3_CMAKE_DIR})
# before 1.0 a minor version may change the interface
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/Content_aware_resizing_3ConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/Content_aware_resizing_3Config.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/Content_aware_resizing_3ConfigVersion.cmake"
        DESTINATION ${CAR3_CMAKE_DIR})
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# --- the `doc` target: Doxygen of the public headers, the README and the
# user guide into build/doc/html; any warning (an undocumented public
# declaration, a broken reference) fails it
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(CAR3_DOC_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/doc")
  configure_file(doc/Doxyfile.in "${CAR3_DOC_OUTPUT}/Doxyfile" @ONLY)
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} "${CAR3_DOC_OUTPUT}/Doxyfile"
                    WORKING_DIRECTORY "${CAR3_DOC_OUTPUT}" COMMENT "Doxygen: doc/html" VERBATIM)
endif()

# Debian's CGAL sample models, for tests and benchmarks on real data.
set(CAR3_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL sample data archive (Debian package libcgal-demo)")
set(CAR3_REAL_DATA_DIR "${CMAKE_BINARY_DIR}/cgal_data")

option(CAR3_BUILD_TESTS "Build the tests and examples" ON)
if(CAR3_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
  add_subdirectory(examples/Content_aware_resizing_3)
endif()
add_subdirectory(bench)
if(CAR3_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()
