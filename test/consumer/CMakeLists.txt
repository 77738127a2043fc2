# An outside project using the installed package, as its README says to
# (test/install_consumer.sh builds it against a fresh install prefix).
cmake_minimum_required(VERSION 3.16)
project(car3_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Content_aware_resizing_3 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE Content_aware_resizing_3::content_aware_resizing_3)
