# The Unity native plugin and its C# bindings. Label `unity`.
# - unity_host.*: the test stands in for Unity (unity_host_test.cpp): it dlopens the library,
#   provides the interface registry and IUnityGraphics, and drives device and render events with its
#   own EGL context current. Where the gl backend is built (EGL headers found).
# - unity_csharp: bindings/unity/Runtime (with Runtime/Unity and the samples, against a stand-in of
#   the UnityEngine members they use) compiled with Mono's mcs and run with mono against the built
#   library (csharp/SandWaterTests.cs). Where mcs and mono are found; otherwise a test that
#   skips with the reason, or fails when SANDWATER_CSHARP_REQUIRED=1.
find_program(SANDWATER_MCS mcs)
find_program(SANDWATER_MONO mono)
set(sw_runtime_dir ${PROJECT_SOURCE_DIR}/bindings/unity/Runtime)
# Runtime/*.cs need no UnityEngine; Runtime/Unity/*.cs and the samples' files need the stand-in.
file(GLOB sw_runtime_cs CONFIGURE_DEPENDS ${sw_runtime_dir}/*.cs ${sw_runtime_dir}/Unity/*.cs
     ${PROJECT_SOURCE_DIR}/bindings/unity/Samples~/*/*.cs)
if(SANDWATER_MCS AND SANDWATER_MONO)
  # The UnityEngine stand-in: Unity's signatures, and what the tests look at recorded.
  set(sw_cs_stub ${CMAKE_CURRENT_BINARY_DIR}/UnityEngineStandIn.dll)
  add_custom_command(OUTPUT ${sw_cs_stub}
    COMMAND ${SANDWATER_MCS} -nologo -warnaserror+ -target:library -out:${sw_cs_stub}
            ${CMAKE_CURRENT_SOURCE_DIR}/csharp/UnityEngineStandIn.cs
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/csharp/UnityEngineStandIn.cs
    COMMENT "Compiling the UnityEngine stand-in with mcs" VERBATIM)
  set(sw_cs_exe ${CMAKE_CURRENT_BINARY_DIR}/SandWaterTests.exe)
  add_custom_command(OUTPUT ${sw_cs_exe}
    COMMAND ${SANDWATER_MCS} -nologo -warnaserror+ -target:exe -r:System.Core.dll -r:${sw_cs_stub} -out:${sw_cs_exe}
            ${sw_runtime_cs} ${CMAKE_CURRENT_SOURCE_DIR}/csharp/SandWaterTests.cs
    DEPENDS ${sw_runtime_cs} ${CMAKE_CURRENT_SOURCE_DIR}/csharp/SandWaterTests.cs ${sw_cs_stub}
    COMMENT "Compiling the C# bindings and their test with mcs" VERBATIM)
  add_custom_target(sandwater_csharp_tests ALL DEPENDS ${sw_cs_exe} ${sw_cs_stub})
  add_test(NAME unity_csharp COMMAND ${SANDWATER_MONO} ${sw_cs_exe})
  set(sw_cs_env "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:sandwater>;SANDWATER_BACKEND=")
  # A sanitized library (the asan preset) loads into mono only behind the sanitizer runtime;
  # mono's own allocations are not the library's, so leak checking is off there.
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE sw_libasan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND sw_cs_env "LD_PRELOAD=${sw_libasan}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  set_tests_properties(unity_csharp PROPERTIES LABELS unity TIMEOUT 120 ENVIRONMENT "${sw_cs_env}"
    FAIL_REGULAR_EXPRESSION "[1-9][0-9]* failed")
else()
  message(STATUS "sandwater: mcs or mono not found (Debian: mono-mcs, mono-runtime); the C# test will skip")
  add_test(NAME unity_csharp COMMAND sh -c
    "echo 'mcs and mono were not found at configure time (install mono-mcs and mono-runtime, then reconfigure)'; \
     if [ \"$SANDWATER_CSHARP_REQUIRED\" = 1 ]; then echo 'SANDWATER_CSHARP_REQUIRED=1: failing'; exit 1; fi; exit 77")
  set_tests_properties(unity_csharp PROPERTIES LABELS unity SKIP_RETURN_CODE 77)
endif()

# The assembled Unity package holds what Unity needs, and its library is the one built here.
add_test(NAME unity_package_layout
         COMMAND ${CMAKE_COMMAND} -DPACKAGE=${SANDWATER_UNITY_PACKAGE_DIR} -DLIBRARY=$<TARGET_FILE:sandwater>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
set_tests_properties(unity_package_layout PROPERTIES LABELS unity TIMEOUT 30)

if(NOT SANDWATER_HAVE_GL)
  return()
endif()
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
# are seen only when the library is instrumented too: the asan preset builds everything so.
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
    # LeakSanitizer's tracer can crash at exit beside llvmpipe's threads; lsan_retry.sh runs the test
    # once more then, and only then (a failure or a leak report still fails).
    set_property(TARGET sandwater_unity_host_test_asan PROPERTY CROSSCOMPILING_EMULATOR
                 "${CMAKE_CURRENT_SOURCE_DIR}/lsan_retry.sh")
    gtest_discover_tests(sandwater_unity_host_test_asan DISCOVERY_MODE PRE_TEST TEST_PREFIX "unity_host_asan."
                         PROPERTIES LABELS unity TIMEOUT 300
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1")
  else()
    message(STATUS "sandwater: the compiler cannot build with -fsanitize=address; no ASan run of the Unity host test")
  endif()
endif()
