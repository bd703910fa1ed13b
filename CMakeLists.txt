cmake_minimum_required(VERSION 3.25)
project(tessera VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TESSERA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TESSERA_BUILD_BENCH "Build the benchmark helpers in bench/" ON)
option(TESSERA_CONTRACTS "Check TESSERA_ASSERT contracts (device/contracts.hpp) in any build type" OFF)
if(TESSERA_CONTRACTS)
  add_compile_definitions(TESSERA_CONTRACTS)
endif()

include(cmake/dependencies.cmake)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# One library per pipeline stage; each links only to the stages on its left.
add_subdirectory(device)
add_subdirectory(mesher)
add_subdirectory(discretization)
add_subdirectory(physics)
add_subdirectory(solver)
add_subdirectory(io)
add_subdirectory(app)

if(TESSERA_FUZZ)
  add_subdirectory(fuzz)
endif()

if(TESSERA_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(TESSERA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(validation)
endif()
