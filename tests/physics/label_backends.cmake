# Read by ctest after the discovered physics tests are defined (TEST_INCLUDE_FILES): labels each
# backend variant with its backend, so that `ctest -L gl` runs the gl ones and `ctest -LE gl`
# everything else. A variant's backend starts its last name part: .../cpu, .../gl_paper (ParamName in
# physics_util.h). Tests that step no world (the kernels, the closed forms) keep the label physics.
# A new backend: add its name to the list.
#
# The gl variants of the longest scenes also get the label `long`: on llvmpipe each of them takes
# one to five minutes (a dispatch costs tens of microseconds there, and these tests step thousands
# of times), so `make test` leaves them out (ctest -LE long) and `make test-long` runs them. The
# agreement tests (backend_agreement_test.cpp) compare gl with cpu on every `make test`.
set(sw_long_on_gl
  # Three and ten heaps (about two minutes and one each on llvmpipe; the ten get a longer timeout
  # below).
  "DryHeap.FourteenGrainsAcrossStandsAtTheAngleOfReposeOfDrySand"
  "DryHeap.TenGrainsAcrossStandsAtTheAngleOfReposeOfDrySandOnAverage"
  "Column.DampColumnStandsDryCollapsesOverwetSpreads"
  "DemCollision.LiquidBridgeActsOnlyOnSeparatingWetPairs"
  "DemCollision.WetGrainsReboundLessByTheWetnessDampingLaw"
  "SphFluid.HydrostaticTankSettlesToTheDensityProfileTheStiffnessPredicts"
  # Eight and four scenes each (about a minute each on llvmpipe); the single box sweeps at 5 and
  # 20 m/s and the resting-weight test keep gl in `make test`.
  "Colliders.SandAndWaterThrownAt20MetresPerSecondStayOutOfStaticColliders"
  "Colliders.EveryShapeSweptAt20MetresPerSecondLeavesNoSandOrWaterInside"
  # 1250 grains for 3 s (about three minutes on llvmpipe); its cpu runs stay in `make test`.
  "Blocks.DryBlocksSlumpAndDampOnesStandAtTheDefaults"
  # 1280 grains for 3 s, as the blocks.
  "DampColumn.SixteenCentimetresWideStandsFortyTall")
# Scenes long on every backend (minutes on cpu too): `make test-long` runs them everywhere.
set(sw_long_everywhere
  # 2500 grains for 18 s: about two minutes on cpu.
  "DryHeap.TwentyGrainsAcrossStandsAtTheAngleOfReposeOfDrySand"
  # 3 x 900 grains for 5.5-7.5 s: a minute and more on cpu; the 12R columns
  # (Column.DampColumnStandsDryCollapsesOverwetSpreads) are its twin in `make test`.
  "Column.SixteenGrainsAcrossDampStandsDryCollapsesOverwetSpreads")
foreach(sw_test IN LISTS sandwater_physics_TESTS)
  foreach(sw_backend cpu gl)
    if(sw_test MATCHES "/${sw_backend}(_[A-Za-z_]+)?( |$)")
      # gl on llvmpipe is slower than cpu: its variants get the longer timeout.
      if(sw_backend STREQUAL "cpu")
        set(sw_timeout 300)
      else()
        set(sw_timeout 600)
      endif()
      set(sw_labels "physics;${sw_backend}")
      set(sw_long_here ${sw_long_everywhere})
      if(NOT sw_backend STREQUAL "cpu")
        list(APPEND sw_long_here ${sw_long_on_gl})
      endif()
      foreach(sw_long IN LISTS sw_long_here)
        string(FIND "${sw_test}" "${sw_long}/" sw_at)
        if(NOT sw_at EQUAL -1)
          list(APPEND sw_labels long)
        endif()
      endforeach()
      list(FIND sw_labels long sw_long_at)
      if(NOT sw_long_at EQUAL -1)
        set(sw_timeout 900)  # minutes each, and make test-long runs two at a time
        if(sw_test MATCHES "DryHeap.TenGrainsAcross")
          set(sw_timeout 1800)  # ten heaps: about 8 minutes on llvmpipe, more beside another test
        endif()
      endif()
      set_tests_properties("${sw_test}" PROPERTIES LABELS "${sw_labels}" TIMEOUT ${sw_timeout})
      # The cpu variants step their worlds on two worker threads (worldDef's threadCount), whose
      # pool spins briefly at each of a substep's loops: beside another test on two cores, each
      # waits at every loop for a thread that is not running. PROCESSORS 2 makes ctest -j2 run them
      # one at a time.
      if(sw_backend STREQUAL "cpu")
        set_tests_properties("${sw_test}" PROPERTIES PROCESSORS 2)
      endif()
    endif()
  endforeach()
endforeach()
