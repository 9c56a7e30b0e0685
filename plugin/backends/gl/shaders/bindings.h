// SSBO binding points and work-group sizes, shared by the C++ host code and every GLSL shader:
// the embedding step prepends this file to each .comp source, and the C++ includes it. Only
// #define lines and comments, so that it is valid as C++ and as GLSL.
#ifndef SW_GL_BINDINGS_H
#define SW_GL_BINDINGS_H

// Prefix sum (scan_blocks.comp, scan_add_offsets.comp): each work group scans one block of
// SW_SCAN_BLOCK_SIZE values, two per invocation.
#define SW_SCAN_WG_SIZE 256
#define SW_SCAN_BLOCK_SIZE 512
#define SW_BIND_SCAN_IN 0          // uint[count] values to scan (may be the output buffer)
#define SW_BIND_SCAN_OUT 1         // uint[count] exclusive prefix sums
#define SW_BIND_SCAN_BLOCK_SUMS 2  // uint[blocks] each block's total; scanned in place one level up

#endif
