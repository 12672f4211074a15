# The wire contract, generated into the build tree (DESIGN.md: never commit generated code).
# C++: library `fsi_proto` (include "fsi/v1/fsi.pb.h"). Python: ${FSI_PYTHON_PROTO_DIR}/fsi/v1/
# fsi_pb2.py, for examples/external_solid.py and the plotting helpers.
find_package(Protobuf REQUIRED)

set(FSI_PROTO_FILES ${CMAKE_CURRENT_SOURCE_DIR}/fsi/v1/fsi.proto)

add_library(fsi_proto STATIC ${FSI_PROTO_FILES})
protobuf_generate(TARGET fsi_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(fsi_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fsi_proto PUBLIC protobuf::libprotobuf)
# Generated code is not ours to keep warning-clean.
set_target_properties(fsi_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(fsi_proto PRIVATE -w)

set(FSI_PYTHON_PROTO_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "generated Python protocol")
set(FSI_PYTHON_PROTO_OUT ${FSI_PYTHON_PROTO_DIR}/fsi/v1/fsi_pb2.py)
add_custom_command(
  OUTPUT ${FSI_PYTHON_PROTO_OUT}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FSI_PYTHON_PROTO_DIR}
  COMMAND protobuf::protoc --python_out=${FSI_PYTHON_PROTO_DIR}
          -I ${CMAKE_CURRENT_SOURCE_DIR} ${FSI_PROTO_FILES}
  COMMAND ${CMAKE_COMMAND} -E touch ${FSI_PYTHON_PROTO_DIR}/fsi/__init__.py
          ${FSI_PYTHON_PROTO_DIR}/fsi/v1/__init__.py
  DEPENDS ${FSI_PROTO_FILES}
  COMMENT "Generating the Python protocol module")
add_custom_target(fsi_proto_python ALL DEPENDS ${FSI_PYTHON_PROTO_OUT})
