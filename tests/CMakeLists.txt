find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per area; every test is registered with CTest.
set(FIELDGUIDE_TESTS dual ode bspline legendre problems derivatives io cli pso collocation swarm kriging surrogate guidance indirect guidance_indirect report)
foreach(name ${FIELDGUIDE_TESTS})
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE fieldguide_app GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE
    FIELDGUIDE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60)
endforeach()
