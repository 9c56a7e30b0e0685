# The gl backend's building blocks, white-box: the headless EGL context, compute programs and the
# prefix sum, compiled straight from the sandwater_gl objects. Where EGL gives no context the tests
# skip with the reason, unless SANDWATER_GL_REQUIRED=1 makes that a failure.
find_package(GTest REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
include(GoogleTest)

add_executable(sandwater_gl_test gl_context_test.cpp gl_prefix_sum_test.cpp)
target_link_libraries(sandwater_gl_test PRIVATE sandwater_gl GTest::gtest_main)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sandwater_gl_test PRIVATE -Wall -Wextra)
endif()
gtest_discover_tests(sandwater_gl_test DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS gl TIMEOUT 300)

# The engine path through the public API: the test's own context handed to a gl world, and the
# world's GL buffer drawn into the test's framebuffer.
add_executable(sandwater_gl_engine_test engine_context_test.cpp)
target_link_libraries(sandwater_gl_engine_test PRIVATE sandwater sandwater_gl OpenGL::EGL GTest::gtest_main)
gtest_discover_tests(sandwater_gl_engine_test DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS gl TIMEOUT 300)
