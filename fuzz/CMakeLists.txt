# libFuzzer targets for every parser we write; a standalone project built with clang by fuzz/run.sh.
cmake_minimum_required(VERSION 3.25)
project(wetparticles_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(nlohmann_json 3 REQUIRED)
set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
# The parsers and what they need of core/ (kept small: no solver is linked in).
set(PARSER_SOURCES ${ROOT}/validation/framework/csv.cpp ${ROOT}/reference/core/error.cpp
  ${ROOT}/reference/core/validate.cpp ${ROOT}/reference/core/atomic_file.cpp)
file(GLOB FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${FUZZ_TARGETS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${PARSER_SOURCES})
  target_include_directories(${name} PRIVATE ${ROOT}/reference ${ROOT}/validation)
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
