# A project outside rotproof testing real libraries (Eigen, glm) with rotproof's GoogleMock
# matchers, built against the installed package (tests/package/check_matchers.sh).
cmake_minimum_required(VERSION 3.20)
project(rotproof_matchers_gmock LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rotproof 0.1 REQUIRED)
find_package(GTest REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)

add_executable(gmock_matchers eigen_test.cpp glm_test.cpp readme_test.cpp values_test.cpp wrong_adapters_test.cpp)
target_include_directories(gmock_matchers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../library_adapters)
target_link_libraries(gmock_matchers PRIVATE rotproof::testing GTest::gmock_main Eigen3::Eigen glm::glm)
# A user's strict warnings, and rotproof's headers held to them: imported targets' headers are not
# system headers here (which would silence them), except Eigen's, which are not rotproof's to fix.
target_compile_options(gmock_matchers PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wold-style-cast -Wconversion
                                                -Wdouble-promotion -Werror)
set_target_properties(gmock_matchers PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)
get_target_property(eigen_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(gmock_matchers SYSTEM PRIVATE ${eigen_dirs})
# One translation unit, as a user's test program might be built: gtest, Eigen and glm are parsed
# once instead of once per file (about half the build time).
set_target_properties(gmock_matchers PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
