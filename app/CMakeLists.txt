file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(deixis ${app_srcs})
target_include_directories(deixis PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(deixis PRIVATE deixis_core CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(deixis PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# `make install`: the binary, and the catalog, environments and experiments it
# finds in the share folder when run outside a checkout (app/catalog_paths.hpp).
include(GNUInstallDirs)
target_compile_definitions(deixis PRIVATE DEIXIS_SHARE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/deixis")
install(TARGETS deixis RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/catalog ${CMAKE_SOURCE_DIR}/environments ${CMAKE_SOURCE_DIR}/experiments
        DESTINATION ${CMAKE_INSTALL_DATADIR}/deixis)
