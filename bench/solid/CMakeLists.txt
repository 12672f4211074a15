# Solid solver benchmark: prints throughput and accuracy-versus-time numbers, asserts nothing.
add_executable(solid_bench solid_bench.cpp)
target_link_libraries(solid_bench PRIVATE solid_core CLI11::CLI11)
target_compile_definitions(solid_bench PRIVATE FSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
