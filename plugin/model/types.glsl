// The model's structs, as the shaders' storage buffers hold them and as C++ declares them (the same
// text): a collider in the substep's layout, and a point's contact with a wall.

// One solid surface during a substep. The shape, radius and half height ride in the w components.
struct Collider {
  vec4 position;         // xyz, w: shape (swShape as float)
  vec4 rotation;         // quaternion x, y, z, w
  vec4 halfExtents;      // xyz (box), w: radius (sphere, capsule)
  vec4 linearVelocity;   // xyz, w: halfHeight (capsule)
  vec4 angularVelocity;  // xyz about position, w unused
};

// Where a point stands to a wall: signed distance (> 0 outside the solid), the outward unit normal
// and the wall's velocity at the point.
struct WallContact {
  float distance;
  vec3 normal;
  vec3 velocity;
};
