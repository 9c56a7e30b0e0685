// How add_sand_box fills a box (World::addBox): a seeded random packing of grains at the simple
// cubic lattice's count, or that lattice itself.
#pragma once

#include <cstdint>
#include <vector>

#include "core/world.h"

namespace sw {

/// The centres of dims[0] x dims[1] x dims[2] grains of radius R in the box from lo that the lattice
/// of spacing 2R fills (each centre at least R inside it), in a random packing: the lattice's sites
/// moved by up to R on each axis, then pushed apart until no two overlap by more than 1e-3 R (a
/// Jacobi relaxation on a grid, so the result does not depend on the order of the pairs). The same
/// count as the lattice, at its packing fraction (0.52, below random loose packing), so it needs no
/// compression; only the columns and rows are gone. Appends x, y, z per grain to out.
void randomPacking(const float lo[3], const uint32_t dims[3], float R, Pcg32& rng, std::vector<float>& out);

}  // namespace sw
