find_package(benchmark REQUIRED)
# Shared by the suites and the study programs: the benchmark population and the
# scalar-loop baseline.
add_library(swarmprop_bench_support STATIC population.cpp scalar_loop.cpp)
target_compile_options(swarmprop_bench_support PRIVATE -ffp-contract=off -Wall -Wextra)
target_include_directories(swarmprop_bench_support PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmprop_bench_support PUBLIC swarmprop_internal)

# bench_*.cpp: Google Benchmark suites; study_*.cpp: plain programs that
# print a measurement.
file(GLOB SWARMPROP_BENCH_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/study_*.cpp)
foreach(src ${SWARMPROP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -ffp-contract=off -Wall -Wextra)
  target_link_libraries(${name} PRIVATE swarmprop_bench_support benchmark::benchmark)
endforeach()

