# seaway-green: the transient Green function G^F(R, Z, t) as a CSV filter (stdin -> stdout).
# The row parser and formatter are a library of their own so that tests/unit/green_csv_test.cc
# can link them; main.cc only wires them to stdin, stdout and the exit code.
add_library(seaway_green_csv STATIC green_csv.cc)
add_library(seaway::green_csv ALIAS seaway_green_csv)
target_include_directories(seaway_green_csv PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seaway_green_csv PUBLIC seaway::core absl::status absl::statusor
  absl::strings absl::str_format)

add_executable(seaway-green main.cc)
target_link_libraries(seaway-green PRIVATE seaway::green_csv)
