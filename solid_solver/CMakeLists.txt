file(GLOB SOLID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SOLID_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(solid_core STATIC ${SOLID_SOURCES})
target_link_libraries(solid_core PUBLIC sph)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(solid_solver main.cpp)
  target_link_libraries(solid_solver PRIVATE solid_core CLI11::CLI11)
endif()
