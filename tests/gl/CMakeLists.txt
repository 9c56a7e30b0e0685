# The gl backend's building blocks, white-box: the headless EGL context (platform/gl), compute
# programs and the prefix sum, compiled straight from the sandwater_glplatform and sandwater_gl
# objects; and the auto probe, through the library. Where EGL gives no context the tests skip with the reason, unless SANDWATER_GL_REQUIRED=1
# makes that a failure.
find_package(GTest REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
include(GoogleTest)

# The model agreement test's probe shader, embedded like the backend's (plugin/embed_shaders.cmake),
# with the model's .glsl files as its includes.
set(model_dir ${PROJECT_SOURCE_DIR}/plugin/model)
set(probe_includes ${model_dir}/types.glsl ${model_dir}/grid.glsl ${model_dir}/units.glsl ${model_dir}/sph.glsl
    ${model_dir}/dem.glsl ${model_dir}/static_contact.glsl ${model_dir}/walls.glsl ${model_dir}/integrate.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/model/probe_types.glsl ${CMAKE_CURRENT_SOURCE_DIR}/model/probe.glsl)
set(probe_generated ${CMAKE_CURRENT_BINARY_DIR}/generated/sandwater_model_probe.h)
sandwater_embed_shaders(OUTPUT ${probe_generated} NAMESPACE model_probe::shaders LABEL tests/gl/model
  SHADERS ${CMAKE_CURRENT_SOURCE_DIR}/model/probe.comp INCLUDES ${probe_includes} PREPEND ${model_dir}/constants.h)

add_executable(sandwater_gl_test gl_context_test.cpp gl_prefix_sum_test.cpp model_agreement_test.cpp ${probe_generated})
target_include_directories(sandwater_gl_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
# The library too, for one test through the C API (its objects are hidden, so nothing clashes).
target_link_libraries(sandwater_gl_test PRIVATE sandwater_gl sandwater_glplatform sandwater::sandwater GTest::gtest_main)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sandwater_gl_test PRIVATE -Wall -Wextra)
endif()
# GlWithoutEgl.* runs only as gl_without_libegl below, in a process without libEGL.
gtest_discover_tests(sandwater_gl_test DISCOVERY_MODE PRE_TEST TEST_FILTER "-GlWithoutEgl.*"
                     PROPERTIES LABELS gl TIMEOUT 300)

# The engine path through the public API: the test's own context handed to a gl world, and the
# world's GL buffer drawn into the test's framebuffer.
add_executable(sandwater_gl_engine_test engine_context_test.cpp readback_test.cpp)
target_link_libraries(sandwater_gl_engine_test PRIVATE sandwater sandwater_glplatform OpenGL::EGL GTest::gtest_main)
gtest_discover_tests(sandwater_gl_engine_test DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS gl TIMEOUT 300)

# The same binary in a process where libEGL cannot be loaded (SANDWATER_LIBEGL names a file that does
# not exist): contexts fail with the loader's message, nothing aborts. A skip here is a failure.
add_test(NAME gl_without_libegl COMMAND sandwater_gl_test --gtest_filter=GlWithoutEgl.*)
set_tests_properties(gl_without_libegl PROPERTIES LABELS gl TIMEOUT 60
  ENVIRONMENT "SANDWATER_LIBEGL=libsandwater-test-no-such-egl.so.1;SANDWATER_GL_REQUIRED=0"
  FAIL_REGULAR_EXPRESSION "SKIPPED|PASSED  \\] 0 tests")
