cmake_minimum_required(VERSION 3.22)
project(pam VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Release builds keep assertions out; results must not depend on -ffast-math,
# so it is never used (exact predicates and byte-identical reruns need IEEE).
# -Wno-restrict: GCC 12 false positives inside libstdc++ string code.
# -Wno-missing-field-initializers: designated initializers leave the rest
# of an options struct at its defaults on purpose.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter -Wno-restrict -Wno-missing-field-initializers)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)

add_subdirectory(lib)
add_subdirectory(tools)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
