# The library's optimisation, whatever the build type (its inner loops are the product): -O3, or
# what a preset sets (the asan preset's -O2: its sanitized build compiles faster so).
set(SANDWATER_OPTIMIZATION "-O3" CACHE STRING "the optimisation flag the library is compiled with")

# The simulator library: core (world, passes' sequence, params), backends, and the C ABI layer.
add_library(sandwater SHARED
  core/packing.cpp
  core/params.cpp
  core/world.cpp
  core/world_snapshot.cpp
  core/snapshot.cpp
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
  backends/cpu/state.cpp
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
if(WIN32)
  # sandwater.dll, the name DllImport("sandwater") looks for (Windows exports only the SW_API and
  # Unity entry points, marked __declspec(dllexport)).
  set_target_properties(sandwater PROPERTIES PREFIX "")
endif()
target_include_directories(sandwater
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/capi/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sandwater PRIVATE SANDWATER_BUILD)
target_link_libraries(sandwater PRIVATE Eigen3::Eigen Threads::Threads)
set_target_properties(sandwater PROPERTIES
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sandwater PRIVATE -Wall -Wextra ${SANDWATER_OPTIMIZATION})
  if(NOT APPLE AND NOT WIN32)
    # Only the API's sw* symbols and the Unity plugin's four entry points leave the library.
    target_link_options(sandwater PRIVATE
      "-Wl,--version-script=${PROJECT_SOURCE_DIR}/capi/sandwater.map" "-Wl,--no-undefined")
    set_property(TARGET sandwater APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/capi/sandwater.map)
  endif()
endif()

# The library's parts built as object libraries (for the white-box tests as well): position
# independent, hidden symbols, the library's warnings, and their objects in the sandwater library.
function(sandwater_object_library target)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra ${SANDWATER_OPTIMIZATION})
  endif()
  target_sources(sandwater PRIVATE $<TARGET_OBJECTS:${target}>)
endfunction()

# Embeds GLSL shaders as C++ strings in the header OUTPUT (embed_shaders.cmake says how):
# sandwater_embed_shaders(OUTPUT <header> NAMESPACE <ns> LABEL <folder, for the comment>
#   SHADERS <files> INCLUDES <files the shaders #include> PREPEND <#define-only headers>)
function(sandwater_embed_shaders)
  cmake_parse_arguments(E "" "OUTPUT;NAMESPACE;LABEL" "SHADERS;INCLUDES;PREPEND" ${ARGN})
  string(REPLACE ";" "|" shaders "${E_SHADERS}")
  string(REPLACE ";" "|" includes "${E_INCLUDES}")
  string(REPLACE ";" "|" prepend "${E_PREPEND}")
  add_custom_command(OUTPUT ${E_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${E_OUTPUT} -DBINDINGS=${prepend} -DSHADERS=${shaders}
            -DINCLUDES=${includes} -DNAMESPACE=${E_NAMESPACE} -DSOURCE=${E_LABEL}
            -P ${PROJECT_SOURCE_DIR}/plugin/embed_shaders.cmake
    DEPENDS ${E_SHADERS} ${E_INCLUDES} ${E_PREPEND} ${PROJECT_SOURCE_DIR}/plugin/embed_shaders.cmake
    COMMENT "Embedding the shaders of ${E_LABEL}" VERBATIM)
endfunction()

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
  sandwater_object_library(sandwater_glplatform)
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
      ${gl_dir}/shaders/common.glsl ${gl_dir}/shaders/neighbours.glsl ${gl_dir}/shaders/wall_list.glsl
      ${gl_dir}/shaders/collider_load.glsl)
  set(gl_prepended ${model_dir}/constants.h ${gl_dir}/shaders/bindings.h)
  set(gl_generated ${CMAKE_CURRENT_BINARY_DIR}/generated/sandwater_gl_shaders.h)
  sandwater_embed_shaders(OUTPUT ${gl_generated} NAMESPACE sw::gl::shaders LABEL plugin/backends/gl/shaders
    SHADERS ${gl_shaders} INCLUDES ${gl_includes} PREPEND ${gl_prepended})

  # An object library, for the sandwater library (hidden symbols) and for the white-box tests in
  # tests/gl. A target that links it gets the platform code's usage requirements, not its objects:
  # link sandwater_glplatform as well.
  add_library(sandwater_gl OBJECT
    backends/gl/gl_compute.cpp
    backends/gl/gl_backend.cpp
    ${gl_generated})
  target_include_directories(sandwater_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(sandwater_gl PUBLIC sandwater_glplatform Eigen3::Eigen)
  target_include_directories(sandwater_gl PRIVATE ${PROJECT_SOURCE_DIR}/capi/include)
  sandwater_object_library(sandwater_gl)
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
  sandwater_embed_shaders(OUTPUT ${render_generated} NAMESPACE sw::render::shaders LABEL plugin/render/shaders
    SHADERS ${render_shaders} INCLUDES ${render_includes} PREPEND ${render_dir}/shaders/render_bindings.h)

  add_library(sandwater_render OBJECT
    render/renderer.cpp
    render/world_renderer.cpp
    ${render_generated})
  target_include_directories(sandwater_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated
                             ${PROJECT_SOURCE_DIR}/capi/include)
  target_link_libraries(sandwater_render PRIVATE sandwater_glplatform Eigen3::Eigen)
  sandwater_object_library(sandwater_render)
endif()
