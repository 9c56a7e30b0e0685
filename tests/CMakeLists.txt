# Each folder holds one kind of test: C API conformance (in C and C++), physics (GoogleTest),
# the gl backend's building blocks and the renderer (GoogleTest, where GL is found), the Unity plugin
# under a stand-in host (where GL is found) and its C# bindings under Mono, and installing for a
# find_package consumer.
add_subdirectory(capi)
if(WIN32)
  return()  # the Windows build (MinGW-w64, the windows preset) runs the C API tests alone
endif()
add_subdirectory(physics)
if(SANDWATER_HAVE_GL)
  add_subdirectory(gl)
  add_subdirectory(render)
endif()
add_subdirectory(unity)
add_subdirectory(install)
add_subdirectory(fuzz)
