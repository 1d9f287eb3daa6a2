# The models as one library. Each chapter is a folder; every .cpp below is compiled in.
file(GLOB_RECURSE WP_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wetparticles STATIC ${WP_REFERENCE_SOURCES})
add_library(wetparticles::wetparticles ALIAS wetparticles)
set_target_properties(wetparticles PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(wetparticles PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/wetparticles>)
target_link_libraries(wetparticles
  PUBLIC Eigen3::Eigen Boost::boost
  PRIVATE GSL::gsl Ceres::ceres $<BUILD_INTERFACE:wp_warnings>)
