# The simulator library: core (world, passes' sequence, params), backends, and the C ABI layer.
add_library(sandwater SHARED
  core/params.cpp
  core/world.cpp
  core/thread_pool.cpp
  backends/cpu/cpu_backend.cpp
  backends/backend_factory.cpp
  ${PROJECT_SOURCE_DIR}/capi/src/sandwater_capi.cpp)
add_library(sandwater::sandwater ALIAS sandwater)
target_include_directories(sandwater
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/capi/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sandwater PRIVATE SANDWATER_BUILD)
target_link_libraries(sandwater PRIVATE Eigen3::Eigen Threads::Threads)
set_target_properties(sandwater PROPERTIES
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sandwater PRIVATE -Wall -Wextra -O3)
  if(NOT APPLE)
    # Only the API's sw* symbols leave the library.
    target_link_options(sandwater PRIVATE
      "-Wl,--version-script=${PROJECT_SOURCE_DIR}/capi/sandwater.map" "-Wl,--no-undefined")
    set_property(TARGET sandwater APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/capi/sandwater.map)
  endif()
endif()

# Internal headers for white-box tests (kernels); not installed.
add_library(sandwater_internal INTERFACE)
target_include_directories(sandwater_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
