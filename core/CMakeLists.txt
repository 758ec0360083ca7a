# seaway::core: the physics, usable without a network or a database.
# Sources are collected per concept folder (mesh/, later green/, bem/, waves/, motion/, analysis/).
file(GLOB_RECURSE SEAWAY_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(seaway_core STATIC ${SEAWAY_CORE_SOURCES})
add_library(seaway::core ALIAS seaway_core)
target_include_directories(seaway_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seaway_core
  PUBLIC Eigen3::Eigen absl::status absl::statusor absl::strings absl::str_format
  PRIVATE Threads::Threads OpenMP::OpenMP_CXX)
# The large-time expansion multiplies finite complex numbers in its inner loop; without this flag
# every product carries the C99 Annex G inf/NaN recovery branch (about 2x slower, measured).
# (GCC's flag; clang 14, used only for the fuzz build, has no equivalent and goes without.)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(green/transient_asymptotic.cc PROPERTIES COMPILE_OPTIONS -fcx-limited-range)
endif()
