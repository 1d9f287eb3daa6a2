# The thin executable: one file per subcommand, each registering itself.
file(GLOB WP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(wetparticles_cli ${WP_CLI_SOURCES})
set_target_properties(wetparticles_cli PROPERTIES OUTPUT_NAME wetparticles)
target_include_directories(wetparticles_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wetparticles_cli PRIVATE wp_validation wetparticles CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json wp_warnings)
install(TARGETS wetparticles_cli RUNTIME DESTINATION bin)
