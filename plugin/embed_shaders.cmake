# Build step: turns GLSL shaders into C++ strings in one generated header, for the gl backend's
# compute shaders (backends/gl/shaders/*.comp) and the renderer's (render/shaders/*.vert, *.frag).
# Each source gets "#version 430 core", then the BINDINGS files in order (#define-only headers shared
# with the C++: binding points, capacities), then "#line 1 0" so that compiler messages give the
# line numbers of the shader file itself. A line
# `#include "name.glsl"` is replaced by that file from INCLUDES, between #line directives: its lines
# report as source string k (the k-th include, from 1), the shader's as source string 0.
# foo.comp becomes NAMESPACE::foo, foo.vert NAMESPACE::foo_vert; NAMESPACE::all[] lists them by name.
# Called with -DOUTPUT=<header> -DBINDINGS=<a.h|b.h> -DSHADERS=<a.comp|b.vert|...>
#             -DINCLUDES=<x.glsl|y.glsl|...> -DNAMESPACE=<sw::gl::shaders> -DSOURCE=<folder, for the comment>.
string(REPLACE "|" ";" shader_list "${SHADERS}")
string(REPLACE "|" ";" include_list "${INCLUDES}")
string(REPLACE "|" ";" bindings_list "${BINDINGS}")
set(bindings_text "")
foreach(bindings IN LISTS bindings_list)
  file(READ "${bindings}" text)
  string(APPEND bindings_text "${text}")
endforeach()
set(delimiter "sw_glsl")
set(body "// Generated from ${SOURCE} by plugin/embed_shaders.cmake; do not edit.\n")
string(APPEND body "#pragma once\n\nnamespace ${NAMESPACE} {\n\n")
set(table "")

# Expands the includes of `text` into `out`; `string_number` counts includes for #line.
function(expand_includes text out)
  set(result "${text}")
  set(number 0)
  foreach(include IN LISTS include_list)
    math(EXPR number "${number} + 1")
    get_filename_component(include_name "${include}" NAME)
    set(directive "#include \"${include_name}\"")
    string(FIND "${text}" "${directive}" at)  # line numbers from the shader as written
    if(at EQUAL -1)
      continue()
    endif()
    string(SUBSTRING "${text}" 0 ${at} before)
    string(REGEX MATCHALL "\n" newlines "${before}")
    list(LENGTH newlines line)  # lines before the directive; the directive is line + 1
    math(EXPR next "${line} + 2")
    file(READ "${include}" include_text)
    string(REPLACE "${directive}" "#line 1 ${number}\n${include_text}#line ${next} 0" result "${result}")
  endforeach()
  if(result MATCHES "#include")
    message(FATAL_ERROR "an #include in a shader names no file of INCLUDES: ${INCLUDES}")
  endif()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

foreach(shader IN LISTS shader_list)
  get_filename_component(name "${shader}" NAME_WE)
  get_filename_component(file_name "${shader}" NAME)
  get_filename_component(extension "${shader}" LAST_EXT)
  string(SUBSTRING "${extension}" 1 -1 stage)
  if(NOT stage STREQUAL "comp")
    set(name "${name}_${stage}")
  endif()
  file(READ "${shader}" shader_text)
  expand_includes("${shader_text}" shader_text)
  set(source "#version 430 core\n${bindings_text}#line 1 0\n${shader_text}")
  string(FIND "${source}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${shader} contains the raw string delimiter )${delimiter}\"")
  endif()
  string(APPEND body "// ${file_name}\ninline constexpr const char ${name}[] = R\"${delimiter}(${source})${delimiter}\";\n\n")
  string(APPEND table "    {\"${name}\", ${name}},\n")
endforeach()
string(APPEND body "struct EmbeddedShader {\n  const char* name;\n  const char* source;\n};\n\n")
string(APPEND body "inline constexpr EmbeddedShader all[] = {\n${table}};\n\n}  // namespace ${NAMESPACE}\n")
file(WRITE "${OUTPUT}" "${body}")
