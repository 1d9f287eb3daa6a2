# One GoogleTest binary over reference/ and validation/; every .cpp below is a test file.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE WP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER WP_TEST_SOURCES EXCLUDE REGEX "/tests/package/")  # a separate consumer project
add_executable(wp_tests ${WP_TEST_SOURCES})
target_include_directories(wp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wp_tests PRIVATE wp_validation wetparticles GTest::gtest_main GSL::gsl Ceres::ceres wp_warnings)
target_compile_definitions(wp_tests PRIVATE WP_CLI="$<TARGET_FILE:wetparticles_cli>"
  WP_DATA_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}/data")
add_dependencies(wp_tests wetparticles_cli)
gtest_discover_tests(wp_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
