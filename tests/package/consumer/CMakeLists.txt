# A tiny project outside rotproof that uses its installed CMake package (the README's example).
cmake_minimum_required(VERSION 3.20)
project(rotproof_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rotproof 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rotproof::core)
