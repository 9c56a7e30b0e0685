// The substep's constants in the model's layout (plugin/model/uniforms.h), filled from SimConstants
// by the core, so that the cpu passes and the gl uniform block read the same values.
#include "core/backend.h"

namespace sw {

void SimConstants::refreshUniforms() {
    model::Uniforms& k = u;
    k = model::Uniforms{};
    for (int a = 0; a < 3; ++a) {
        (&k.gravity.x)[a] = gravity[a];
        (&k.domainMin.x)[a] = domainMin[a];
        (&k.domainMax.x)[a] = domainMax[a];
        (&k.gridDims.x)[a] = gridDims[a];
    }
    model::copyParams(k, p);
    k.R = R;
    k.h = h;
    k.h2 = kernels.h2;
    k.dt = dt;
    k.cellSize = cellSize;
    k.grainMass = grainMass;
    k.fluidMass = fluidMass;
    k.grainVolume = grainVolume;
    k.fluidRadius = fluidRadius;
    k.poly6Coef = kernels.poly6Coef;
    k.spikyGradCoef = kernels.spikyGradCoef;
    k.viscLapCoef = kernels.viscLapCoef;
    k.model = uint32_t(model);
    k.colliderCount = colliderCount;
    k.maxContacts = maxContacts;
}

model::Collider toModelCollider(const ColliderShape& s) {
    model::Collider g{};
    g.position = model::vec4(s.position.x(), s.position.y(), s.position.z(), float(s.shape));
    g.rotation = model::vec4(s.rotation.x(), s.rotation.y(), s.rotation.z(), s.rotation.w());
    g.halfExtents = model::vec4(s.halfExtents.x(), s.halfExtents.y(), s.halfExtents.z(), s.radius);
    g.linearVelocity = model::vec4(s.linearVelocity.x(), s.linearVelocity.y(), s.linearVelocity.z(), s.halfHeight);
    g.angularVelocity = model::vec4(s.angularVelocity.x(), s.angularVelocity.y(), s.angularVelocity.z(), 0.0f);
    return g;
}

}  // namespace sw
