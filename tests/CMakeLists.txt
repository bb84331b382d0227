find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per folder; tests/<module>/ mirrors src/<module>/ and links it.
# tests/app/ drives the real deixis binary.
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(mod ${dir} NAME)
  if(mod STREQUAL "data")
    continue()
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT srcs)
    continue()
  endif()
  add_executable(${mod}_test ${srcs} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp)
  target_include_directories(${mod}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(TARGET deixis_${mod})
    # Fixtures are YAML files, so every suite can load them.
    target_link_libraries(${mod}_test PRIVATE deixis_${mod} deixis_load)
  else()
    target_link_libraries(${mod}_test PRIVATE deixis_core)
  endif()
  target_link_libraries(${mod}_test PRIVATE GTest::gtest_main GTest::gmock nlohmann_json::nlohmann_json)
  target_compile_definitions(${mod}_test PRIVATE
    DEIXIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    DEIXIS_BINARY="$<TARGET_FILE:deixis>")
  if(mod STREQUAL "app")
    add_dependencies(${mod}_test deixis)
  endif()
  gtest_discover_tests(${mod}_test WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${mod})
endforeach()

# The crash-consistency tests run the real binary under this LD_PRELOAD shim,
# which kills it at its N-th file-system write (tests/support/fault_shim.cpp).
add_library(deixis_fault_shim MODULE ${CMAKE_CURRENT_SOURCE_DIR}/support/fault_shim.cpp)
target_link_libraries(deixis_fault_shim PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(deixis_fault_shim PROPERTIES PREFIX "")
if(TARGET app_test)
  add_dependencies(app_test deixis_fault_shim)
  target_compile_definitions(app_test PRIVATE DEIXIS_FAULT_SHIM="$<TARGET_FILE:deixis_fault_shim>")
endif()
