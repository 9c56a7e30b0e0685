# Read by ctest after the discovered physics tests are defined (TEST_INCLUDE_FILES): labels each
# backend variant with its backend, so that `ctest -L gl` runs the gl ones and `ctest -LE gl`
# everything else. A variant's backend starts its last name part: .../cpu, .../gl_paper (ParamName in
# physics_util.h). Tests that step no world (the kernels, the closed forms) keep the label physics.
# A new backend: add its name to the list.
foreach(sw_test IN LISTS sandwater_physics_TESTS)
  foreach(sw_backend cpu gl)
    if(sw_test MATCHES "/${sw_backend}(_[A-Za-z_]+)?( |$)")
      # gl on llvmpipe is slower than cpu: its variants get the longer timeout.
      if(sw_backend STREQUAL "cpu")
        set(sw_timeout 300)
      else()
        set(sw_timeout 600)
      endif()
      set_tests_properties("${sw_test}" PROPERTIES LABELS "physics;${sw_backend}" TIMEOUT ${sw_timeout})
    endif()
  endforeach()
endforeach()
