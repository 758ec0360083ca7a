# seaway::server: the gRPC service, the only place where physics, wire format and storage meet.
file(GLOB SEAWAY_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM SEAWAY_SERVER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(seaway_server_lib STATIC ${SEAWAY_SERVER_SOURCES})
add_library(seaway::server ALIAS seaway_server_lib)
target_include_directories(seaway_server_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seaway_server_lib
  PUBLIC seaway::core seaway::proto seaway::storage gRPC::grpc++
  PRIVATE absl::time)
add_executable(seaway-server main.cc)
target_link_libraries(seaway-server PRIVATE seaway::server Threads::Threads)
