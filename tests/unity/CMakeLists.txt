# The Unity native plugin, with the test standing in for Unity (unity_host_test.cpp): it dlopens the
# library, provides the interface registry and IUnityGraphics, and drives device and render events
# with its own EGL context current. Label `unity`.
find_package(GTest REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
include(GoogleTest)
include(CheckCXXSourceCompiles)

function(sw_unity_host_test target)
  add_executable(${target} unity_host_test.cpp)
  # Headers only: every sandwater function is reached through dlsym, as Unity reaches a plugin.
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/plugin ${PROJECT_SOURCE_DIR}/capi/include)
  target_compile_definitions(${target} PRIVATE SW_TEST_LIBRARY="$<TARGET_FILE:sandwater>")
  target_link_libraries(${target} PRIVATE OpenGL::EGL GTest::gtest_main ${CMAKE_DL_LIBS})
  add_dependencies(${target} sandwater)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
endfunction()

sw_unity_host_test(sandwater_unity_host_test)
gtest_discover_tests(sandwater_unity_host_test DISCOVERY_MODE PRE_TEST TEST_PREFIX "unity_host."
                     PROPERTIES LABELS unity TIMEOUT 120)

# The same host built with AddressSanitizer (and LeakSanitizer): the sanitizer runtime is in the
# executable, so no LD_PRELOAD is needed, and it watches every allocation and free of the plugin
# loaded into it (double frees, use after free, leaks after unload). Overflows inside the library
# are seen only when the library is instrumented too: the debug-asan preset builds everything so.
# Skipped where the whole build already is sanitized (that preset) or the compiler cannot.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=address")
  set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=address")
  check_cxx_source_compiles("int main() { return 0; }" SANDWATER_HAVE_ASAN)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(SANDWATER_HAVE_ASAN)
    sw_unity_host_test(sandwater_unity_host_test_asan)
    target_compile_options(sandwater_unity_host_test_asan PRIVATE -fsanitize=address -fno-omit-frame-pointer -O1 -g)
    target_link_options(sandwater_unity_host_test_asan PRIVATE -fsanitize=address)
    gtest_discover_tests(sandwater_unity_host_test_asan DISCOVERY_MODE PRE_TEST TEST_PREFIX "unity_host_asan."
                         PROPERTIES LABELS unity TIMEOUT 300
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1")
  else()
    message(STATUS "sandwater: the compiler cannot build with -fsanitize=address; no ASan run of the Unity host test")
  endif()
endif()
