# Google Benchmark programs: one executable per bench/*_bench.cc, in build/bench/, each linking
# seaway::core and benchmark::benchmark_main (so a *_bench.cc has BENCHMARK(...) registrations
# and no main). Run them all with scripts/bench.sh; build them with the seaway_benchmarks target.
file(GLOB SEAWAY_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
add_custom_target(seaway_benchmarks)
foreach(source ${SEAWAY_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE seaway::core benchmark::benchmark_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  add_dependencies(seaway_benchmarks ${name})
endforeach()
