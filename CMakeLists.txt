# Seaway: forward-speed time-domain 3D seakeeping (PANSHIP method) served over gRPC.
#
# Dependency rules (keep true; see docs/design.md):
#
# | target          | may use                                   | must not use                     |
# |-----------------|-------------------------------------------|----------------------------------|
# | seaway::core    | Eigen, Abseil status, OpenMP/threads      | gRPC, protobuf, SQLite, others   |
# | seaway::proto   | protobuf, gRPC                            | anything of ours                 |
# | seaway::storage | SQLite (C API), Abseil, OpenSSL (SHA-256) | core, gRPC                       |
# | seaway::server  | core, proto, storage, gRPC                | client                           |
# | seaway::client  | proto, gRPC (also seaway-load)            | core, storage, server            |
# | tools/ (CLIs)   | core                                      | proto, storage, server, client   |
# | bench/          | core, Google Benchmark                    | proto, storage, server, client   |
cmake_minimum_required(VERSION 3.25)
project(seaway VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEAWAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The Green-function and influence-table loops are vectorised for the CPU that builds them (CI
# builds and runs on the same machine). Turn off to build a portable x86-64 binary.
option(SEAWAY_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
option(SEAWAY_BUILD_TESTS "Build the test suite" ON)
# libFuzzer programs in fuzz/ (clang only; scripts/fuzz.sh configures a separate build with it).
option(SEAWAY_FUZZ "Build the libFuzzer targets (clang), our code instrumented for them" OFF)
# Benchmarks (bench/): on by default when Google Benchmark is installed (libbenchmark-dev).
find_package(benchmark 1.7 CONFIG QUIET)
option(SEAWAY_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ${benchmark_FOUND})

add_compile_options(-Wall -Wextra -Wpedantic)
if(SEAWAY_NATIVE)
  add_compile_options(-march=native)
  # GCC 12 reports false -Wmaybe-uninitialized warnings inside Eigen's AVX-512 kernels
  # (GCC bug 105593); they bury real warnings, so that one check is off in native builds.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(SEAWAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEAWAY_FUZZ needs clang (CXX=clang++; scripts/fuzz.sh does this)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SEAWAY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(absl REQUIRED CONFIG)
find_package(Protobuf REQUIRED)          # Debian 12 ships FindProtobuf, no config file
find_package(gRPC REQUIRED CONFIG)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_subdirectory(core)
add_subdirectory(proto)
add_subdirectory(storage)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(tools)
add_subdirectory(fuzz)

if(SEAWAY_BUILD_BENCHMARKS)
  if(NOT benchmark_FOUND)
    message(FATAL_ERROR "SEAWAY_BUILD_BENCHMARKS is ON but Google Benchmark was not found "
                        "(install libbenchmark-dev, or configure with -DSEAWAY_BUILD_BENCHMARKS=OFF)")
  endif()
  add_subdirectory(bench)
endif()

if(SEAWAY_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
