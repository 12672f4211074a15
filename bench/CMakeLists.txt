# Benchmarks print numbers; they never assert on time. Each subfolder is one solver's harness.
foreach(sub fluid solid)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
