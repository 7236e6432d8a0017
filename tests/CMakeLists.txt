# Every tests/**/*_test.cc is one GoogleTest executable, registered with CTest.
include(GoogleTest)
file(GLOB_RECURSE SIMAUV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${SIMAUV_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE simauv_missions simauv_core Ceres::ceres GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SIMAUV_DATA_DIR="${SIMAUV_DATA_DIR}"
                             SIMAUV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "SIMAUV_DATA_DIR=${SIMAUV_DATA_DIR}")
endforeach()
