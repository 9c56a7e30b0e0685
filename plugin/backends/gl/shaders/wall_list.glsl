// Walls as one list (the cpu backend's wall_list.h): the domain's six faces (0-5), then the
// colliders (6 on), each from the model's formulas (model/walls.glsl). Needs the colliders buffer
// at SW_BIND_COLLIDERS.
layout(std430, binding = SW_BIND_COLLIDERS) readonly buffer Colliders { Collider colliders[]; };

uint wallCount() { return SW_DOMAIN_WALLS + C.colliderCount; }

WallContact wallAt(uint w, vec3 x) {
  return w < SW_DOMAIN_WALLS ? domainWall(w, x) : colliderWall(colliders[w - SW_DOMAIN_WALLS], x);
}
