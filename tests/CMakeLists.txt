# Test suite. One executable per *_test.cc; the folder gives the CTest label:
#   unit/          fast checks of one unit (unit/server: the server's logic without gRPC;
#                  unit/client: the client's parsing and file formats without a server)
#   verification/  against analytic solutions and published data (tests/data/reference)
#   integration/   real seaway-server on loopback with a real SQLite file (shell drivers), and
#                  the tools/ binaries end to end (python3 drivers, registered at the end)
include(GoogleTest)

set(SEAWAY_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# seaway_add_gtests(FOLDER LABEL LIBRARIES...): one test executable per FOLDER/*_test.cc.
function(seaway_add_gtests folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE SEAWAY_TEST_DATA_DIR="${SEAWAY_TEST_DATA_DIR}")
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

seaway_add_gtests(unit unit seaway::core seaway::storage SQLite::SQLite3)
seaway_add_gtests(unit/server unit seaway::server)
seaway_add_gtests(unit/client unit seaway::client)
seaway_add_gtests(verification verification seaway::core)

file(GLOB integration_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*_test.sh)
foreach(script ${integration_scripts})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${script} $<TARGET_FILE:seaway-server> $<TARGET_FILE:seaway>
           ${SEAWAY_TEST_DATA_DIR})
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 300)
endforeach()

# seaway-green (tools/green): the row parser's unit test links the tool's library; two drivers
# pipe rows through the binary (python3, stdlib only).
target_link_libraries(green_csv_test PRIVATE seaway::green_csv)
target_link_libraries(fuzz_regression_test PRIVATE seaway::fuzz_entries)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME seaway_green_reference_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification/seaway_green_reference_test.py
                 $<TARGET_FILE:seaway-green> ${SEAWAY_TEST_DATA_DIR}/reference/green_function_reference.csv)
set_tests_properties(seaway_green_reference_test PROPERTIES LABELS verification TIMEOUT 120)
add_test(NAME seaway_green_cli_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/integration/seaway_green_cli_test.py
                 $<TARGET_FILE:seaway-green>)
set_tests_properties(seaway_green_cli_test PROPERTIES LABELS integration TIMEOUT 120)
