# Build step: turns each .comp shader into a C++ string in one generated header. Each source gets
# "#version 430 core", then shaders/bindings.h (the binding layout shared with the C++), then
# "#line 1" so that compiler messages give the line numbers of the .comp file itself.
# Called with -DOUTPUT=<header> -DBINDINGS=<bindings.h> -DSHADERS=<a.comp|b.comp|...>.
string(REPLACE "|" ";" shader_list "${SHADERS}")
file(READ "${BINDINGS}" bindings_text)
set(delimiter "sw_glsl")
set(body "// Generated from plugin/backends/gl/shaders by embed_shaders.cmake; do not edit.\n")
string(APPEND body "#pragma once\n\nnamespace sw::gl::shaders {\n\n")
set(table "")
foreach(shader IN LISTS shader_list)
  get_filename_component(name "${shader}" NAME_WE)
  file(READ "${shader}" shader_text)
  set(source "#version 430 core\n${bindings_text}#line 1\n${shader_text}")
  string(FIND "${source}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${shader} contains the raw string delimiter )${delimiter}\"")
  endif()
  string(APPEND body "// ${name}.comp\ninline constexpr const char ${name}[] = R\"${delimiter}(${source})${delimiter}\";\n\n")
  string(APPEND table "    {\"${name}\", ${name}},\n")
endforeach()
string(APPEND body "struct EmbeddedShader {\n  const char* name;\n  const char* source;\n};\n\n")
string(APPEND body "inline constexpr EmbeddedShader all[] = {\n${table}};\n\n}  // namespace sw::gl::shaders\n")
file(WRITE "${OUTPUT}" "${body}")
