cmake_minimum_required(VERSION 3.20)
project(swarmprop VERSION 0.1.0 DESCRIPTION "Batch orbit propagation of many objects" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build swarmprop as a shared library" ON)
option(SWARMPROP_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SWARMPROP_BUILD_BENCH "Build the Google Benchmark suites" ON)

include(GNUInstallDirs)
include(cmake/swarmprop_dependencies.cmake)
include(cmake/swarmprop_kernels.cmake)

# Every TU: no contraction of a*b+c into FMA behind our back. Kernels write fma
# where they mean it, which is what makes the scalar and FMA paths bit-identical.
set(SWARMPROP_FP_FLAGS -ffp-contract=off -fno-fast-math)

file(GLOB SWARMPROP_LIBRARY_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/io/*.cpp ${PROJECT_SOURCE_DIR}/src/study/*.cpp)
# Compiled once; linked into the shared library and into a static archive that
# lets the tests reach internal (hidden) functions too.
add_library(swarmprop_objects OBJECT ${SWARMPROP_LIBRARY_SOURCES})
set_target_properties(swarmprop_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(swarmprop_objects PRIVATE SWARMPROP_BUILDING)
# Not an ISA flag: sqrt without errno (same results), so that the study's
# per-step sampling loop vectorises.
set_source_files_properties(src/study/osculating_statistics.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
target_compile_options(swarmprop_objects PRIVATE ${SWARMPROP_FP_FLAGS} -Wall -Wextra)
target_include_directories(swarmprop_objects PRIVATE
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(swarmprop_objects PRIVATE Eigen3::Eigen TBB::tbb PkgConfig::SWARMPROP_ERFA)

add_library(swarmprop $<TARGET_OBJECTS:swarmprop_objects> ${SWARMPROP_KERNEL_OBJECTS})
add_library(swarmprop::swarmprop ALIAS swarmprop)
set_target_properties(swarmprop PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME swarmprop)
if(NOT BUILD_SHARED_LIBS)
  target_compile_definitions(swarmprop PUBLIC SWARMPROP_STATIC)
endif()
target_include_directories(swarmprop PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(swarmprop PUBLIC Eigen3::Eigen PRIVATE TBB::tbb PkgConfig::SWARMPROP_ERFA)

# Not installed: the same objects for the tests.
add_library(swarmprop_internal STATIC $<TARGET_OBJECTS:swarmprop_objects> ${SWARMPROP_KERNEL_OBJECTS})
target_include_directories(swarmprop_internal PUBLIC
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(swarmprop_internal PUBLIC Eigen3::Eigen TBB::tbb PkgConfig::SWARMPROP_ERFA)

# The command-line tool.
file(GLOB SWARMPROP_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(swarmprop_cli ${SWARMPROP_CLI_SOURCES})
set_target_properties(swarmprop_cli PROPERTIES OUTPUT_NAME swarmprop
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_options(swarmprop_cli PRIVATE ${SWARMPROP_FP_FLAGS} -Wall -Wextra)
target_include_directories(swarmprop_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmprop_cli PRIVATE swarmprop)
if(BUILD_SHARED_LIBS)
  set_target_properties(swarmprop_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

# `cmake --build build --target run_default`: the main job on the shipped scenario.
add_custom_target(run_default
  COMMAND $<TARGET_FILE:swarmprop_cli> propagate
          --input ${PROJECT_SOURCE_DIR}/data/default_scenario.csv
          --output ${PROJECT_BINARY_DIR}/default_scenario_out.csv
          --method rk4 --step 10 --duration 86400
  DEPENDS swarmprop_cli USES_TERMINAL
  COMMENT "Propagating data/default_scenario.csv for one day (RK4, 10 s, Earth+Moon+Sun)")

include(cmake/swarmprop_install.cmake)

if(SWARMPROP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWARMPROP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
