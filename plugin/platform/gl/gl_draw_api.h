// The OpenGL entry points and enums the renderer needs beyond the compute table of gl_api.h:
// vertex arrays, textures, framebuffers, draw calls and the fixed-function state the renderer sets
// and puts back. Loaded through the same kind of getProc as GlContext uses. Values are from the
// Khronos registry (gl.xml); they never change.
#pragma once

#include "platform/gl/gl_api.h"

#include <string>

namespace sw::gl {

using GLfloat = float;
using GLdouble = double;

constexpr GLenum GL_VERTEX_SHADER = 0x8B31;
constexpr GLenum GL_FRAGMENT_SHADER = 0x8B30;
constexpr GLenum GL_TRIANGLES = 0x0004;
constexpr GLenum GL_TRIANGLE_STRIP = 0x0005;
constexpr GLenum GL_TEXTURE_2D = 0x0DE1;
constexpr GLenum GL_TEXTURE0 = 0x84C0;
constexpr GLenum GL_TEXTURE_MIN_FILTER = 0x2801;
constexpr GLenum GL_TEXTURE_MAG_FILTER = 0x2800;
constexpr GLenum GL_TEXTURE_WRAP_S = 0x2802;
constexpr GLenum GL_TEXTURE_WRAP_T = 0x2803;
constexpr GLenum GL_TEXTURE_MAX_LEVEL = 0x813D;
constexpr GLenum GL_NEAREST = 0x2600;
constexpr GLenum GL_LINEAR = 0x2601;
constexpr GLenum GL_CLAMP_TO_EDGE = 0x812F;
constexpr GLenum GL_RGBA8 = 0x8058;
constexpr GLenum GL_RGBA16F = 0x881A;
constexpr GLenum GL_R32F = 0x822E;
constexpr GLenum GL_R16F = 0x822D;
constexpr GLenum GL_R8 = 0x8229;
constexpr GLenum GL_DEPTH_COMPONENT32F = 0x8CAC;
constexpr GLenum GL_DEPTH_COMPONENT = 0x1902;
constexpr GLenum GL_RED = 0x1903;
constexpr GLenum GL_RGBA = 0x1908;
constexpr GLenum GL_FLOAT = 0x1406;
constexpr GLenum GL_UNSIGNED_BYTE = 0x1401;
constexpr GLenum GL_FRAMEBUFFER = 0x8D40;
constexpr GLenum GL_DRAW_FRAMEBUFFER = 0x8CA9;
constexpr GLenum GL_READ_FRAMEBUFFER = 0x8CA8;
constexpr GLenum GL_RENDERBUFFER = 0x8D41;
constexpr GLenum GL_COLOR_ATTACHMENT0 = 0x8CE0;
constexpr GLenum GL_DEPTH_ATTACHMENT = 0x8D00;
constexpr GLenum GL_FRAMEBUFFER_COMPLETE = 0x8CD5;
constexpr GLenum GL_DRAW_FRAMEBUFFER_BINDING = 0x8CA6;
constexpr GLenum GL_READ_FRAMEBUFFER_BINDING = 0x8CAA;
constexpr GLenum GL_RENDERBUFFER_BINDING = 0x8CA7;
constexpr GLenum GL_CURRENT_PROGRAM = 0x8B8D;
constexpr GLenum GL_VERTEX_ARRAY_BINDING = 0x85B5;
constexpr GLenum GL_ARRAY_BUFFER = 0x8892;
constexpr GLenum GL_ARRAY_BUFFER_BINDING = 0x8894;
constexpr GLenum GL_VIEWPORT = 0x0BA2;
constexpr GLenum GL_DEPTH_TEST = 0x0B71;
constexpr GLenum GL_DEPTH_FUNC = 0x0B74;
constexpr GLenum GL_DEPTH_WRITEMASK = 0x0B72;
constexpr GLenum GL_DEPTH_RANGE = 0x0B70;
constexpr GLenum GL_DEPTH_CLAMP = 0x864F;
constexpr GLenum GL_BLEND = 0x0BE2;
constexpr GLenum GL_BLEND_SRC_RGB = 0x80C9;
constexpr GLenum GL_BLEND_DST_RGB = 0x80C8;
constexpr GLenum GL_BLEND_SRC_ALPHA = 0x80CB;
constexpr GLenum GL_BLEND_DST_ALPHA = 0x80CA;
constexpr GLenum GL_BLEND_EQUATION_RGB = 0x8009;
constexpr GLenum GL_BLEND_EQUATION_ALPHA = 0x883D;
constexpr GLenum GL_CULL_FACE = 0x0B44;
constexpr GLenum GL_SCISSOR_TEST = 0x0C11;
constexpr GLenum GL_STENCIL_TEST = 0x0B90;
constexpr GLenum GL_FRAMEBUFFER_SRGB = 0x8DB9;
constexpr GLenum GL_RASTERIZER_DISCARD = 0x8C89;
constexpr GLenum GL_POLYGON_OFFSET_FILL = 0x8037;
constexpr GLenum GL_COLOR_WRITEMASK = 0x0C23;
constexpr GLenum GL_POLYGON_MODE = 0x0B40;
constexpr GLenum GL_FILL = 0x1B02;
constexpr GLenum GL_FRONT_AND_BACK = 0x0408;
constexpr GLenum GL_ACTIVE_TEXTURE = 0x84E0;
constexpr GLenum GL_TEXTURE_BINDING_2D = 0x8069;
constexpr GLenum GL_SAMPLER_BINDING = 0x8919;
constexpr GLenum GL_SHADER_STORAGE_BUFFER_BINDING = 0x90D3;
constexpr GLenum GL_SHADER_STORAGE_BUFFER_START = 0x90D4;
constexpr GLenum GL_SHADER_STORAGE_BUFFER_SIZE = 0x90D5;
constexpr GLenum GL_UNIFORM_BUFFER_BINDING = 0x8A28;
constexpr GLenum GL_UNIFORM_BUFFER_START = 0x8A29;
constexpr GLenum GL_UNIFORM_BUFFER_SIZE = 0x8A2A;
constexpr GLenum GL_PIXEL_PACK_BUFFER = 0x88EB;
constexpr GLenum GL_PIXEL_PACK_BUFFER_BINDING = 0x88ED;
constexpr GLenum GL_PACK_ALIGNMENT = 0x0D05;
constexpr GLenum GL_PACK_ROW_LENGTH = 0x0D02;
constexpr GLenum GL_PACK_SKIP_ROWS = 0x0D03;
constexpr GLenum GL_PACK_SKIP_PIXELS = 0x0D04;
constexpr GLenum GL_LEQUAL = 0x0203;
constexpr GLenum GL_LESS = 0x0201;
constexpr GLenum GL_ALWAYS = 0x0207;
constexpr GLenum GL_ZERO = 0;
constexpr GLenum GL_ONE = 1;
constexpr GLenum GL_FUNC_ADD = 0x8006;
constexpr GLenum GL_GREATER = 0x0204;
constexpr GLenum GL_SRC_COLOR = 0x0300;
constexpr GLenum GL_CLIP_ORIGIN = 0x935C;
constexpr GLenum GL_CLIP_DEPTH_MODE = 0x935D;
constexpr GLenum GL_LOWER_LEFT = 0x8CA1;
constexpr GLenum GL_UPPER_LEFT = 0x8CA2;
constexpr GLenum GL_NEGATIVE_ONE_TO_ONE = 0x935E;
constexpr GLenum GL_COLOR = 0x1800;
constexpr GLenum GL_DEPTH = 0x1801;
constexpr GLenum GL_FALSE = 0;
constexpr GLenum GL_TRUE = 1;

// Every entry point the renderer calls that the compute table lacks, loaded per context.
#define SW_GL_DRAW_FUNCTIONS(X)                                                                    \
  X(void, GenVertexArrays, (GLsizei n, GLuint * arrays))                                           \
  X(void, DeleteVertexArrays, (GLsizei n, const GLuint* arrays))                                   \
  X(void, BindVertexArray, (GLuint array))                                                         \
  X(void, GenFramebuffers, (GLsizei n, GLuint * framebuffers))                                     \
  X(void, DeleteFramebuffers, (GLsizei n, const GLuint* framebuffers))                             \
  X(void, BindFramebuffer, (GLenum target, GLuint framebuffer))                                    \
  X(void, FramebufferTexture2D, (GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level)) \
  X(void, FramebufferRenderbuffer, (GLenum target, GLenum attachment, GLenum rbtarget, GLuint renderbuffer)) \
  X(GLenum, CheckFramebufferStatus, (GLenum target))                                               \
  X(void, DrawBuffers, (GLsizei n, const GLenum* bufs))                                            \
  X(void, ReadBuffer, (GLenum src))                                                                \
  X(void, GenRenderbuffers, (GLsizei n, GLuint * renderbuffers))                                   \
  X(void, DeleteRenderbuffers, (GLsizei n, const GLuint* renderbuffers))                           \
  X(void, BindRenderbuffer, (GLenum target, GLuint renderbuffer))                                  \
  X(void, RenderbufferStorage, (GLenum target, GLenum internalformat, GLsizei width, GLsizei height)) \
  X(void, GenTextures, (GLsizei n, GLuint * textures))                                             \
  X(void, DeleteTextures, (GLsizei n, const GLuint* textures))                                     \
  X(void, BindTexture, (GLenum target, GLuint texture))                                            \
  X(void, TexImage2D, (GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, \
                       GLint border, GLenum format, GLenum type, const void* pixels))              \
  X(void, TexParameteri, (GLenum target, GLenum pname, GLint param))                               \
  X(void, ActiveTexture, (GLenum texture))                                                         \
  X(void, BindSampler, (GLuint unit, GLuint sampler))                                              \
  X(void, DrawArrays, (GLenum mode, GLint first, GLsizei count))                                   \
  X(void, DrawArraysInstanced, (GLenum mode, GLint first, GLsizei count, GLsizei instancecount))   \
  X(void, Viewport, (GLint x, GLint y, GLsizei width, GLsizei height))                             \
  X(void, Enable, (GLenum cap))                                                                    \
  X(void, Disable, (GLenum cap))                                                                   \
  X(GLboolean, IsEnabled, (GLenum cap))                                                            \
  X(void, DepthFunc, (GLenum func))                                                                \
  X(void, DepthMask, (GLboolean flag))                                                             \
  X(void, DepthRange, (GLdouble n, GLdouble f))                                                    \
  X(void, ColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a))                         \
  X(void, BlendFuncSeparate, (GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha))     \
  X(void, BlendEquationSeparate, (GLenum modeRGB, GLenum modeAlpha))                               \
  X(void, PolygonMode, (GLenum face, GLenum mode))                                                 \
  X(void, ClearBufferfv, (GLenum buffer, GLint drawbuffer, const GLfloat* value))                  \
  X(void, ReadPixels, (GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, void* pixels)) \
  X(void, PixelStorei, (GLenum pname, GLint param))                                                \
  X(void, Uniform1i, (GLint location, GLint v0))                                                   \
  X(void, Uniform1f, (GLint location, GLfloat v0))                                                 \
  X(void, Uniform2i, (GLint location, GLint v0, GLint v1))                                         \
  X(void, Uniform3f, (GLint location, GLfloat v0, GLfloat v1, GLfloat v2))                         \
  X(void, Uniform4f, (GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3))             \
  X(void, UniformMatrix4fv, (GLint location, GLsizei count, GLboolean transpose, const GLfloat* value)) \
  X(void, GetFloatv, (GLenum pname, GLfloat * data))                                               \
  X(void, GetBooleanv, (GLenum pname, GLboolean * data))                                           \
  X(void, GetInteger64i_v, (GLenum target, GLuint index, GLint64 * data))                          \
  X(void, GenSamplers, (GLsizei n, GLuint * samplers))                                             \
  X(void, DeleteSamplers, (GLsizei n, const GLuint* samplers))                                     \
  X(void, SamplerParameteri, (GLuint sampler, GLenum pname, GLint param))                          \
  X(GLboolean, IsTexture, (GLuint texture))

#define SW_GL_DECLARE_DRAW_POINTER(ret, name, args) ret(SW_GL_APIENTRY* name) args = nullptr;

// The loaded drawing entry points: draw.DrawArrays(...) calls glDrawArrays of the current context.
struct GlDrawFunctions {
  SW_GL_DRAW_FUNCTIONS(SW_GL_DECLARE_DRAW_POINTER)
  // OpenGL 4.5 (glClipControl): loaded apart, null where the context is older.
  void(SW_GL_APIENTRY* ClipControl)(GLenum origin, GLenum depth) = nullptr;
};

#undef SW_GL_DECLARE_DRAW_POINTER

using GlProcLoader = void* (*)(const char* name);

// Loads both tables (the compute one of gl_api.h and the drawing one) through getProc. False with
// *missing naming every entry point that did not resolve.
bool loadGlTables(GlProcLoader getProc, GlFunctions* gl, GlDrawFunctions* draw, std::string* missing);

}  // namespace sw::gl
