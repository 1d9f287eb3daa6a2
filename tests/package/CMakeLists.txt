# A separate project that uses the installed library through find_package(wetparticles).
cmake_minimum_required(VERSION 3.25)
project(wetparticles_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(wetparticles REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE wetparticles::wetparticles)
