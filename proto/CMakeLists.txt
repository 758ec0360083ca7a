# seaway::proto: generated C++ for proto/seaway/v1/*.proto and the standard health protocol
# (messages and gRPC stubs).
file(GLOB SEAWAY_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seaway/v1/*.proto
     ${CMAKE_CURRENT_SOURCE_DIR}/grpc/health/v1/*.proto)
set(SEAWAY_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${SEAWAY_PROTO_OUT})
find_program(SEAWAY_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
set(SEAWAY_PROTO_SOURCES)
foreach(proto ${SEAWAY_PROTOS})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${proto})
  string(REGEX REPLACE "\\.proto$" "" stem ${rel})
  set(outs ${SEAWAY_PROTO_OUT}/${stem}.pb.cc ${SEAWAY_PROTO_OUT}/${stem}.pb.h
           ${SEAWAY_PROTO_OUT}/${stem}.grpc.pb.cc ${SEAWAY_PROTO_OUT}/${stem}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${outs}
    COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
            --cpp_out=${SEAWAY_PROTO_OUT} --grpc_out=${SEAWAY_PROTO_OUT}
            --plugin=protoc-gen-grpc=${SEAWAY_GRPC_CPP_PLUGIN} ${proto}
    DEPENDS ${SEAWAY_PROTOS}
    COMMENT "protoc ${rel}")
  list(APPEND SEAWAY_PROTO_SOURCES ${outs})
endforeach()
add_library(seaway_proto STATIC ${SEAWAY_PROTO_SOURCES})
add_library(seaway::proto ALIAS seaway_proto)
target_include_directories(seaway_proto PUBLIC ${SEAWAY_PROTO_OUT})
target_link_libraries(seaway_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_compile_options(seaway_proto PRIVATE -w)
