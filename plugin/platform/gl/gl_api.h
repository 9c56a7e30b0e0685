// The few OpenGL 4.3 core types, enums and entry points that GlContext loads (for the gl backend's
// compute work; the renderer and the Unity plugin use them too), declared here so that building
// needs no GL/glcorearb.h (libgl-dev ships only the EGL/GLX side on some systems).
// Values are from the Khronos registry (gl.xml); they never change.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sw::gl {

using GLenum = unsigned int;
using GLboolean = unsigned char;
using GLbitfield = unsigned int;
using GLint = int;
using GLuint = unsigned int;
using GLsizei = int;
using GLchar = char;
using GLubyte = unsigned char;
using GLint64 = int64_t;
using GLuint64 = uint64_t;
using GLsizeiptr = std::ptrdiff_t;
using GLintptr = std::ptrdiff_t;

#ifdef _WIN32
#define SW_GL_APIENTRY __stdcall
#else
#define SW_GL_APIENTRY
#endif

constexpr GLenum GL_NO_ERROR = 0;
constexpr GLenum GL_VENDOR = 0x1F00;
constexpr GLenum GL_RENDERER = 0x1F01;
constexpr GLenum GL_VERSION = 0x1F02;
constexpr GLenum GL_MAJOR_VERSION = 0x821B;
constexpr GLenum GL_MINOR_VERSION = 0x821C;
constexpr GLenum GL_CONTEXT_PROFILE_MASK = 0x9126;
constexpr GLenum GL_CONTEXT_CORE_PROFILE_BIT = 0x00000001;
constexpr GLenum GL_COMPUTE_SHADER = 0x91B9;
constexpr GLenum GL_COMPILE_STATUS = 0x8B81;
constexpr GLenum GL_LINK_STATUS = 0x8B82;
constexpr GLenum GL_INFO_LOG_LENGTH = 0x8B84;
constexpr GLenum GL_SHADER_STORAGE_BUFFER = 0x90D2;
constexpr GLenum GL_UNIFORM_BUFFER = 0x8A11;
constexpr GLenum GL_MAX_SHADER_STORAGE_BLOCK_SIZE = 0x90DE;
constexpr GLenum GL_OUT_OF_MEMORY = 0x0505;
constexpr GLenum GL_TIMESTAMP = 0x8E28;
constexpr GLenum GL_QUERY_RESULT = 0x8866;
constexpr GLenum GL_COPY_READ_BUFFER = 0x8F36;
constexpr GLenum GL_COPY_WRITE_BUFFER = 0x8F37;
constexpr GLenum GL_STATIC_DRAW = 0x88E4;
constexpr GLenum GL_DYNAMIC_DRAW = 0x88E8;
constexpr GLenum GL_DYNAMIC_COPY = 0x88EA;
constexpr GLenum GL_STREAM_READ = 0x88E1;
constexpr GLenum GL_MAP_READ_BIT = 0x0001;
constexpr GLenum GL_MAX_COMPUTE_WORK_GROUP_COUNT = 0x91BE;
constexpr GLenum GL_MAX_COMPUTE_WORK_GROUP_SIZE = 0x91BF;
constexpr GLenum GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS = 0x90DD;
constexpr GLbitfield GL_SHADER_STORAGE_BARRIER_BIT = 0x00002000;
constexpr GLbitfield GL_BUFFER_UPDATE_BARRIER_BIT = 0x00000200;
constexpr GLbitfield GL_ALL_BARRIER_BITS = 0xFFFFFFFF;
constexpr GLenum GL_UNSIGNED_INT = 0x1405;
constexpr GLenum GL_R32UI = 0x8236;
constexpr GLenum GL_RED_INTEGER = 0x8D94;
constexpr GLenum GL_SYNC_GPU_COMMANDS_COMPLETE = 0x9117;
constexpr GLbitfield GL_SYNC_FLUSH_COMMANDS_BIT = 0x00000001;
constexpr GLenum GL_ALREADY_SIGNALED = 0x911A;
constexpr GLenum GL_CONDITION_SATISFIED = 0x911C;
constexpr GLenum GL_WAIT_FAILED = 0x911D;

struct GLsyncObject;
using GLsync = GLsyncObject*;

// Every entry point the backend calls, loaded once per context by GlContext.
#define SW_GL_FUNCTIONS(X)                                                                         \
  X(const GLubyte*, GetString, (GLenum name))                                                      \
  X(void, GetIntegerv, (GLenum pname, GLint * data))                                               \
  X(void, GetIntegeri_v, (GLenum target, GLuint index, GLint * data))                              \
  X(void, GetInteger64v, (GLenum pname, GLint64 * data))                                           \
  X(GLenum, GetError, (void))                                                                      \
  X(void, Finish, (void))                                                                          \
  X(void, Flush, (void))                                                                           \
  X(GLuint, CreateShader, (GLenum type))                                                           \
  X(void, ShaderSource, (GLuint shader, GLsizei count, const GLchar* const* string, const GLint* length)) \
  X(void, CompileShader, (GLuint shader))                                                          \
  X(void, GetShaderiv, (GLuint shader, GLenum pname, GLint * params))                              \
  X(void, GetShaderInfoLog, (GLuint shader, GLsizei bufSize, GLsizei * length, GLchar * infoLog))  \
  X(void, DeleteShader, (GLuint shader))                                                           \
  X(GLuint, CreateProgram, (void))                                                                 \
  X(void, AttachShader, (GLuint program, GLuint shader))                                           \
  X(void, DetachShader, (GLuint program, GLuint shader))                                           \
  X(void, LinkProgram, (GLuint program))                                                           \
  X(void, GetProgramiv, (GLuint program, GLenum pname, GLint * params))                            \
  X(void, GetProgramInfoLog, (GLuint program, GLsizei bufSize, GLsizei * length, GLchar * infoLog)) \
  X(void, DeleteProgram, (GLuint program))                                                         \
  X(void, UseProgram, (GLuint program))                                                            \
  X(GLint, GetUniformLocation, (GLuint program, const GLchar* name))                               \
  X(void, Uniform1ui, (GLint location, GLuint v0))                                                 \
  X(void, DispatchCompute, (GLuint x, GLuint y, GLuint z))                                         \
  X(void, MemoryBarrier, (GLbitfield barriers))                                                    \
  X(void, GenBuffers, (GLsizei n, GLuint * buffers))                                               \
  X(void, DeleteBuffers, (GLsizei n, const GLuint* buffers))                                       \
  X(void, BindBuffer, (GLenum target, GLuint buffer))                                              \
  X(void, BindBufferBase, (GLenum target, GLuint index, GLuint buffer))                            \
  X(void, BindBufferRange, (GLenum target, GLuint index, GLuint buffer, GLintptr offset, GLsizeiptr size)) \
  X(void, BufferData, (GLenum target, GLsizeiptr size, const void* data, GLenum usage))            \
  X(void, BufferSubData, (GLenum target, GLintptr offset, GLsizeiptr size, const void* data))      \
  X(void, GetBufferSubData, (GLenum target, GLintptr offset, GLsizeiptr size, void* data))         \
  X(void, CopyBufferSubData, (GLenum readTarget, GLenum writeTarget, GLintptr readOffset, GLintptr writeOffset, \
                              GLsizeiptr size))                                                    \
  X(void*, MapBufferRange, (GLenum target, GLintptr offset, GLsizeiptr length, GLbitfield access)) \
  X(GLboolean, UnmapBuffer, (GLenum target))                                                       \
  X(void, ClearBufferData, (GLenum target, GLenum internalformat, GLenum format, GLenum type, const void* data)) \
  X(GLsync, FenceSync, (GLenum condition, GLbitfield flags))                                       \
  X(GLenum, ClientWaitSync, (GLsync sync, GLbitfield flags, GLuint64 timeout))                     \
  X(void, DeleteSync, (GLsync sync))                                                               \
  X(void, GenQueries, (GLsizei n, GLuint * ids))                                                   \
  X(void, DeleteQueries, (GLsizei n, const GLuint* ids))                                           \
  X(void, QueryCounter, (GLuint id, GLenum target))                                                \
  X(void, GetQueryObjectui64v, (GLuint id, GLenum pname, GLuint64 * params))

#define SW_GL_DECLARE_POINTER(ret, name, args) ret(SW_GL_APIENTRY* name) args = nullptr;

// The loaded entry points: gl.DispatchCompute(...) calls glDispatchCompute of the owning context.
struct GlFunctions {
  SW_GL_FUNCTIONS(SW_GL_DECLARE_POINTER)
};

#undef SW_GL_DECLARE_POINTER

}  // namespace sw::gl
