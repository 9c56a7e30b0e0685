# The paper's scenes as headless C programs, and the benchmark. Python samples live in python/.
set(SANDWATER_SAMPLE_SCENES
  pile_of_sand        # Fig. 1
  wet_surface_sinks   # Fig. 5
  faucet_on_sand      # Fig. 6, the README's main job
  three_columns       # Fig. 7
  shovel              # Fig. 8
  water_on_sand_bed   # Fig. 9
  sandcastle)         # issue 3: a wet sandcastle stands, then a wave washes it away

# The scenes write their --capture pictures as PNG through zlib.
find_package(ZLIB REQUIRED)

set(SANDWATER_SAMPLE_WARNINGS)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set(SANDWATER_SAMPLE_WARNINGS -Wall -Wextra -pedantic)
endif()

foreach(scene IN LISTS SANDWATER_SAMPLE_SCENES)
  add_executable(${scene} c/${scene}.c c/sample_common.h c/sample_capture.h)
  set_target_properties(${scene} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${scene} PRIVATE ${SANDWATER_SAMPLE_WARNINGS})
  target_link_libraries(${scene} PRIVATE sandwater::sandwater ZLIB::ZLIB)
  if(UNIX)
    target_link_libraries(${scene} PRIVATE m)
  endif()
endforeach()

# The benchmark, and the peers' reference scenes (shared/peers) for the particle-steps/s beside
# Taichi's (samples/bench/peers.sh).
foreach(bench benchmark peers)
  add_executable(sandwater_${bench} bench/${bench}.c)
  set_target_properties(sandwater_${bench} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(sandwater_${bench} PRIVATE ${SANDWATER_SAMPLE_WARNINGS})
  target_link_libraries(sandwater_${bench} PRIVATE sandwater::sandwater)
  if(UNIX)
    target_link_libraries(sandwater_${bench} PRIVATE m)
  endif()
endforeach()

# A hash of every particle array after a fixed mixed run (both models, both backends): run before and
# after a change that must not change behaviour, and compare.
add_executable(sandwater_state_hash bench/state_hash.c)
set_target_properties(sandwater_state_hash PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(sandwater_state_hash PRIVATE ${SANDWATER_SAMPLE_WARNINGS})
target_link_libraries(sandwater_state_hash PRIVATE sandwater::sandwater)

# The renderer's benchmark: a ~20k-particle faucet-on-sand scene, simulation and rendering timed apart.
add_executable(render_bench render_bench.c)
set_target_properties(render_bench PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(render_bench PRIVATE ${SANDWATER_SAMPLE_WARNINGS})
target_link_libraries(render_bench PRIVATE sandwater::sandwater)

# Each scene also runs as a short smoke test: a few frames, and the sample's own checks (finite state,
# water conserved) decide its exit status. A scene's own smoke arguments go in SANDWATER_SMOKE_ARGS_<scene>:
# the sandcastle's wave comes after two frames instead of 10 s, so the three frames see it.
set(SANDWATER_SMOKE_ARGS_sandcastle --stand 0.03)
if(SANDWATER_BUILD_TESTS)
  foreach(scene IN LISTS SANDWATER_SAMPLE_SCENES)
    add_test(NAME sample_${scene} COMMAND ${scene} --frames 3 ${SANDWATER_SMOKE_ARGS_${scene}})
    set_tests_properties(sample_${scene} PROPERTIES TIMEOUT 120 LABELS samples
                         FAIL_REGULAR_EXPRESSION "NOT conserved|error:")
  endforeach()
  # Fig. 7 under both granular models, whatever the library's default is.
  foreach(model IN ITEMS paper static)
    add_test(NAME sample_three_columns_${model} COMMAND three_columns --frames 3 --model ${model})
    set_tests_properties(sample_three_columns_${model} PROPERTIES TIMEOUT 120 LABELS samples
                         FAIL_REGULAR_EXPRESSION "NOT conserved|error:")
  endforeach()
endif()
