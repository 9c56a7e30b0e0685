# Fuzzing the C API and the snapshot loader (capi_fuzz.cpp, snapshot_fuzz.cpp). Every build runs
# the harnesses without libFuzzer (fuzz_main.cpp): the committed corpus and a seeded batch of
# mutated inputs, a few seconds each. SANDWATER_FUZZ=ON (the fuzz preset: clang, with the library
# built for coverage and AddressSanitizer + UBSan) builds them as libFuzzer programs too:
# `make fuzz` runs each for FUZZ_SECONDS.
foreach(harness capi snapshot)
  add_executable(fuzz_${harness}_replay ${harness}_fuzz.cpp fuzz_main.cpp)
  set_target_properties(fuzz_${harness}_replay PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_link_libraries(fuzz_${harness}_replay PRIVATE sandwater::sandwater)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(fuzz_${harness}_replay PRIVATE -Wall -Wextra -Werror)
  endif()
endforeach()
add_test(NAME fuzz_capi_replay COMMAND fuzz_capi_replay --mutations 8000 --seed 1
         ${CMAKE_CURRENT_SOURCE_DIR}/corpus/capi)
add_test(NAME fuzz_snapshot_replay COMMAND fuzz_snapshot_replay --mutations 20000 --seed 1
         ${CMAKE_CURRENT_SOURCE_DIR}/corpus/snapshot)
set_tests_properties(fuzz_capi_replay fuzz_snapshot_replay PROPERTIES TIMEOUT 300 LABELS fuzz
  ENVIRONMENT_MODIFICATION "SANDWATER_BACKEND=unset:")

if(SANDWATER_FUZZ)
  foreach(harness capi snapshot)
    add_executable(fuzz_${harness} ${harness}_fuzz.cpp)
    set_target_properties(fuzz_${harness} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${harness} PRIVATE sandwater::sandwater)
  endforeach()
endif()
