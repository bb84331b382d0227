cmake_minimum_required(VERSION 3.25)
project(deixis VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEIXIS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DEIXIS_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(DEIXIS_WERROR "Treat warnings as errors" OFF)
option(DEIXIS_FUZZ "Build the libFuzzer loader target fuzz/ with ASan and UBSan (clang; scripts/fuzz)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

add_compile_options(-Wall -Wextra)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(DEIXIS_WERROR)
  add_compile_options(-Werror)
endif()
if(DEIXIS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DEIXIS_FUZZ needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Every module is instrumented (coverage, ASan, UBSan); a UBSan report is fatal.
  # Assertions stay on (no NDEBUG) and libstdc++ checks its bounds.
  add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=all -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()

# Code version recorded in every result set.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE DEIXIS_GIT_VERSION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DEIXIS_GIT_VERSION)
  set(DEIXIS_GIT_VERSION "unknown")
endif()

# One static library per module: its public headers in include/deixis/<name>/,
# its sources and private headers in src/<name>/. A module links only the
# modules listed before it (DESIGN.md), so dependencies point one way.
#
# The public face is enforced, not a convention: each module gets its own
# include root (build/include/<name>/deixis/<name>, a link to
# include/deixis/<name>), given PUBLIC, so a target sees exactly the public
# headers of the modules it links; src/<name>/ is PRIVATE, so a private
# header (included by bare name) is found only inside its module and its own
# test suite. tests/layering/ checks both.
function(deixis_module name)
  cmake_parse_arguments(M "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  set(root ${CMAKE_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${root}/deixis)
  if(NOT EXISTS ${root}/deixis/${name})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/include/deixis/${name} ${root}/deixis/${name} SYMBOLIC)
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(deixis_${name} STATIC ${srcs})
    target_include_directories(deixis_${name} PUBLIC ${root} PRIVATE ${CMAKE_SOURCE_DIR}/src/${name})
    target_link_libraries(deixis_${name} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
    set_target_properties(deixis_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()  # header-only module
    add_library(deixis_${name} INTERFACE)
    target_include_directories(deixis_${name} INTERFACE ${root})
    target_link_libraries(deixis_${name} INTERFACE ${M_DEPS})
  endif()
  set_property(GLOBAL APPEND PROPERTY DEIXIS_MODULES ${name})
endfunction()

deixis_module(common DEPS Eigen3::Eigen fmt::fmt PRIVATE_DEPS PkgConfig::XXHASH)
target_compile_definitions(deixis_common PRIVATE DEIXIS_VERSION="${PROJECT_VERSION}" DEIXIS_GIT_VERSION="${DEIXIS_GIT_VERSION}")
deixis_module(geometry DEPS deixis_common PRIVATE_DEPS CGAL::CGAL)
deixis_module(world DEPS deixis_geometry)
deixis_module(render DEPS deixis_world)
# Foreign map formats -> environments (plain data in, world::Environment out).
deixis_module(mapimport DEPS deixis_world PRIVATE_DEPS nlohmann_json::nlohmann_json PNG::PNG)
# Families of generated environments (world::Environment out; docs/generate.md).
deixis_module(generate DEPS deixis_mapimport)
# The engine: no file formats, no database.
deixis_module(robot DEPS deixis_common)
deixis_module(sensors DEPS deixis_world deixis_robot)
# The sonar's per-wall loop is straight-line code with selects, and its
# readings end in a sqrt per sensor; GCC vectorises them only when
# comparisons may not trap and sqrt need not set errno. No value changes:
# IEEE results are the same, only FP flags and errno (never read) may differ.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/sensors/sonar.cpp PROPERTIES
    COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
endif()
deixis_module(control DEPS deixis_sensors)
deixis_module(primitives DEPS deixis_control)
deixis_module(sim DEPS deixis_primitives)
deixis_module(plan DEPS deixis_sim)
deixis_module(experiment DEPS deixis_plan nlohmann_json::nlohmann_json)
# The commands' JSON form (the text form is sim's), for the edges below.
deixis_module(format DEPS deixis_sim nlohmann_json::nlohmann_json)
# Edges: files, storage, execution, reports.
deixis_module(load DEPS deixis_experiment deixis_mapimport deixis_generate PRIVATE_DEPS yaml-cpp)
deixis_module(store DEPS deixis_common nlohmann_json::nlohmann_json PRIVATE_DEPS SQLite::SQLite3)
deixis_module(run DEPS deixis_load deixis_store deixis_format TBB::tbb)
deixis_module(perf DEPS deixis_run)
deixis_module(report DEPS deixis_store deixis_load deixis_render deixis_format nlohmann_json::nlohmann_json)
# Foreign formats of a result set: OMPL benchmark logs (Planner Arena), NDJSON.
deixis_module(export DEPS deixis_report)
deixis_module(paper DEPS deixis_load deixis_render)  # the paper's claims, reproduced (docs/paper-reproduction.md)
# The landmark advisor (docs/advise.md): re-plans and re-runs pairs of a finished sweep.
deixis_module(advise DEPS deixis_run deixis_render)
include(src/report/assets.cmake)  # the HTML report's embedded scripts (web/)

add_library(deixis_core INTERFACE)
target_link_libraries(deixis_core INTERFACE deixis_report deixis_export deixis_run deixis_perf deixis_paper deixis_advise)

add_subdirectory(app)

if(DEIXIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DEIXIS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(DEIXIS_FUZZ)
  add_subdirectory(fuzz)
endif()
