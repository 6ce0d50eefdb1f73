cmake_minimum_required(VERSION 3.20)
project(grip VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(GRIP_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(GRIP_BUILD_TESTS "Build the tests" ON)
option(GRIP_BUILD_BENCH "Build the benchmarks" ON)

if(GRIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Instruction set of the element kernels (grip_physics only): the batched hex8 loops are written
# for the compiler's vectoriser, which emits AVX2 / AVX-512 code only when -march allows it.
# Default: the build machine's own instruction set (-march=native) where the compiler accepts
# it, so that a build runs where it was built; GRIP_ARCH="" gives the target's baseline (a
# portable binary, e.g. SSE2 on x86-64), GRIP_ARCH=x86-64-v3 one that runs on any AVX2 machine.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native GRIP_HAVE_MARCH_NATIVE)
if(GRIP_HAVE_MARCH_NATIVE)
  set(grip_default_arch native)
else()
  set(grip_default_arch "")
endif()
set(GRIP_ARCH "${grip_default_arch}" CACHE STRING
    "-march of the element kernels (empty: the compiler's default target)")

find_package(MPI REQUIRED COMPONENTS C CXX)
# The Debian Tpetra config includes the configs of the other packages: needs trilinos-all-dev.
find_package(Trilinos REQUIRED COMPONENTS Teuchos Tpetra)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG QUIET)
# yaml-cpp reads the scene and study files. Debian 12 ships 0.7 (CMake target `yaml-cpp`);
# later versions name it yaml-cpp::yaml-cpp; without a CMake config, pkg-config finds it.
find_package(yaml-cpp CONFIG QUIET)
if(TARGET yaml-cpp::yaml-cpp)
  add_library(grip_yaml ALIAS yaml-cpp::yaml-cpp)
elseif(TARGET yaml-cpp)
  add_library(grip_yaml ALIAS yaml-cpp)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(YAML_CPP REQUIRED IMPORTED_TARGET yaml-cpp)
  add_library(grip_yaml ALIAS PkgConfig::YAML_CPP)
endif()

# Trilinos as one imported interface target, so that the rest of the build names it once.
add_library(grip_trilinos INTERFACE)
target_include_directories(grip_trilinos SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS}
                                                          ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(grip_trilinos INTERFACE ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES}
                                              MPI::MPI_CXX)

set(GRIP_WARNINGS -Wall -Wextra -Wno-unused-parameter)

add_subdirectory(src)       # grip_core: input, mesh, parallel maps, output
add_subdirectory(physics)   # grip_physics: elements, materials, constraints, loads
add_subdirectory(contact)   # grip_contact: rigid surfaces, friction, nodal areas
add_subdirectory(thermal)   # grip_thermal: surface heat equation (SUNDIALS)
add_subdirectory(src/app)   # grip_app + the grip executable

if(GRIP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GRIP_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
