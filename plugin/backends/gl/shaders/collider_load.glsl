// Collider loads (the cpu backend's CpuBackend::addLoad): what a contact at x puts on the particle
// (force f, torque t about x), turned by the model into what it puts on collider k (colliderLoad in
// model/walls.glsl) and added in 64-bit fixed point (loadUnits, model/units.glsl) to collider k's
// words of the flags buffer, from SW_FLAGS_LOAD_BASE: two atomic adds per 64-bit word, the low word's
// carry passed on to the high one, so the sums are the same bits whatever order the adds come in.
// Needs the flags buffer (flags[]) and the colliders (wall_list.glsl).
void addLoadWord(uint word, uvec2 value) {
  uint old = atomicAdd(flags[word], value.x);
  uint carry = old + value.x < old ? 1u : 0u;
  atomicAdd(flags[word + 1u], value.y + carry);
}

void addLoad(uint k, vec3 x, vec3 f, vec3 t) {
  vec3 force, torque;
  colliderLoad(colliders[k], x, f, t, force, torque);
  uint base = SW_FLAGS_LOAD_BASE + k * 2u * SW_LOAD_WORDS;
  for (uint a = 0u; a < 3u; ++a) {
    addLoadWord(base + 2u * a, loadUnits(force[a]));
    addLoadWord(base + 6u + 2u * a, loadUnits(torque[a]));
  }
}
