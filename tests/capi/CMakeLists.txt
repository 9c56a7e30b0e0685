# C API conformance: one C99 source built as C and as C++ with strict warnings, and a check that the
# library exports exactly the header's SW_API functions.
set(SW_CAPI_STRICT_FLAGS -Wall -Wextra -Werror -pedantic)

add_executable(capi_conformance_c conformance.c)
set_target_properties(capi_conformance_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_conformance_c PRIVATE ${SW_CAPI_STRICT_FLAGS})
target_link_libraries(capi_conformance_c PRIVATE sandwater::sandwater)
if(UNIX)
  target_link_libraries(capi_conformance_c PRIVATE m)
endif()

add_executable(capi_conformance_cpp conformance_cpp.cpp)
set_target_properties(capi_conformance_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(capi_conformance_cpp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(capi_conformance_cpp PRIVATE ${SW_CAPI_STRICT_FLAGS})
target_link_libraries(capi_conformance_cpp PRIVATE sandwater::sandwater)

# Per-thread last errors are checked where POSIX threads exist.
find_package(Threads)
if(CMAKE_USE_PTHREADS_INIT)
  foreach(t capi_conformance_c capi_conformance_cpp)
    target_compile_definitions(${t} PRIVATE SW_TEST_HAVE_PTHREADS)
    target_link_libraries(${t} PRIVATE Threads::Threads)
  endforeach()
endif()

# The id pool behind every handle table (worlds, emitters, colliders, hosted worlds), white-box.
add_executable(capi_id_pool id_pool_test.cpp)
set_target_properties(capi_id_pool PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(capi_id_pool PRIVATE ${SW_CAPI_STRICT_FLAGS})
target_link_libraries(capi_id_pool PRIVATE sandwater_internal)
add_test(NAME capi_id_pool COMMAND capi_id_pool)
set_tests_properties(capi_id_pool PROPERTIES TIMEOUT 30)

# Out of memory at every allocation of creating, adding and stepping (the program replaces operator
# new; not under the sanitizers, which replace it themselves; glibc's backtrace and dl_iterate_phdr).
if(UNIX AND NOT APPLE)
  add_executable(capi_out_of_memory out_of_memory_test.cpp)
  set_target_properties(capi_out_of_memory PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(capi_out_of_memory PRIVATE -Wall -Wextra -Werror)
  target_link_libraries(capi_out_of_memory PRIVATE sandwater::sandwater)
  add_test(NAME capi_out_of_memory COMMAND capi_out_of_memory)
  # Its cpu worlds step on two worker threads: PROCESSORS 2 keeps ctest -j2 from running it beside another test.
  set_tests_properties(capi_out_of_memory PROPERTIES TIMEOUT 600 PROCESSORS 2 FAIL_REGULAR_EXPRESSION "[1-9][0-9]* failed")
endif()

# Snapshots: bitwise continuation on each backend, loading across backends, damaged files refused.
add_executable(capi_snapshot snapshot_test.cpp)
set_target_properties(capi_snapshot PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(capi_snapshot PRIVATE -Wall -Wextra -Werror)
target_link_libraries(capi_snapshot PRIVATE sandwater::sandwater)
add_test(NAME capi_snapshot COMMAND capi_snapshot)
set_tests_properties(capi_snapshot PROPERTIES TIMEOUT 300 FAIL_REGULAR_EXPRESSION "[1-9][0-9]* failed"
  ENVIRONMENT_MODIFICATION "SANDWATER_BACKEND=unset:")

# Calls on one world from two threads at once: refused with SW_ERROR_BUSY, nothing corrupted.
if(CMAKE_USE_PTHREADS_INIT)
  add_executable(capi_threads threads_test.cpp)
  set_target_properties(capi_threads PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(capi_threads PRIVATE -Wall -Wextra -Werror)
  target_link_libraries(capi_threads PRIVATE sandwater::sandwater Threads::Threads)
  add_test(NAME capi_threads COMMAND capi_threads)
  set_tests_properties(capi_threads PROPERTIES TIMEOUT 120 FAIL_REGULAR_EXPRESSION "[1-9][0-9]* failed")
endif()

add_test(NAME capi_conformance_c COMMAND capi_conformance_c)
add_test(NAME capi_conformance_cpp COMMAND capi_conformance_cpp)
# The backend is chosen by the test itself; an override from the caller's shell must not leak in.
set_tests_properties(capi_conformance_c capi_conformance_cpp PROPERTIES
  TIMEOUT 60 ENVIRONMENT_MODIFICATION "SANDWATER_BACKEND=unset:" FAIL_REGULAR_EXPRESSION "[1-9][0-9]* failed")

if(UNIX AND NOT APPLE)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME capi_exported_symbols
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.py
                     --header ${PROJECT_SOURCE_DIR}/capi/include/sandwater/sandwater.h
                     --header ${PROJECT_SOURCE_DIR}/capi/include/sandwater/sandwater_unity.h
                     --unity-abi ${PROJECT_SOURCE_DIR}/plugin/unity/unity_abi.h
                     --library $<TARGET_FILE:sandwater>
                     --nm ${CMAKE_NM})
    set_tests_properties(capi_exported_symbols PROPERTIES TIMEOUT 30)

    # libEGL is dlopen'ed, never linked: the library must load where EGL is not installed.
    if(CMAKE_READELF)
      set(sw_elf_tool --readelf ${CMAKE_READELF})
    elseif(CMAKE_OBJDUMP)
      set(sw_elf_tool --objdump ${CMAKE_OBJDUMP})
    endif()
    if(sw_elf_tool)
      add_test(NAME capi_no_egl_needed
               COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.py
                       --library $<TARGET_FILE:sandwater> ${sw_elf_tool})
      set_tests_properties(capi_no_egl_needed PROPERTIES TIMEOUT 30)
    endif()
  endif()
endif()

# Cross-compiled for Windows, the tests run under Wine (plugin/toolchains/mingw-w64-x86_64.cmake),
# whose start-up alone can take half a minute: a longer time limit there.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  get_property(sw_capi_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${sw_capi_tests} PROPERTIES TIMEOUT 300)
endif()
