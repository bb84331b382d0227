# Google Benchmark microbenchmarks; each bench/*_bench.cpp is one binary.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE deixis_core benchmark::benchmark_main)
  if(name STREQUAL "wall_index_bench")
    target_link_libraries(${name} PRIVATE CGAL::CGAL)  # the AABB tree it is compared with
  endif()
  target_compile_definitions(${name} PRIVATE DEIXIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
