# The simulator library: core (world, passes' sequence, params), backends, and the C ABI layer.
add_library(sandwater SHARED
  core/params.cpp
  core/world.cpp
  core/thread_pool.cpp
  core/sim_constants.cpp
  backends/cpu/cpu_backend.cpp
  backends/cpu/grid.cpp
  backends/cpu/neighbour_lists.cpp
  backends/cpu/move.cpp
  backends/cpu/density.cpp
  backends/cpu/forces.cpp
  backends/cpu/forces_static.cpp
  backends/cpu/transfer.cpp
  backends/cpu/integrate.cpp
  backends/cpu/reduce.cpp
  backends/backend_factory.cpp
  render/camera.cpp
  render/render_factory.cpp
  unity/unity_entry.cpp
  unity/unity_plugin.cpp
  unity/unity_draw.cpp
  ${PROJECT_SOURCE_DIR}/capi/src/sandwater_capi.cpp
  ${PROJECT_SOURCE_DIR}/capi/src/sandwater_unity_capi.cpp
  ${PROJECT_SOURCE_DIR}/capi/src/struct_layout.cpp)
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
    # Only the API's sw* symbols and the Unity plugin's four entry points leave the library.
    target_link_options(sandwater PRIVATE
      "-Wl,--version-script=${PROJECT_SOURCE_DIR}/capi/sandwater.map" "-Wl,--no-undefined")
    set_property(TARGET sandwater APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/capi/sandwater.map)
  endif()
endif()

# Internal headers for white-box tests (the SPH kernels, the id pool); not installed.
add_library(sandwater_internal INTERFACE)
target_include_directories(sandwater_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/capi/include)

# The gl backend (compute programs, prefix sum, passes) and the renderer, built where the EGL
# headers are found, on the platform code they share with the Unity plugin (platform/gl: libEGL
# loaded at run time, the GL function tables, the headless or adopted context). libEGL is loaded by
# platform/gl/egl_loader.cpp and GL entry points come through eglGetProcAddress, so the library
# links neither: it loads and runs on the cpu backend on a machine without EGL. The headers give
# types and constants only.
option(SANDWATER_WITH_GL "Build the OpenGL 4.3 compute backend (needs the EGL headers)" ON)
set(SANDWATER_HAVE_GL OFF)
if(SANDWATER_WITH_GL)
  find_path(SANDWATER_EGL_INCLUDE_DIR EGL/egl.h DOC "Folder holding EGL/egl.h (and KHR/khrplatform.h)")
  if(SANDWATER_EGL_INCLUDE_DIR AND EXISTS "${SANDWATER_EGL_INCLUDE_DIR}/KHR/khrplatform.h")
    set(SANDWATER_HAVE_GL ON)
    message(STATUS "sandwater: building the gl backend with the EGL headers in ${SANDWATER_EGL_INCLUDE_DIR} "
                   "(libEGL is loaded at run time)")
  else()
    message(STATUS "sandwater: EGL headers (EGL/egl.h, KHR/khrplatform.h) not found, building without the gl backend")
  endif()
else()
  message(STATUS "sandwater: SANDWATER_WITH_GL is OFF, building without the gl backend")
endif()
set(SANDWATER_HAVE_GL ${SANDWATER_HAVE_GL} PARENT_SCOPE)

# The EGL and GL platform code (platform/gl), an object library for the gl backend, the renderer and
# the Unity plugin (all in the sandwater library, hidden symbols), and for the white-box tests in
# tests/gl and tests/render. It links libdl only.
if(SANDWATER_HAVE_GL)
  add_library(sandwater_glplatform OBJECT
    platform/gl/egl_loader.cpp
    platform/gl/gl_context.cpp
    platform/gl/gl_draw_api.cpp)
  target_include_directories(sandwater_glplatform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(sandwater_glplatform SYSTEM PUBLIC ${SANDWATER_EGL_INCLUDE_DIR})
  target_link_libraries(sandwater_glplatform PUBLIC ${CMAKE_DL_LIBS})
  set_target_properties(sandwater_glplatform PROPERTIES POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(sandwater_glplatform PRIVATE -Wall -Wextra -O3)
  endif()
  target_sources(sandwater PRIVATE $<TARGET_OBJECTS:sandwater_glplatform>)
  target_link_libraries(sandwater PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(sandwater PRIVATE SANDWATER_HAVE_GL=1)
endif()

if(SANDWATER_HAVE_GL)
  set(gl_dir ${CMAKE_CURRENT_SOURCE_DIR}/backends/gl)
  set(gl_shader_names scan_blocks scan_add_offsets grid neighbour_lists move density forces forces_static
      transfer integrate reduce)
  list(TRANSFORM gl_shader_names PREPEND ${gl_dir}/shaders/ OUTPUT_VARIABLE gl_shaders)
  list(TRANSFORM gl_shaders APPEND .comp)
  # Included by the .comp files: the model (plugin/model, shared with the cpu backend), then the gl
  # backend's own glue (common.glsl first: the others use it). The model's #defines and the gl binding
  # points are prepended to every shader; the uniform block is written at run time from the C++
  # declaration (model/uniforms.h) and put after the #version line.
  set(model_dir ${CMAKE_CURRENT_SOURCE_DIR}/model)
  set(gl_includes ${model_dir}/types.glsl ${model_dir}/grid.glsl ${model_dir}/units.glsl
      ${model_dir}/sph.glsl ${model_dir}/dem.glsl ${model_dir}/static_contact.glsl ${model_dir}/walls.glsl
      ${model_dir}/integrate.glsl
      ${gl_dir}/shaders/common.glsl ${gl_dir}/shaders/neighbours.glsl ${gl_dir}/shaders/wall_list.glsl)
  set(gl_prepended ${model_dir}/constants.h ${gl_dir}/shaders/bindings.h)
  set(gl_generated ${CMAKE_CURRENT_BINARY_DIR}/generated/sandwater_gl_shaders.h)
  string(REPLACE ";" "|" gl_shader_arg "${gl_shaders}")
  string(REPLACE ";" "|" gl_include_arg "${gl_includes}")
  string(REPLACE ";" "|" gl_prepended_arg "${gl_prepended}")
  add_custom_command(OUTPUT ${gl_generated}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${gl_generated} -DBINDINGS=${gl_prepended_arg}
            -DSHADERS=${gl_shader_arg} -DINCLUDES=${gl_include_arg} -DNAMESPACE=sw::gl::shaders
            -DSOURCE=plugin/backends/gl/shaders -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    DEPENDS ${gl_shaders} ${gl_includes} ${gl_prepended} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    COMMENT "Embedding the gl backend's compute shaders" VERBATIM)

  # An object library, for the sandwater library (hidden symbols) and for the white-box tests in
  # tests/gl. A target that links it gets the platform code's usage requirements, not its objects:
  # link sandwater_glplatform as well.
  add_library(sandwater_gl OBJECT
    backends/gl/gl_compute.cpp
    backends/gl/gl_backend.cpp
    ${gl_generated})
  target_include_directories(sandwater_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(sandwater_gl PUBLIC sandwater_glplatform)
  set_target_properties(sandwater_gl PROPERTIES POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(sandwater_gl PRIVATE -Wall -Wextra -O3)
  endif()
  target_include_directories(sandwater_gl PRIVATE ${PROJECT_SOURCE_DIR}/capi/include)
  target_link_libraries(sandwater_gl PUBLIC Eigen3::Eigen)
  target_sources(sandwater PRIVATE $<TARGET_OBJECTS:sandwater_gl>)
endif()

# The renderer (render/): sphere impostors, SSAO and screen-space water in OpenGL 4.3, drawing from
# the gl backend's buffers in place or from a copy. Built on the platform code (context, loader,
# function tables) where the EGL headers are found; elsewhere rendering calls report that.
if(SANDWATER_HAVE_GL)
  set(render_dir ${CMAKE_CURRENT_SOURCE_DIR}/render)
  set(render_shader_names particles.vert sand.frag fluid_depth.frag fluid_thickness.frag fluid_smooth.frag
      fullscreen.vert quad.vert quad.frag collider.vert collider.frag ssao.frag ssao_blur.frag composite.frag)
  list(TRANSFORM render_shader_names PREPEND ${render_dir}/shaders/ OUTPUT_VARIABLE render_shaders)
  set(render_includes ${render_dir}/shaders/common.glsl)
  set(render_generated ${CMAKE_CURRENT_BINARY_DIR}/generated/sandwater_render_shaders.h)
  string(REPLACE ";" "|" render_shader_arg "${render_shaders}")
  string(REPLACE ";" "|" render_include_arg "${render_includes}")
  add_custom_command(OUTPUT ${render_generated}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${render_generated} -DBINDINGS=${render_dir}/shaders/render_bindings.h
            -DSHADERS=${render_shader_arg} -DINCLUDES=${render_include_arg} -DNAMESPACE=sw::render::shaders
            -DSOURCE=plugin/render/shaders -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    DEPENDS ${render_shaders} ${render_includes} ${render_dir}/shaders/render_bindings.h
            ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    COMMENT "Embedding the renderer's shaders" VERBATIM)

  add_library(sandwater_render OBJECT
    render/renderer.cpp
    render/world_renderer.cpp
    ${render_generated})
  target_include_directories(sandwater_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated
                             ${PROJECT_SOURCE_DIR}/capi/include)
  target_link_libraries(sandwater_render PRIVATE sandwater_glplatform Eigen3::Eigen)
  set_target_properties(sandwater_render PROPERTIES POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(sandwater_render PRIVATE -Wall -Wextra -O3)
  endif()
  target_sources(sandwater PRIVATE $<TARGET_OBJECTS:sandwater_render>)
endif()
