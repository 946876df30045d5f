# Unit tests mirror lib/: tests/unit/<area>/<file>_test.cpp. One binary keeps
# link time down; ctest runs it through gtest_discover_tests.
file(GLOB_RECURSE PAM_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(pam_unit_tests ${PAM_UNIT_TESTS})
target_include_directories(pam_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_link_libraries(pam_unit_tests PRIVATE pam GTest::gtest GTest::gtest_main)
target_compile_definitions(pam_unit_tests PRIVATE PAM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
include(GoogleTest)
gtest_discover_tests(pam_unit_tests DISCOVERY_TIMEOUT 60)

# Test support: the ARCHITECTURE §5 invariant checker the e2e tests run on
# every tool's output (tests/e2e/invariants.bats, pipeline.bats).
add_executable(pam_check_invariants ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_invariants.cpp)
target_link_libraries(pam_check_invariants PRIVATE pam_cli pam CLI11::CLI11)
