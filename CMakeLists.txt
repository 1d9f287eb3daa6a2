cmake_minimum_required(VERSION 3.25)
project(wetparticles VERSION 0.1.0 DESCRIPTION "Reference models of wet-particle interactions" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(WP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (at -O1 -g1)" OFF)

# Warnings on, for our own targets only (imported targets are SYSTEM).
add_library(wp_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives in std::string operator+ at -O3 (GCC bug 105651).
target_compile_options(wp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(WP_SANITIZE)
  # -O1 -g1 after the build type's flags: ASan's recommended level, with line tables for its reports;
  # it compiles in half the time of -O2 -g (CI builds everything twice).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Ceres REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)  # wetparticles, wp_tests, wp_bench side by side

add_subdirectory(reference)   # the models (library, installed)
add_subdirectory(validation)  # scenes and the report writer
add_subdirectory(cli)         # the wetparticles executable
if(WP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(cmake/Install.cmake)
