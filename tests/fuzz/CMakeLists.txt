# libFuzzer harnesses, one per reader (tests/fuzz/fuzz_<reader>.cc), built when SIMAUV_FUZZ is ON
# with clang++ (-fsanitize=fuzzer,address,undefined; the libraries get fuzzer-no-link from the
# top-level CMakeLists.txt).  scripts/fuzz.sh seeds and runs them.
file(GLOB SIMAUV_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cc)
set(SIMAUV_FUZZ_TARGETS "")
foreach(src ${SIMAUV_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE simauv_missions simauv_core)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SIMAUV_DATA_DIR="${SIMAUV_DATA_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND SIMAUV_FUZZ_TARGETS ${name})
endforeach()
add_custom_target(fuzz_harnesses DEPENDS ${SIMAUV_FUZZ_TARGETS})
