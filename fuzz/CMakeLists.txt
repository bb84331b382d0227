# The libFuzzer loader target (docs/fuzzing.md): only with -DDEIXIS_FUZZ=ON and
# clang. It links deixis_load and what that needs, nothing else of the project.
add_executable(loaders_fuzz loaders_fuzz.cpp)
target_link_libraries(loaders_fuzz PRIVATE deixis_load deixis_world)
target_compile_definitions(loaders_fuzz PRIVATE DEIXIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_options(loaders_fuzz PRIVATE -fsanitize=fuzzer)
