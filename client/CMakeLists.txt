# seaway (the command-line client): talks to seaway-server over the wire API only.
file(GLOB SEAWAY_CLIENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM SEAWAY_CLIENT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(seaway_client_lib STATIC ${SEAWAY_CLIENT_SOURCES})
add_library(seaway::client ALIAS seaway_client_lib)
target_include_directories(seaway_client_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seaway_client_lib PUBLIC seaway::proto gRPC::grpc++ absl::status
  absl::statusor absl::strings absl::str_format)
add_executable(seaway main.cc)
target_link_libraries(seaway PRIVATE seaway::client)
# seaway-load: the load generator of bench/load_test.sh (wire API only, like the client).
add_executable(seaway-load load/seaway_load.cc)
target_link_libraries(seaway-load PRIVATE seaway::proto gRPC::grpc++)
