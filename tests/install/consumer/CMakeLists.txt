# A project outside simauv that uses the installed package: find_package(simauv), link
# simauv::core and simauv::missions, read the installed Theseus and trim it at 2 m/s.
cmake_minimum_required(VERSION 3.22)
project(simauv_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(simauv 0.1 REQUIRED)
add_executable(simauv_consumer main.cc)
target_link_libraries(simauv_consumer PRIVATE simauv::missions simauv::core)
target_compile_definitions(simauv_consumer PRIVATE SIMAUV_INSTALLED_DATA_DIR="${simauv_DATA_DIR}")
