# seaway::storage: the SQLite file that keeps hulls (and later tables' metadata and runs).
# Knows nothing of the physics or the wire format: records hold opaque blobs.
file(GLOB SEAWAY_STORAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(seaway_storage STATIC ${SEAWAY_STORAGE_SOURCES})
add_library(seaway::storage ALIAS seaway_storage)
target_include_directories(seaway_storage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seaway_storage
  PUBLIC absl::status absl::statusor absl::strings absl::str_format absl::synchronization
  PRIVATE SQLite::SQLite3 OpenSSL::Crypto)
