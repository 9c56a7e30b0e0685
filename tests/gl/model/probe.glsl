// Every formula of the model on one case's inputs (probe_types.glsl). Compiled as C++ (a member of
// a struct deriving from sw::model::Physics) and as GLSL (probe.comp), so the test compares what
// the same source gives on the two sides.
ProbeOut probe(ProbeIn p) {
  ProbeOut o;
  vec3 d = xyz(p.v[0]);
  float r = length(d);
  vec3 va = xyz(p.v[1]), vb = xyz(p.v[2]);
  float wi = p.v[0].w, wj = p.v[1].w, touch = p.v[2].w;
  vec3 n = contactNormal(d, r, p.u.y, p.u.z);
  o.o[0] = vec4(grainPairForce(d, r, va - vb, wi, wj, touch, p.u.y, p.u.z), poly6(r * r));
  o.o[1] = vec4(grainWallForce(p.v[3].x, n, va - vb, p.v[3].y, wi), spikyGradScale(r));
  o.o[2] = vec4(couplingOnFluid(d, r, va, vb, p.v[3].z, p.v[3].w), viscLaplacian(r));
  vec3 f = xyz(p.v[5]);
  addFluidPairForce(f, d, r, p.v[4].x, p.v[4].y, va, p.v[4].z, p.v[4].w, vb);
  o.o[3] = vec4(f, fluidPressure(p.v[4].x));
  float cohesion = cohesionStrength(wi, wj);
  vec3 spring = xyz(p.v[6]), roll = xyz(p.v[7]);
  vec3 force = vec3(0.0f), torque = vec3(0.0f);
  staticContact(n, p.v[5].w, va, 100.0f * vb, grainRadius(wi), vb, 100.0f * va, p.v[6].w, wi + wj, 0.5f * (wi + wj),
                cohesion, 0.5f * grainInertia(), spring, roll, force, torque);
  o.o[4] = vec4(force, cohesion);
  o.o[5] = vec4(torque, grainRadius(wj));
  o.o[6] = vec4(spring, 0.0f);
  o.o[7] = vec4(roll, 0.0f);
  vec3 x = xyz(p.v[7]) * 10.0f + vec3(0.5f);  // a point in the domain, near the collider
  WallContact s = colliderWall(p.col, x);
  o.o[8] = vec4(s.normal, s.distance);
  o.o[9] = vec4(s.velocity, bridgePull(cohesion, r, touch, n).y);
  WallContact face = domainWall(p.u.y % SW_DOMAIN_WALLS, x);
  o.o[10] = vec4(face.normal, face.distance);
  bool clamped = false;
  vec3 v = stepVelocity(va, xyz(p.v[5]) * 5.0e5f, clamped);
  vec3 xx = x;
  fluidWallResponse(s, xx, v);
  o.o[11] = vec4(v, clamped ? 1.0f : 0.0f);
  o.o[12] = vec4(clampToDomain(xx * 1.5f - vec3(0.25f)), fromWaterUnits(p.u.z));
  o.o[13] = vec4(grainAcceleration(force), float(spreadRate()));
  float wallGap = 2.5f * p.v[3].x;  // 0 to 1.25 h: inside the wall's reach and beyond it
  o.o[17] = vec4(wallPressureForce(wallGap, n, p.v[4].x, p.v[4].y), wallDensity(wallGap));
  o.o[18] = vec4(wallKernelShare(wallGap), wallKernelGradient(wallGap), 0.0f, 0.0f);
  uint th = toWaterUnits(C.w_threshold);
  // Half the cases fit in the room (taken whole), half overflow it (a 64-bit total, divided).
  u64v total = p.u.y % 2u == 0u ? u64(p.u.w >> 1u) : add64(mul32(p.u.z, p.u.w >> 8u), u64(p.u.w));
  o.u[0] = uvec4(toWaterUnits(wi), waterRole(p.u.y % 2u == 1u, 1u + p.u.x % 2u, p.u.z >> 6u, th),
                 spreadGive(th + (p.u.w >> 4u), th, spreadRate()), takenShare(p.u.z, total, p.u.w));
  uint receivers = 1u + p.u.y % 7u;
  o.u[1] = uvec4(offerShare(p.u.z, receivers), offerRest(p.u.z, receivers), waterRoom(p.u.z >> 6u, p.u.w >> 6u),
                 offerTo(p.u.z, p.u.w, p.u.x, p.u.y % 2u));
  o.u[2] = uvec4(axisCell(x.x, C.domainMin.x, C.cellSize, C.gridDims.x),
                 cellIndex(p.u.x % 7u, p.u.y % 5u, p.u.z % 3u, 7u, 5u), grainState(wi), low32(total));
  // Colliders at speed: the projection out of a wall (either way along the normal), its impulse,
  // and what a contact puts on the collider; loads in 64-bit fixed point, negative and clamped too.
  vec3 px = x, pv = va;
  vec3 dv = projectOutOfWall(s, grainClearance(grainRadius(wi)), px, pv);
  o.o[14] = vec4(px, grainClearance(grainRadius(wj)));
  o.o[15] = vec4(pv, impulseForce(dv, C.grainMass).x);
  vec3 loadForce, loadTorque;
  colliderLoad(p.col, x, force, torque, loadForce, loadTorque);
  o.o[16] = vec4(loadTorque, loadForce.y);
  u64v a = loadUnits(p.v[4].y), b = loadUnits(-p.v[4].w), c = loadUnits(p.v[5].x), e = loadUnits(1.0e13f * p.v[0].x);
  o.u[3] = uvec4(low32(a), high32(a), low32(b), high32(b));
  o.u[4] = uvec4(low32(c), high32(c), low32(e), high32(e));
  o.o[19] = vec4(coincidentDirection(p.u.y, p.u.z), 0.0f);
  o.o[20] = vec4(coincidentPressureForce(p.v[4].x, p.v[4].y, p.v[4].z, p.v[4].w, p.u.y, p.u.z), 0.0f);
  // Non-finite numbers (the bits of NaN, infinity, the largest float) are told from finite ones the
  // same way on both sides (integrate's guard), and a NaN load counts nothing.
  float nan = uintBitsToFloat(0x7fc00000u), inf = uintBitsToFloat(0x7f800000u), big = uintBitsToFloat(0x7f7fffffu);
  vec3 probeV = p.u.y % 4u == 0u ? vec3(va.x, nan, va.z) : (p.u.y % 4u == 1u ? vec3(-inf, va.y, va.z) : va);
  if (p.u.y % 4u == 3u) probeV.z = big;
  bool capped = false;
  u64v nanLoad = loadUnits(nan);
  o.u[5] = uvec4(isFinite3(probeV) ? 1u : 0u, isFinite3(capSpeed(probeV * 1.0e30f, capped)) ? 1u : 0u,
                 low32(nanLoad) | high32(nanLoad), capped ? 1u : 0u);
  return o;
}
