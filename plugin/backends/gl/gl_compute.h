// Compute-shader building blocks for the gl backend: programs compiled from the embedded .comp
// sources, shader storage buffers, and the exclusive prefix sum that the grid's counting sort uses.
// All of it follows GlContext's threading rule: use it on the thread where the context is current,
// and destroy it there before the context goes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "platform/gl/gl_context.h"

namespace sw::gl {

// A linked compute program; deletes itself.
class ComputeProgram {
 public:
  ComputeProgram() = default;
  ~ComputeProgram();
  ComputeProgram(ComputeProgram&& other) noexcept;
  ComputeProgram& operator=(ComputeProgram&& other) noexcept;
  ComputeProgram(const ComputeProgram&) = delete;
  ComputeProgram& operator=(const ComputeProgram&) = delete;

  // Compiles and links one compute shader from its full source (#version line included). On
  // failure returns false and sets *error to the stage that failed, `name`, and the driver's log.
  bool build(const GlFunctions& gl, const char* name, const char* source, std::string* error);

  GLuint id() const { return program_; }
  // -1 where the uniform does not exist (or was optimised away).
  GLint uniform(const char* name) const;
  void reset();

 private:
  const GlFunctions* gl_ = nullptr;
  GLuint program_ = 0;
};

// A shader storage buffer of `bytes` bytes; deletes itself.
class GlBuffer {
 public:
  GlBuffer() = default;
  ~GlBuffer();
  GlBuffer(GlBuffer&& other) noexcept;
  GlBuffer& operator=(GlBuffer&& other) noexcept;
  GlBuffer(const GlBuffer&) = delete;
  GlBuffer& operator=(const GlBuffer&) = delete;

  // (Re)allocates; `data` may be null. Contents are undefined when data is null.
  void allocate(const GlFunctions& gl, size_t bytes, const void* data = nullptr);
  void upload(size_t offset, size_t bytes, const void* data);
  // Waits for the GPU: call after a barrier that covers GL_BUFFER_UPDATE_BARRIER_BIT.
  void download(size_t offset, size_t bytes, void* data) const;
  void reset();

  GLuint id() const { return buffer_; }
  size_t size() const { return bytes_; }

 private:
  const GlFunctions* gl_ = nullptr;
  GLuint buffer_ = 0;
  size_t bytes_ = 0;
};

// Exclusive prefix sum of uint32 values, for any count: each work group scans a block of
// SW_SCAN_BLOCK_SIZE values and writes the block's total; the totals are scanned the same way, one
// level up, until one block is left; then each block adds its offset. Integer additions in a fixed
// order, so results are deterministic; sums wrap modulo 2^32 as uint32_t does on the CPU.
class GlPrefixSum {
 public:
  // Compiles the two programs; false with *error (and the compiler's log) on failure.
  bool init(const GlFunctions& gl, std::string* error);

  // out[i] = in[0] + ... + in[i-1] for i < count. `in` and `out` hold at least count uints and may
  // be the same buffer. Issues the barriers between its passes and one at the end covering shader
  // storage, buffer updates and indirect commands. count 0 does nothing.
  void scan(GLuint in, GLuint out, uint32_t count);

  // Makes the levels a scan of up to `count` values needs, so that such a scan allocates nothing
  // (a step's prepareStep). Throws std::bad_alloc.
  void reserve(uint32_t count);

  // The buffer whose first uint is the total (the sum of all `count` inputs) of the last scan,
  // valid until the next scan. For count 0 it returns buffer 0.
  GLuint totalBuffer() const { return totalBuffer_; }

 private:
  void scanLevel(GLuint in, GLuint out, uint32_t count, size_t level);
  // The blocks a level of `count` values has, and that level's block sums (made if missing).
  static uint32_t levelBlocks(uint32_t count);
  GLuint levelSums(size_t level, uint32_t blocks);
  void dispatchBlocks(const ComputeProgram& program, GLint countLoc, GLint offsetLoc, uint32_t count,
                      uint32_t blocks);

  const GlFunctions* gl_ = nullptr;
  ComputeProgram scanBlocks_;
  ComputeProgram addOffsets_;
  GLint scanCountLoc_ = -1, scanGroupOffsetLoc_ = -1;
  GLint addCountLoc_ = -1, addGroupOffsetLoc_ = -1;
  std::vector<GlBuffer> blockSums_;  // one per level, grown on demand
  GLuint totalBuffer_ = 0;
};

}  // namespace sw::gl
