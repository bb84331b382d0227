find_package(GTest REQUIRED)
include(GoogleTest)

# Test support: paths, temporary folders and the real binary as a child
# (support/test_paths.hpp). It links no module.
add_library(deixis_test_support STATIC support/test_paths.cpp)
target_include_directories(deixis_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(deixis_test_support PRIVATE
  DEIXIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DEIXIS_BINARY="$<TARGET_FILE:deixis>")
add_dependencies(deixis_test_support deixis)  # suites run the real binary
# YAML fixtures as engine values (support/fixtures.hpp) for the suites of
# modules below load: load is linked PRIVATE, so its headers stay out of them.
add_library(deixis_test_fixtures STATIC support/fixtures.cpp)
target_link_libraries(deixis_test_fixtures PUBLIC deixis_test_support deixis_world deixis_robot deixis_primitives
  PRIVATE deixis_load)
set(fixture_suites experiment generate plan sim)

# One test binary per folder; tests/<module>/ mirrors src/<module>/ and links
# that module alone (plus test support), so a suite that uses another module's
# headers does not compile: the suites check the layering too. A suite also
# sees its own module's private headers (src/<module>/). tests/app/ drives
# the real deixis binary and links the whole library.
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
  add_executable(${mod}_test ${srcs})
  target_include_directories(${mod}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(TARGET deixis_${mod})
    target_link_libraries(${mod}_test PRIVATE deixis_${mod} deixis_test_support)
    target_include_directories(${mod}_test PRIVATE ${CMAKE_SOURCE_DIR}/src/${mod})
    if(mod IN_LIST fixture_suites)
      target_link_libraries(${mod}_test PRIVATE deixis_test_fixtures)
    endif()
  else()
    target_link_libraries(${mod}_test PRIVATE deixis_core deixis_test_support)
  endif()
  target_link_libraries(${mod}_test PRIVATE GTest::gtest_main GTest::gmock nlohmann_json::nlohmann_json)
  target_compile_definitions(${mod}_test PRIVATE
    DEIXIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    DEIXIS_BINARY="$<TARGET_FILE:deixis>")
  gtest_discover_tests(${mod}_test WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${mod})
endforeach()

# The layering as a build check (tests/layering/): each probe is built on its
# own; those that reach another module's private header, or a module their
# target does not link, must fail for exactly that reason, and the control
# must build.
function(deixis_layering_probe name links regex)
  add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL layering/${name}.cpp)
  target_link_libraries(layering_${name} PRIVATE ${links})
  add_test(NAME layering.${name} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_${name})
  # One build at a time in the tree.
  set_tests_properties(layering.${name} PROPERTIES RESOURCE_LOCK build_tree LABELS layering)
  if(regex)
    set_tests_properties(layering.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
  endif()
endfunction()
set(missing "(No such file or directory|file not found)")
deixis_layering_probe(private_header deixis_report "store_impl\\.hpp.*${missing}")
deixis_layering_probe(unlinked_module deixis_plan "result_store\\.hpp.*${missing}")
deixis_layering_probe(suite_unlinked_module "deixis_plan;deixis_test_support;deixis_test_fixtures"
  "environment_file\\.hpp.*${missing}")
deixis_layering_probe(public_header "deixis_store;deixis_test_fixtures" "")
add_test(NAME layering.includes COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.cmake)
set_tests_properties(layering.includes PROPERTIES LABELS layering)

# The crash-consistency tests run the real binary under this LD_PRELOAD shim,
# which kills it at its N-th file-system write (tests/support/fault_shim.cpp).
add_library(deixis_fault_shim MODULE ${CMAKE_CURRENT_SOURCE_DIR}/support/fault_shim.cpp)
target_link_libraries(deixis_fault_shim PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(deixis_fault_shim PROPERTIES PREFIX "")
if(TARGET app_test)
  add_dependencies(app_test deixis_fault_shim)
  target_compile_definitions(app_test PRIVATE DEIXIS_FAULT_SHIM="$<TARGET_FILE:deixis_fault_shim>")
endif()
