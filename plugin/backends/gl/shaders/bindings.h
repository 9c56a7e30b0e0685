// SSBO binding points and work-group sizes, shared by the C++ host code and every GLSL shader:
// the embedding step prepends this file to each .comp source (after plugin/model/constants.h, which
// holds the capacities and markers the cpu backend shares too), and the C++ includes it. Only
// #define lines and comments, so that it is valid as C++ and as GLSL.
#ifndef SW_GL_BINDINGS_H
#define SW_GL_BINDINGS_H

// Prefix sum (scan_blocks.comp, scan_add_offsets.comp): each work group scans one block of
// SW_SCAN_BLOCK_SIZE values, SW_SCAN_PER_INVOCATION consecutive ones per invocation (few
// invocations and few barriers per value: a software rasteriser runs each barrier as a switch
// between all of a group's invocations, and with two values per invocation in groups of 256 the
// grid's scan was most of a small world's substep on llvmpipe).
#define SW_SCAN_WG_SIZE 64
#define SW_SCAN_PER_INVOCATION 16
#define SW_SCAN_BLOCK_SIZE 1024
#define SW_BIND_SCAN_IN 0          // uint[count] values to scan (may be the output buffer)
#define SW_BIND_SCAN_OUT 1         // uint[count] exclusive prefix sums
#define SW_BIND_SCAN_BLOCK_SUMS 2  // uint[blocks] each block's total; scanned in place one level up

// The simulation passes (every other .comp): one invocation per particle (or per cell), work
// groups of SW_WG_SIZE, dispatched as a 2D grid of groups when there are more than 65535.
#define SW_WG_SIZE 128
#define SW_NBR_STRIDE 65           // uints per particle in the list buffer: count, then SW_MAX_LISTED slots
#define SW_LIST_PARTIAL 0x80000000u  // set in a list's count: it met a crowded cell (neighbour_lists.comp)

// Uniform block with the substep's constants (sw::model::Uniforms, plugin/model/uniforms.h).
#define SW_UBO_CONSTANTS 0

// Particle state (double-buffered where buildGrid reorders it and compact removes from it):
#define SW_BIND_POS 0       // vec4: x, y, z, radius
#define SW_BIND_VEL 1       // vec4: vx, vy, vz, wetness (float mirror of the water units)
#define SW_BIND_OMEGA 2     // vec4: angular velocity, w unused
#define SW_BIND_WATER 3     // uint: water in units of 2^-24
#define SW_BIND_INFO 4      // uvec2: phase, stable id
#define SW_BIND_ACC 5       // vec4: acceleration (recomputed each substep)
#define SW_BIND_SPIN_ACC 6  // vec4: angular acceleration (static model)
#define SW_BIND_DENSITY 7   // vec2: density, pressure (fluid)
#define SW_BIND_NBR 8       // uint[n * SW_NBR_STRIDE]: neighbour count, then up to 64 indices
#define SW_BIND_CELL_START 9  // uint[cells + 1]: first particle of each cell, in sorted order
#define SW_BIND_COLLIDERS 10  // Collider[colliderCount] (plugin/model/types.glsl)
#define SW_BIND_FLAGS 11      // uint[4]: swFlags raised by the passes (atomicOr), spare; then the colliders' loads
#define SW_FLAGS_LOAD_BASE 4u // collider k's loads: 2 * SW_LOAD_WORDS uints from here + 2 * SW_LOAD_WORDS * k (64-bit lo, hi)
// Static model contact slots, maxContacts per grain: history (sorted copy from the last substep)
// and current (written by the forces pass). uvec4: xyz the spring's float bits, w the partner key.
#define SW_BIND_HIST_XI 12
#define SW_BIND_HIST_ROLL 13
#define SW_BIND_CUR_XI 14
#define SW_BIND_CUR_ROLL 15

// Grid build (grid.comp) and reordering (move.comp): the second state set is bound at
// SW_BIND_*_OUT; compaction uses the same bindings.
#define SW_BIND_CELL 5         // uint: cell of each particle (grid.comp only)
#define SW_BIND_CELL_LOCAL 6   // uint: atomic arrival slot within the cell (unordered)
#define SW_BIND_PERM 7         // uint: sorted slot -> old index (stable)
#define SW_BIND_PERM_RAW 8     // uint: unordered perm, from the arrival slots
#define SW_BIND_POS_OUT 5
#define SW_BIND_VEL_OUT 6
#define SW_BIND_OMEGA_OUT 7
#define SW_BIND_WATER_OUT 8
#define SW_BIND_INFO_OUT 10
#define SW_BIND_ORDER 11       // uint: reorder: sorted slot -> old index; compact: destination
#define SW_BIND_KEEP 9         // uint: compact: 1 for particles that stay

// Water transfer (transfer.comp).
#define SW_BIND_ROLE 5          // uint: 0 none, 1 receiver, 2 giver
#define SW_BIND_OFFER 6         // uvec4: receivers counted, first receiver, share, remainder
#define SW_BIND_OFFERED 7       // uvec4: total offered to a receiver (64-bit lo, hi), room, spare
#define SW_BIND_KEEP_T 10       // uint: 1 for particles that stay (absorbed fluid: 0)

// Reduction (reduce.comp): per work group, SW_REDUCE_WORDS uints.
#define SW_BIND_PARTIALS 5
#define SW_REDUCE_WORDS 13  // the last word of group 0's row: the flags

#endif
