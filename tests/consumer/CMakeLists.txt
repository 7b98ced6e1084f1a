# A tiny project that uses the INSTALLED packoracle the way a C++ packer would (issue #9):
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B && B/consumer
cmake_minimum_required(VERSION 3.16)
project(packoracle_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The run script also asks for a version the package must refuse (0.1, 0.3).
set(PACKORACLE_WANTED 0.2 CACHE STRING "packoracle version to ask find_package for")
find_package(packoracle ${PACKORACLE_WANTED} REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE packoracle::packoracle)
