# Scenes (one file per thesis figure or table, each registering itself) and the report writer.
# OBJECT library: every scene's static registrar is linked into whatever uses it.
file(GLOB_RECURSE WP_VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wp_validation OBJECT ${WP_VALIDATION_SOURCES})
target_include_directories(wp_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wp_validation PUBLIC wetparticles fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE wp_warnings GSL::gsl Ceres::ceres)
# The system Python with Debian's matplotlib (not whatever python3 is first on PATH).
set(WP_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with matplotlib, for the figures")
target_compile_definitions(wp_validation PUBLIC
  WP_PYTHON="${WP_PYTHON}"
  WP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  WP_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/framework/plot.py")
