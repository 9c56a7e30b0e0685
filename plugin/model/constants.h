// Capacities and markers that the cpu passes, the gl host code and the shaders must agree on, in
// one place. Only #define lines and comments, so that it is valid as C++ and as GLSL: the shaders
// get it prepended (plugin/embed_shaders.cmake), C++ includes it.
#ifndef SW_MODEL_CONSTANTS_H
#define SW_MODEL_CONSTANTS_H

#define SW_MAX_LISTED 64           // neighbour list slots per particle; more neighbours: scan the cells
#define SW_MAX_PER_CELL 64u        // a neighbour search sees the first this many particles of a cell, in grid order; more: SW_FLAG_CROWDED_CELL
#define SW_MAX_CONTACTS_PER_GRAIN 64u  // the most contact history slots swWorldDef.maxContactsPerGrain may ask for
#define SW_NO_CONTACT 0xFFFFFFFFu  // static model contact slot key: end of the grain's list
#define SW_WALL_KEY 0xFFFF0000u    // + wall index: the key of a contact with a wall
#define SW_DOMAIN_WALLS 6u         // walls 0-5 are the domain's faces (-x, +x, -y, +y, -z, +z), 6 on the colliders
#define SW_WATER_UNITS 16777216u   // water is counted in integer units of 1 / SW_WATER_UNITS wetness
#define SW_WALL_LATTICE_SHARE 0.88993f  // a wall's fluid density, over the half-space integral's (sph.glsl, h = 2R)
#define SW_LOAD_UNITS 16777216.0   // collider loads are summed in integer units of 1 / SW_LOAD_UNITS N (N m)
#define SW_LOAD_WORDS 6u           // per collider: force x, y, z, torque x, y, z (64-bit each)

#endif
