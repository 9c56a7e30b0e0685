# The renderer through the public API: pictures looked at pixel by pixel (both backends), a small
# faucet-on-sand frame, the engine path (the test's own EGL context and framebuffer), and the
# validation of every render argument. Where EGL gives no context the pixel tests skip with the
# reason, unless SANDWATER_GL_REQUIRED=1 makes that a failure.
find_package(GTest REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
include(GoogleTest)

add_executable(sandwater_render_test
  render_image_test.cpp render_scene_test.cpp render_engine_test.cpp render_validation_test.cpp)
target_include_directories(sandwater_render_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/gl)
# The library, plus the platform code for the test's own context (its symbols are hidden in the
# library, so nothing clashes).
target_link_libraries(sandwater_render_test PRIVATE sandwater sandwater_glplatform OpenGL::EGL GTest::gtest_main)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sandwater_render_test PRIVATE -Wall -Wextra)
endif()
gtest_discover_tests(sandwater_render_test DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS "render;gl" TIMEOUT 300 ENVIRONMENT_MODIFICATION "SANDWATER_BACKEND=unset:")
