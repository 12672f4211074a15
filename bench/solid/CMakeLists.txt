# Solid solver benchmark: prints throughput and accuracy-versus-time numbers, asserts nothing.
add_executable(solid_bench solid_bench.cpp)
target_link_libraries(solid_bench PRIVATE solid_core CLI11::CLI11)
target_compile_definitions(solid_bench PRIVATE FSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(solid_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The bending sweep of issue 10 (section stiffness, static cantilever vs Timoshenko); shares
# its harness with tests/solid/test_bending.cpp.
add_executable(bending_bench bending_bench.cpp)
target_link_libraries(bending_bench PRIVATE solid_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(bending_bench PRIVATE FSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bending_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/solid
                                                 ${PROJECT_SOURCE_DIR}/tests)
