file(GLOB FLUID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FLUID_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(fluid_core STATIC ${FLUID_SOURCES})
target_link_libraries(fluid_core PUBLIC sph)

add_executable(fluid_solver main.cpp)
target_link_libraries(fluid_solver PRIVATE fluid_core CLI11::CLI11)
