cmake_minimum_required(VERSION 3.18)
project(gridnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GRIDNAV_BUILD_TESTS "Build the C++ test binary (needs doctest and OctoMap)" OFF)
option(GRIDNAV_BUILD_BENCHMARKS "Build gridnav_bench and gridnav_plan_bench (needs OctoMap)" OFF)
option(GRIDNAV_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (make sanitize)" OFF)

# make sanitize: every target of this project (core, extension, tests) is instrumented. Undefined
# behaviour aborts instead of printing and going on, so that a UB report fails the tests;
# -fno-omit-frame-pointer keeps the reports' stack traces whole.
if(GRIDNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Everything comes from Debian packages: no download at configure time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Debian's OMPL (1.5.2 on Debian 12, 1.6.0 on 13) sets only variables; later upstream releases
# export a target, and their config file also looks for Boost components that libompl-dev may not
# install. The package name is lower case: find_package(OMPL) fails on Debian 12. gridnav calls only
# libompl (its nearest-neighbour structures), so where no target is usable it finds the header and
# the library itself.
find_package(ompl QUIET)
if(TARGET ompl::ompl)
  set(GRIDNAV_OMPL_TARGET ompl::ompl)
else()
  find_path(GRIDNAV_OMPL_INCLUDE_DIR ompl/datastructures/NearestNeighborsGNAT.h
            HINTS ${OMPL_INCLUDE_DIRS} PATH_SUFFIXES ompl-1.7 ompl-1.6 ompl-1.5 REQUIRED)
  # OMPL_LIBRARIES would also name Boost's and ODE's development links, which libompl-dev does not
  # install; libompl's own dependencies are resolved by the dynamic linker.
  find_library(GRIDNAV_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
  add_library(gridnav_ompl INTERFACE)
  target_include_directories(gridnav_ompl SYSTEM INTERFACE ${GRIDNAV_OMPL_INCLUDE_DIR})
  target_link_libraries(gridnav_ompl INTERFACE ${GRIDNAV_OMPL_LIBRARY})
  set(GRIDNAV_OMPL_TARGET gridnav_ompl)
endif()
message(STATUS "gridnav: OMPL ${OMPL_VERSION} via ${GRIDNAV_OMPL_TARGET}")

# The core library. Sources are globbed so that each concept can live in its own file.
file(GLOB GRIDNAV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/*.cpp)
add_library(gridnav_core STATIC ${GRIDNAV_CORE_SOURCES})
target_include_directories(gridnav_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include)
target_link_libraries(gridnav_core PUBLIC Eigen3::Eigen PRIVATE ${GRIDNAV_OMPL_TARGET})
target_compile_options(gridnav_core PRIVATE -Wall -Wextra)

# The Python extension, only when scikit-build-core drives the build.
if(SKBUILD)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB GRIDNAV_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/*.cpp)
  pybind11_add_module(_core ${GRIDNAV_BINDING_SOURCES})
  target_link_libraries(_core PRIVATE gridnav_core)
  # _core.library_versions() (gridnav --version): OMPL's version from its own header, so the extension
  # sees OMPL's include directory (libompl is linked through the core already); OctoMap's from its CMake
  # package, when the build machine has one (it has no version header, and the core does not link it).
  target_link_libraries(_core PRIVATE ${GRIDNAV_OMPL_TARGET})
  find_package(octomap QUIET)
  if(octomap_FOUND)
    target_compile_definitions(_core PRIVATE GRIDNAV_OCTOMAP_VERSION="${octomap_VERSION}")
  endif()
  install(TARGETS _core DESTINATION gridnav)
  # What `gridnav report` reads by default, shipped so that the installed command runs from any folder:
  # the benchmark's record it quotes (as make bench last wrote it) and the Intel log of its
  # data-structure section, with that log's GPL-3.0 licence and credit beside it.
  install(FILES docs/performance.json data/carmen/intel-corrected.log.gz data/carmen/LICENSE_ple_repo_GPL-3.0.txt
                data/carmen/README.md
          DESTINATION gridnav/report/data)
endif()

# OctoMap is the reference the tests cross-validate against and the peer the mapping benchmarks run
# beside. Debian 12's 1.9 exports the targets octomap and octomath; a namespaced target or only the
# variables are handled too.
if(GRIDNAV_BUILD_TESTS OR GRIDNAV_BUILD_BENCHMARKS)
  find_package(octomap REQUIRED)
  if(TARGET octomap::octomap)
    set(GRIDNAV_OCTOMAP_TARGETS octomap::octomap octomap::octomath)
  elseif(TARGET octomap)
    set(GRIDNAV_OCTOMAP_TARGETS octomap octomath)
  else()
    add_library(gridnav_octomap INTERFACE)
    target_include_directories(gridnav_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
    target_link_libraries(gridnav_octomap INTERFACE ${OCTOMAP_LIBRARIES})
    set(GRIDNAV_OCTOMAP_TARGETS gridnav_octomap)
  endif()
endif()

# The OMPL adapter: OMPL's geometric planners on gridnav's exact validity and motion checks, for the
# tests (OMPL solves what gridnav solves) and the planning benchmark (OMPL's planners as peers). Its
# headers may name OMPL types; the core's never do.
if(GRIDNAV_BUILD_TESTS OR GRIDNAV_BUILD_BENCHMARKS)
  file(GLOB GRIDNAV_OMPL_ADAPTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/ompl_adapter/src/*.cpp)
  add_library(gridnav_ompl_adapter STATIC ${GRIDNAV_OMPL_ADAPTER_SOURCES})
  target_include_directories(gridnav_ompl_adapter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp/ompl_adapter/include)
  target_link_libraries(gridnav_ompl_adapter PUBLIC gridnav_core ${GRIDNAV_OMPL_TARGET})
  target_compile_options(gridnav_ompl_adapter PRIVATE -Wall -Wextra)
endif()

if(GRIDNAV_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  file(GLOB GRIDNAV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/cpp/*.cpp)
  add_executable(gridnav_tests ${GRIDNAV_TEST_SOURCES})
  target_link_libraries(gridnav_tests PRIVATE gridnav_core gridnav_ompl_adapter doctest::doctest
                        ${GRIDNAV_OCTOMAP_TARGETS} ${GRIDNAV_OMPL_TARGET})
  add_test(NAME gridnav_tests COMMAND gridnav_tests)
  # A log of OMPL's own ompl::tools::Benchmark on a trivial problem: the reference that
  # tests/test_ompl_benchmark_log.py compares the structure of gridnav's OMPL benchmark logs with.
  add_executable(gridnav_ompl_reference_log tests/ompl_reference/write_ompl_benchmark_log.cpp)
  target_link_libraries(gridnav_ompl_reference_log PRIVATE Eigen3::Eigen ${GRIDNAV_OMPL_TARGET})
  target_compile_options(gridnav_ompl_reference_log PRIVATE -Wall -Wextra)
  add_test(NAME ompl_reference_log
           COMMAND gridnav_ompl_reference_log ${CMAKE_CURRENT_BINARY_DIR}/ompl_reference_benchmark.log)
endif()

# The benchmark executables driven by `make bench` (benchmarks/run_all.py); not part of the tests.
# gridnav_bench: mapping beside OctoMap. gridnav_plan_bench: gridnav's RRT and RRT* beside OMPL's
# geometric planners on gridnav's exact checks, nearest-neighbour structures, planner scaling; OMPL's
# planners live in libompl like its nearest-neighbour structures, and their Boost headers come with
# libompl-dev, so the same OMPL target serves.
if(GRIDNAV_BUILD_BENCHMARKS)
  # Both executables print JSON lines with nlohmann-json and parse their command lines with CLI11
  # (header-only, Debian packages nlohmann-json3-dev and libcli11-dev). libcli11-dev 2.1 (Debian 12)
  # ships a CMake config; where an install has only the headers, the header alone serves.
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 CONFIG QUIET)
  if(TARGET CLI11::CLI11)
    set(GRIDNAV_CLI11_TARGET CLI11::CLI11)
  else()
    find_path(GRIDNAV_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
    add_library(gridnav_cli11 INTERFACE)
    target_include_directories(gridnav_cli11 SYSTEM INTERFACE ${GRIDNAV_CLI11_INCLUDE_DIR})
    set(GRIDNAV_CLI11_TARGET gridnav_cli11)
  endif()
  message(STATUS "gridnav: nlohmann-json ${nlohmann_json_VERSION}; CLI11 via ${GRIDNAV_CLI11_TARGET} ${CLI11_VERSION}")
  set(GRIDNAV_BENCH_IO_TARGETS nlohmann_json::nlohmann_json ${GRIDNAV_CLI11_TARGET})

  file(GLOB GRIDNAV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/cpp/*.cpp)
  add_executable(gridnav_bench ${GRIDNAV_BENCH_SOURCES})
  target_link_libraries(gridnav_bench PRIVATE gridnav_core ${GRIDNAV_OCTOMAP_TARGETS} ${GRIDNAV_BENCH_IO_TARGETS})
  target_compile_options(gridnav_bench PRIVATE -Wall -Wextra)

  file(GLOB GRIDNAV_PLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/planning/*.cpp)
  add_executable(gridnav_plan_bench ${GRIDNAV_PLAN_BENCH_SOURCES})
  target_link_libraries(gridnav_plan_bench PRIVATE gridnav_core ${GRIDNAV_OMPL_TARGET} ${GRIDNAV_BENCH_IO_TARGETS})
  target_compile_options(gridnav_plan_bench PRIVATE -Wall -Wextra)
  target_link_libraries(gridnav_plan_bench PRIVATE gridnav_ompl_adapter)  # OMPL's planners, exact checks
endif()
