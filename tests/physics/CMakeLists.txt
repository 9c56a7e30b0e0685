# Physics tests (GoogleTest): the SPH kernels white-box, everything else through the public C API.
# Every scene is small; the whole suite is meant to finish in well under three minutes on two cores.
find_package(GTest REQUIRED)
include(GoogleTest)

# Kernels only: needs the internal header, not the library.
add_executable(sandwater_physics_kernels sph_kernels_test.cpp)
target_link_libraries(sandwater_physics_kernels PRIVATE sandwater_internal GTest::gtest_main)

# Scenes driven through the C API, each suite once per backend (physics_util.h, testBackends()).
# sandwater_internal is used only for the kernels that the hydrostatic test needs to recompute
# densities from positions.
add_executable(sandwater_physics
  sph_fluid_test.cpp
  dem_collision_test.cpp
  wetness_test.cpp
  determinism_test.cpp
  static_model_test.cpp
  backend_agreement_test.cpp
  collider_test.cpp
  packing_test.cpp
  finite_test.cpp)
target_link_libraries(sandwater_physics PRIVATE sandwater sandwater_internal GTest::gtest_main)

foreach(target sandwater_physics_kernels sandwater_physics)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
endforeach()

# PRE_TEST: listing the tests does not run at build time, so a library that does not load yet
# still lets the rest of the tree build. Each backend variant gets its backend's label (cpu, gl)
# from label_backends.cmake, read after the discovered tests.
gtest_discover_tests(sandwater_physics_kernels DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS physics TIMEOUT 300)
gtest_discover_tests(sandwater_physics DISCOVERY_MODE PRE_TEST TEST_LIST sandwater_physics_TESTS
                     PROPERTIES LABELS physics TIMEOUT 300)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/label_backends.cmake)
