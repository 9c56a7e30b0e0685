#include "backends/cpu/cpu_backend.h"

#include "core/collider_geometry.h"

#include <algorithm>
#include <cmath>

namespace sw {
namespace {

inline Vec3 v3(const F4& a) { return Vec3(a.x, a.y, a.z); }
inline void store(F4& a, const Vec3& v) { a.x = v.x(); a.y = v.y(); a.z = v.z(); }

inline uint32_t axisCell(float x, float lo, float h, uint32_t n) {
    float f = (x - lo) / h;
    f = f > 0.0f ? f : 0.0f;  // NaN lands in cell 0
    f = f < float(n - 1) ? f : float(n - 1);
    return uint32_t(f);
}

// Force on a fluid particle from a grain (paper eqs. 9 and 10); the grain receives the negative.
// x_fg = x_fluid - x_grain.
inline Vec3 couplingOnFluid(const SimConstants& c, const Vec3& x_fg, float r, const Vec3& v_f, const Vec3& v_g,
                            float p_f, float V_f) {
    const float gs = c.kernels.spikyGradScale(r);
    const float lap = c.kernels.viscLaplacian(r);
    const float vv = V_f * c.grainVolume;
    return (-(vv * 0.25f) * (p_f + c.p.p_g) * gs) * x_fg + (c.p.mu * vv * 0.5f * lap) * (v_g - v_f);
}

// Friction of the paper's eq. 12, -F v_t/|v_t|, regularised: below the speed vReg it is linear in
// v_t, and vReg is raised so that one substep's friction impulse can at most stop the sliding
// (never reverse it), which keeps resting contacts from chattering.
inline Vec3 friction(float magnitude, const Vec3& vt, float reducedMass, const SimConstants& c) {
    if (magnitude <= 0.0f) return Vec3::Zero();
    const float vReg = std::max(c.p.v_t_reg, magnitude * c.dt / reducedMass);
    return (-magnitude / std::max(vt.norm(), vReg)) * vt;
}

// Force on grain i from grain j (paper eqs. 5, 11, 12, 13). d = x_i - x_j, vrel = v_i - v_j.
// Written so that swapping i and j gives exactly the negated force.
inline Vec3 grainPairForce(const SimConstants& c, const Vec3& d, float r, const Vec3& vrel, float wi, float wj,
                           float contact, bool iFirst) {
    const swModelParams& p = c.p;
    const Vec3 n = r > 1e-9f * c.h ? Vec3(d / r) : Vec3(iFirst ? Vec3::UnitY() : Vec3(-Vec3::UnitY()));
    const float wetFactor = 1.0f + (wi + wj);
    const float vnm = vrel.dot(n);
    const Vec3 vn = vnm * n;
    const Vec3 vt = vrel - vn;
    Vec3 f = (p.k_s * (contact - r)) * n - (p.k_d * wetFactor) * vn;
    f += friction(p.k_t * wetFactor, vt, 0.5f * c.grainMass, c);
    // Liquid bridge: two wet grains moving apart, (v_j - v_i).(x_j - x_i) > 0.
    if (wi > 0.0f && wj > 0.0f && vrel.dot(d) > 0.0f) {
        const float strength = p.k_bridge * std::max(0.0f, p.w_f - 0.5f * (wi + wj));
        f -= strength * vrel;
    }
    return f;
}

// Contact of a grain with a wall: the same spring, damper and friction with an immovable dry partner.
inline Vec3 grainWallForce(const SimConstants& c, float dist, const Vec3& n, const Vec3& vrel, float ri, float wi) {
    const swModelParams& p = c.p;
    const float wetFactor = 1.0f + wi;
    const float vnm = vrel.dot(n);
    const Vec3 vn = vnm * n;
    const Vec3 vt = vrel - vn;
    Vec3 f = (p.k_s * (ri - dist)) * n - (p.k_d * wetFactor) * vn;
    f += friction(p.k_t * wetFactor, vt, c.grainMass, c);
    return f;
}

// Calls fn(distance, normal, surfaceVelocity, wallIndex) for every wall within `reach` of x: the
// domain's six faces (index 0-5), then the colliders in order (index 6 on).
template <class Fn>
inline void forWalls(const SimConstants& c, const Vec3& x, float reach, Fn&& fn) {
    for (int a = 0; a < 3; ++a) {
        const float below = x[a] - c.domainMin[a];
        if (below < reach) { Vec3 n = Vec3::Zero(); n[a] = 1.0f; fn(below, n, Vec3::Zero(), uint32_t(2 * a)); }
        const float above = c.domainMax[a] - x[a];
        if (above < reach) { Vec3 n = Vec3::Zero(); n[a] = -1.0f; fn(above, n, Vec3::Zero(), uint32_t(2 * a + 1)); }
    }
    for (uint32_t k = 0; k < c.colliderCount; ++k) {
        const SurfaceContact s = colliderContact(c.colliders[k], x);
        if (s.distance < reach) fn(s.distance, s.normal, s.velocity, 6 + k);
    }
}

}  // namespace

constexpr uint32_t kNoContact = 0xFFFFFFFFu;
constexpr uint32_t kWallKey = 0xFFFF0000u;  // + wall index: 0-5 the domain faces, 6+ the colliders

CpuBackend::CpuBackend(uint32_t capacity, uint32_t threadCount, uint32_t maxContactsPerGrain)
    : pool_(threadCount), cap_(capacity), maxContacts_(maxContactsPerGrain) {
    pos_.resize(cap_); vel_.resize(cap_); acc_.resize(cap_); omega_.resize(cap_); spinAcc_.resize(cap_);
    const size_t slots = size_t(cap_) * maxContacts_;
    contactKey_.assign(slots, kNoContact);
    contactKeyScratch_.resize(slots);
    contactXi_.resize(slots);
    contactXiScratch_.resize(slots);
    contactRoll_.resize(slots);
    contactRollScratch_.resize(slots);
    wet_.resize(cap_); radius_.resize(cap_); density_.resize(cap_); pressure_.resize(cap_);
    phase_.resize(cap_); id_.resize(cap_);
    cell_.resize(cap_); perm_.resize(cap_);
    neighbours_.resize(size_t(cap_) * kMaxListed); neighbourCount_.resize(cap_);
    water_.resize(cap_); role_.resize(cap_); dead_.resize(cap_); recvCount_.resize(cap_);
    firstReceiver_.resize(cap_); offerShare_.resize(cap_); offerRest_.resize(cap_); offered_.resize(cap_); room_.resize(cap_);
    scratch4_.resize(cap_); scratchF_.resize(cap_); scratchB_.resize(cap_); scratchU_.resize(cap_);
}

uint32_t CpuBackend::bytesPerParticle() const {
    // Every per-particle array above, scratch included.
    return uint32_t(6 * sizeof(F4) + 5 * sizeof(float) + (11 + kMaxListed) * sizeof(uint32_t) + sizeof(uint64_t) +
                    4 * sizeof(uint8_t) + 2 * maxContacts_ * (sizeof(uint32_t) + 2 * sizeof(F4)));
}

uint64_t CpuBackend::bytesAllocated() const {
    return uint64_t(bytesPerParticle()) * cap_ + uint64_t(cellStart_.capacity() + cellCursor_.capacity()) * 4;
}

void CpuBackend::append(const NewParticles& in, const SimConstants& c) {
    const uint32_t k = in.size();
    for (uint32_t a = 0; a < k; ++a) {
        const uint32_t i = n_ + a;
        pos_[i] = F4{in.positions[3 * a], in.positions[3 * a + 1], in.positions[3 * a + 2], 0.0f};
        vel_[i] = F4{in.velocities[3 * a], in.velocities[3 * a + 1], in.velocities[3 * a + 2], 0.0f};
        acc_[i] = F4{0, 0, 0, 0};
        omega_[i] = F4{0, 0, 0, 0};
        spinAcc_[i] = F4{0, 0, 0, 0};
        std::fill_n(&contactKey_[size_t(i) * maxContacts_], maxContacts_, kNoContact);
        water_[i] = toWaterUnits(in.wetness[a]);
        wet_[i] = fromWaterUnits(water_[i]);
        phase_[i] = in.phase[a];
        id_[i] = in.ids[a];
        density_[i] = 0;
        pressure_[i] = 0;
        dead_[i] = 0;
        radius_[i] = in.phase[a] == SW_PHASE_FLUID ? c.fluidRadius : c.R - c.p.k_r * wet_[i];
    }
    n_ += k;
}

// ------------------------------------------------------------------ pass: build grid

template <class T>
void CpuBackend::permute(std::vector<T>& data, std::vector<T>& scratch) {
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t k = b; k < e; ++k) scratch[k] = data[perm_[k]];
    });
    data.swap(scratch);
}

// Moves each grain's contact slots with it (phase_ is already in the new order). Only the slots in
// use travel, plus the end marker; fluid particles have none.
void CpuBackend::permuteContacts() {
    const uint32_t K = maxContacts_;
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t k = b; k < e; ++k) {
            if (phase_[k] != SW_PHASE_SAND) continue;
            const size_t from = size_t(perm_[k]) * K, to = size_t(k) * K;
            uint32_t used = 0;
            while (used < K && contactKey_[from + used] != kNoContact) ++used;
            std::copy_n(&contactKey_[from], std::min(used + 1, K), &contactKeyScratch_[to]);
            std::copy_n(&contactXi_[from], used, &contactXiScratch_[to]);
            std::copy_n(&contactRoll_[from], used, &contactRollScratch_[to]);
        }
    });
    contactKey_.swap(contactKeyScratch_);
    contactXi_.swap(contactXiScratch_);
    contactRoll_.swap(contactRollScratch_);
}

void CpuBackend::buildGrid(const SimConstants& c) {
    const uint32_t nx = c.gridDims[0], ny = c.gridDims[1], nz = c.gridDims[2];
    const size_t cells = size_t(nx) * ny * nz;
    if (cellStart_.size() != cells + 1) {
        cellStart_.assign(cells + 1, 0);
        cellCursor_.assign(cells, 0);
    }
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i) {
            const F4& x = pos_[i];
            const uint32_t cx = axisCell(x.x, c.domainMin.x(), c.cellSize, nx);
            const uint32_t cy = axisCell(x.y, c.domainMin.y(), c.cellSize, ny);
            const uint32_t cz = axisCell(x.z, c.domainMin.z(), c.cellSize, nz);
            cell_[i] = cx + nx * (cy + ny * cz);
        }
    });
    // Counting sort, stable: count per cell, exclusive prefix sum, scatter in particle order.
    std::fill(cellStart_.begin(), cellStart_.end(), 0u);
    for (uint32_t i = 0; i < n_; ++i) ++cellStart_[cell_[i] + 1];
    for (size_t k = 0; k < cells; ++k) cellStart_[k + 1] += cellStart_[k];
    std::copy(cellStart_.begin(), cellStart_.end() - 1, cellCursor_.begin());
    for (uint32_t i = 0; i < n_; ++i) perm_[cellCursor_[cell_[i]]++] = i;
    permute(pos_, scratch4_);
    permute(vel_, scratch4_);
    permute(wet_, scratchF_);
    permute(water_, scratchU_);
    permute(radius_, scratchF_);
    permute(phase_, scratchB_);
    permute(id_, scratchU_);
    permute(cell_, scratchU_);
    if (c.model == SW_MODEL_STATIC) {
        permute(omega_, scratch4_);
        permuteContacts();
    }
    // Neighbour lists, valid until integrate moves the particles.
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i) {
            uint32_t* list = &neighbours_[size_t(i) * kMaxListed];
            uint32_t count = 0;
            scanCells(i, c, [&](uint32_t j, const Vec3&, float) {
                if (count < kMaxListed) list[count] = j;
                ++count;
            });
            neighbourCount_[i] = count;
        }
    });
}

template <class Fn>
void CpuBackend::forNeighbours(uint32_t i, const SimConstants& c, Fn&& fn) const {
    const uint32_t count = neighbourCount_[i];
    if (count > kMaxListed) {
        scanCells(i, c, fn);
        return;
    }
    const Vec3 xi = v3(pos_[i]);
    const uint32_t* list = &neighbours_[size_t(i) * kMaxListed];
    for (uint32_t k = 0; k < count; ++k) {
        const uint32_t j = list[k];
        const Vec3 d = xi - v3(pos_[j]);
        fn(j, d, d.squaredNorm());
    }
}

template <class Fn>
void CpuBackend::scanCells(uint32_t i, const SimConstants& c, Fn&& fn) const {
    const uint32_t nx = c.gridDims[0], ny = c.gridDims[1], nz = c.gridDims[2];
    const uint32_t cell = cell_[i];
    const int cx = int(cell % nx), cy = int((cell / nx) % ny), cz = int(cell / (nx * ny));
    const Vec3 xi = v3(pos_[i]);
    // The reach test runs on the padded 4-float positions (4th float always 0) in one SIMD step; it
    // is symmetric in i and j, and fn gets d and r2 from the same formula as forNeighbours.
    using Vec4Map = Eigen::Map<const Eigen::Vector4f, Eigen::Aligned16>;
    const Eigen::Vector4f xi4 = Vec4Map(&pos_[i].x);
    const float h2 = c.cellSize * c.cellSize;
    const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, int(nx) - 1);
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, int(nz) - 1); ++z)
        for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, int(ny) - 1); ++y) {
            const uint32_t row = nx * (uint32_t(y) + ny * uint32_t(z));
            const uint32_t b = cellStart_[row + uint32_t(x0)], e = cellStart_[row + uint32_t(x1) + 1];
            for (uint32_t j = b; j < e; ++j) {
                if ((xi4 - Vec4Map(&pos_[j].x)).squaredNorm() >= h2 || j == i) continue;
                const Vec3 d = xi - v3(pos_[j]);
                fn(j, d, d.squaredNorm());
            }
        }
}

// ------------------------------------------------------------------ pass: density

void CpuBackend::density(const SimConstants& c) {
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i) {
            if (phase_[i] != SW_PHASE_FLUID) continue;
            float sum = c.kernels.poly6(0.0f);
            forNeighbours(i, c, [&](uint32_t j, const Vec3&, float r2) {
                if (phase_[j] == SW_PHASE_FLUID) sum += c.kernels.poly6(r2);
            });
            const float rho = c.fluidMass * sum;
            density_[i] = rho;
            const float excess = rho - c.p.rho0;
            pressure_[i] = c.p.k * (excess >= 0.0f ? excess : c.p.tension * excess);
        }
    });
}

// ------------------------------------------------------------------ pass: forces

void CpuBackend::forces(const SimConstants& c) {
    const swModelParams& p = c.p;
    const float m2 = c.fluidMass * c.fluidMass;
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i) {
            const Vec3 xi = v3(pos_[i]), vi = v3(vel_[i]);
            Vec3 f = Vec3::Zero();
            if (phase_[i] == SW_PHASE_FLUID) {
                const float rhoI = density_[i], pI = pressure_[i];
                const float volI = c.fluidMass / rhoI;
                forNeighbours(i, c, [&](uint32_t j, const Vec3& d, float r2) {
                    const float r = std::sqrt(r2);
                    const Vec3 vj = v3(vel_[j]);
                    if (phase_[j] == SW_PHASE_FLUID) {
                        // Mueller 2003 force densities (eqs. 2, 3) times V_i: pairwise symmetric.
                        const float rr = rhoI * density_[j];
                        const float pressureCoef = -m2 * (pI + pressure_[j]) / (2.0f * rr);
                        f += (pressureCoef * c.kernels.spikyGradScale(r)) * d;
                        f += (p.mu * m2 / rr * c.kernels.viscLaplacian(r)) * (vj - vi);
                    } else {
                        f += couplingOnFluid(c, d, r, vi, vj, pI, volI);
                    }
                });
                store(acc_[i], f / c.fluidMass + c.gravity);
            } else if (c.model == SW_MODEL_STATIC) {
                grainForcesStatic(i, c);
            } else {
                const float wi = wet_[i], ri = radius_[i];
                const uint32_t idI = id_[i];
                forNeighbours(i, c, [&](uint32_t j, const Vec3& d, float r2) {
                    const Vec3 vj = v3(vel_[j]);
                    if (phase_[j] == SW_PHASE_SAND) {
                        const float contact = ri + radius_[j];
                        if (r2 < contact * contact)
                            f += grainPairForce(c, d, std::sqrt(r2), vi - vj, wi, wet_[j], contact, idI < id_[j]);
                    } else {
                        const float r = std::sqrt(r2);
                        const Vec3 dFluid = -d;
                        f -= couplingOnFluid(c, dFluid, r, vj, vi, pressure_[j], c.fluidMass / density_[j]);
                    }
                });
                forWalls(c, xi, ri, [&](float dist, const Vec3& n, const Vec3& vs, uint32_t) {
                    f += grainWallForce(c, dist, n, vi - vs, ri, wi);
                });
                store(acc_[i], f / c.grainMass + c.gravity);
            }
        }
    });
}

void CpuBackend::grainForcesStatic(uint32_t i, const SimConstants& c) {
    const swModelParams& p = c.p;
    const uint32_t K = maxContacts_;
    const Vec3 xi = v3(pos_[i]), vi = v3(vel_[i]), wi3 = v3(omega_[i]);
    const float wi = wet_[i], ri = radius_[i];
    const float inertia = 0.4f * c.grainMass * c.R * c.R;  // solid sphere, base radius
    uint32_t* keys = &contactKey_[size_t(i) * K];
    F4* springs = &contactXi_[size_t(i) * K];
    F4* rolls = &contactRoll_[size_t(i) * K];
    uint32_t oldKeys[64];
    Vec3 oldSprings[64], oldRolls[64];
    uint32_t oldCount = 0;
    for (; oldCount < K && keys[oldCount] != kNoContact; ++oldCount) {
        oldKeys[oldCount] = keys[oldCount];
        oldSprings[oldCount] = v3(springs[oldCount]);
        oldRolls[oldCount] = v3(rolls[oldCount]);
    }
    uint32_t kept = 0;
    bool overflow = false;
    auto history = [&](uint32_t key, Vec3& spring, Vec3& roll) {
        for (uint32_t k = 0; k < oldCount; ++k)
            if (oldKeys[k] == key) { spring = oldSprings[k]; roll = oldRolls[k]; return; }
        spring = roll = Vec3::Zero();
    };
    auto remember = [&](uint32_t key, const Vec3& spring, const Vec3& roll) {
        if (kept == K) { overflow = true; return; }
        keys[kept] = key;
        store(springs[kept], spring);
        store(rolls[kept], roll);
        ++kept;
    };
    // Turns a spring from the last substep onto the current contact plane, keeping its length.
    auto ontoPlane = [](Vec3 v, const Vec3& n) {
        const float len = v.norm();
        v -= v.dot(n) * n;
        const float projected = v.norm();
        if (projected > 0.0f) v *= len / projected;
        return v;
    };
    Vec3 f = Vec3::Zero(), torque = Vec3::Zero();
    // One contact: n from the partner to i, overlap > 0, partner velocity/spin/radius (rj = 0 and
    // inertia ratio for a wall), cohesion force already chosen. Written so that swapping i and j
    // negates the force and the spring exactly.
    // Overwet contacts are lubricated: friction falls by `lubrication` times how far the mean
    // wetness has passed w_threshold on the way to w_max.
    const float overwetSpan = std::max(1e-6f, p.w_max - p.w_threshold);
    auto contact = [&](uint32_t key, const Vec3& n, float overlap, const Vec3& vj, const Vec3& wj, float rj,
                       float wetSum, float meanWet, float cohesion, float reducedInertia) {
        const float wetFactor = 1.0f + wetSum;
        const float slick = 1.0f - p.lubrication * std::clamp((meanWet - p.w_threshold) / overwetSpan, 0.0f, 1.0f);
        const Vec3 vrel = vi - vj;
        const float vnm = vrel.dot(n);
        const float normal = p.k_s * overlap - p.k_d * wetFactor * vnm;  // repulsive > 0
        Vec3 force = (normal - cohesion) * n;
        // Relative velocity of the touching surface points, spin included.
        const Vec3 vc = vrel - (ri * wi3 + rj * wj).cross(n);
        const Vec3 vt = vc - vc.dot(n) * n;
        Vec3 spring, roll;
        history(key, spring, roll);
        spring = ontoPlane(spring, n) + vt * c.dt;
        Vec3 ft = -p.k_st * spring - (p.k_d * wetFactor) * vt;
        const float limit = p.mu_s * slick * (std::max(0.0f, normal) + cohesion);
        const float ftn = ft.norm();
        if (ftn > limit) {  // sliding: the force sits on the Coulomb limit, the spring follows it
            ft *= limit / ftn;
            spring = p.k_st > 0.0f ? Vec3(-ft / p.k_st) : Vec3::Zero();
        }
        force += ft;
        torque += (-ri * n).cross(ft);
        // Rolling resistance (elastic-plastic spring-dashpot, Ai et al. 2011): a rolling spring on the
        // relative rolling angle, stiffness 2.25 k_s mu_r^2 r_eff^2, capped at mu_r r_eff (|F_n| + F_c).
        if (p.mu_r > 0.0f) {
            const float rEff = rj > 0.0f ? ri * rj / (ri + rj) : ri;
            Vec3 spin = wi3 - wj;
            spin -= spin.dot(n) * n;  // rolling only; twisting is left free
            roll = ontoPlane(roll, n) + spin * c.dt;
            const float kRoll = 2.25f * p.k_s * p.mu_r * p.mu_r * rEff * rEff;
            const float damping = 2.0f * 0.3f * std::sqrt(reducedInertia * kRoll);
            Vec3 moment = -kRoll * roll - damping * spin;
            const float cap = p.mu_r * slick * rEff * (std::max(0.0f, normal) + cohesion);
            const float mn = moment.norm();
            if (mn > cap) {
                moment *= cap / mn;
                roll = -moment / kRoll;
            }
            torque += moment;
        } else {
            roll = Vec3::Zero();
        }
        remember(key, spring, roll);
        f += force;
    };
    // Capillary cohesion: strongest at mean wetness w_c, none for dry pairs or at w_f and above.
    auto cohesionStrength = [&](float wj) -> float {
        if (!(wi > 0.0f && wj > 0.0f) || p.k_c <= 0.0f) return 0.0f;
        const float mean = 0.5f * (wi + wj);
        if (mean >= p.w_f) return 0.0f;
        const float rise = std::min(1.0f, mean / p.w_c);
        const float fall = mean <= p.w_c ? 1.0f : (p.w_f - mean) / (p.w_f - p.w_c);
        return p.k_c * rise * fall;
    };
    forNeighbours(i, c, [&](uint32_t j, const Vec3& d, float r2) {
        const Vec3 vj = v3(vel_[j]);
        if (phase_[j] == SW_PHASE_FLUID) {
            if (r2 < c.kernels.h2) {
                const float r = std::sqrt(r2);
                f -= couplingOnFluid(c, -d, r, vj, vi, pressure_[j], c.fluidMass / density_[j]);
            }
            return;
        }
        const float rj = radius_[j], touch = ri + rj;
        const float wj = wet_[j];
        const float reach = touch + p.d_rupture;
        if (!(r2 < reach * reach)) return;
        const float r = std::sqrt(r2);
        const Vec3 n = r > 1e-9f * c.h ? Vec3(d / r) : Vec3(id_[i] < id_[j] ? Vec3::UnitY() : Vec3(-Vec3::UnitY()));
        const float strength = cohesionStrength(wj);
        if (r < touch) {
            contact(id_[j], n, touch - r, vj, v3(omega_[j]), rj, wi + wj, 0.5f * (wi + wj), strength, 0.5f * inertia);
        } else if (strength > 0.0f && p.d_rupture > 0.0f) {  // a liquid bridge across the gap
            f -= (strength * (1.0f - (r - touch) / p.d_rupture)) * n;
        }
    });
    forWalls(c, xi, ri, [&](float dist, const Vec3& n, const Vec3& vs, uint32_t wall) {
        contact(kWallKey + wall, n, ri - dist, vs, Vec3::Zero(), 0.0f, wi, wi, 0.0f, inertia);
    });
    for (uint32_t k = kept; k < K; ++k) keys[k] = kNoContact;
    if (overflow) flags_.fetch_or(SW_FLAG_CONTACT_CAPACITY, std::memory_order_relaxed);
    store(acc_[i], f / c.grainMass + c.gravity);
    store(spinAcc_[i], torque / inertia);
}

// ------------------------------------------------------------------ wetness transfer

// One transfer of water from givers to receivers as three gathers (paper section 5), in integer
// water units so that what receivers gain is exactly what givers lose:
//  count:  each giver counts the receivers it pairs with and splits what it gives among them;
//          the remainder of the division goes to its first receiver.
//  gather: each receiver sums its offers; if they would overflow w_max it takes the same fraction
//          of every offer (rounded down) and fills up to at most w_max.
//  settle: each giver recomputes what each receiver took and loses exactly that.
template <class IsGiver, class IsPair, class GiveUnits>
void CpuBackend::transferWater(const SimConstants& c, IsGiver&& isGiver, IsPair&& isPair, GiveUnits&& giveUnits) {
    const uint32_t thUnits = toWaterUnits(c.p.w_threshold), maxUnits = toWaterUnits(c.p.w_max);
    std::atomic<uint32_t> roles{0};
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        uint32_t seen = 0;
        for (uint32_t i = b; i < e; ++i) {
            // Receivers: dry or wet grains, below the threshold at the start of the transfer.
            uint8_t r = kNone;
            if (phase_[i] == SW_PHASE_SAND && water_[i] < thUnits) r = kReceiver;
            else if (isGiver(i)) r = kGiver;
            role_[i] = r;
            recvCount_[i] = 0;
            seen |= 1u << r;
        }
        roles.fetch_or(seen, std::memory_order_relaxed);
    });
    const uint32_t both = (1u << kReceiver) | (1u << kGiver);
    if ((roles.load() & both) != both) return;
    auto offer = [&](uint32_t giver, uint32_t receiver) -> uint64_t {
        return uint64_t(offerShare_[giver]) + (firstReceiver_[giver] == receiver ? offerRest_[giver] : 0u);
    };
    auto taken = [&](uint64_t offered, uint32_t receiver) -> uint64_t {
        const uint64_t total = offered_[receiver];
        return total <= room_[receiver] ? offered : offered * room_[receiver] / total;
    };
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {  // count
        for (uint32_t i = b; i < e; ++i) {
            if (role_[i] != kGiver) continue;
            uint32_t count = 0, first = 0;
            forNeighbours(i, c, [&](uint32_t j, const Vec3&, float r2) {
                if (role_[j] != kReceiver || !isPair(i, j, r2)) return;
                if (count++ == 0) first = j;
            });
            if (count == 0) continue;
            const uint32_t give = std::min(water_[i], giveUnits(i));
            recvCount_[i] = count;
            firstReceiver_[i] = first;
            offerShare_[i] = give / count;
            offerRest_[i] = give - offerShare_[i] * count;
        }
    });
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {  // gather
        for (uint32_t j = b; j < e; ++j) {
            if (role_[j] != kReceiver) continue;
            uint64_t total = 0;
            forNeighbours(j, c, [&](uint32_t i, const Vec3&, float r2) {
                if (role_[i] == kGiver && recvCount_[i] && isPair(i, j, r2)) total += offer(i, j);
            });
            const uint32_t room = maxUnits - std::min(maxUnits, water_[j]);
            offered_[j] = total;
            room_[j] = room;
            if (total == 0) continue;
            uint64_t gain = total;
            if (total > room) {
                gain = 0;
                forNeighbours(j, c, [&](uint32_t i, const Vec3&, float r2) {
                    if (role_[i] == kGiver && recvCount_[i] && isPair(i, j, r2)) gain += taken(offer(i, j), j);
                });
            }
            setWater(j, water_[j] + uint32_t(gain));
        }
    });
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {  // settle
        for (uint32_t i = b; i < e; ++i) {
            if (role_[i] != kGiver || recvCount_[i] == 0) continue;
            uint64_t lost = 0;
            forNeighbours(i, c, [&](uint32_t j, const Vec3&, float r2) {
                if (role_[j] == kReceiver && isPair(i, j, r2)) lost += taken(offer(i, j), j);
            });
            setWater(i, water_[i] - uint32_t(lost));
        }
    });
}

// ------------------------------------------------------------------ pass: absorb

// A fluid particle gives all its water to the dry or wet grains within h; once it has none left it
// is absorbed (removed by compact).
void CpuBackend::absorb(const SimConstants& c) {
    const float h2 = c.kernels.h2;
    transferWater(
        c, [&](uint32_t i) { return phase_[i] == SW_PHASE_FLUID && water_[i] > 0; },
        [&](uint32_t, uint32_t, float r2) { return r2 < h2; }, [&](uint32_t i) { return water_[i]; });
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i)
            if (phase_[i] == SW_PHASE_FLUID && water_[i] == 0) dead_[i] = 1;
    });
}

// ------------------------------------------------------------------ pass: spread

// An overwet grain gives k_p (w - w_threshold) dt (eq. 14) to the dry or wet grains it touches; an
// excess too small to split (under one unit after the rate) is given whole, so none stays stuck.
void CpuBackend::spread(const SimConstants& c) {
    const double rate = std::min(1.0, double(c.p.k_p) * double(c.dt));
    if (rate <= 0.0) return;
    const uint32_t thUnits = toWaterUnits(c.p.w_threshold);
    transferWater(
        c, [&](uint32_t i) { return phase_[i] == SW_PHASE_SAND && water_[i] > thUnits; },
        [&](uint32_t i, uint32_t j, float r2) {
            const float contact = radius_[i] + radius_[j];
            return r2 < contact * contact;
        },
        [&](uint32_t i) {
            const uint32_t excess = water_[i] - thUnits;
            const uint32_t part = uint32_t(rate * double(excess));
            return part ? part : excess;
        });
}

// ------------------------------------------------------------------ pass: integrate

void CpuBackend::integrate(const SimConstants& c) {
    const float dt = c.dt, vmax = c.p.max_speed;
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        bool clamped = false;
        for (uint32_t i = b; i < e; ++i) {
            Vec3 v = v3(vel_[i]) + v3(acc_[i]) * dt;
            const float speed = v.norm();
            if (speed > vmax) {
                v *= vmax / speed;
                clamped = true;
            }
            Vec3 x = v3(pos_[i]) + v * dt;
            if (phase_[i] == SW_PHASE_FLUID) {
                // Fluid boundaries: project out of walls, remove the velocity into them.
                const float rf = c.fluidRadius;
                forWalls(c, x, rf, [&](float dist, const Vec3& n, const Vec3& vs, uint32_t) {
                    x += (rf - dist) * n;
                    const float into = (v - vs).dot(n);
                    if (into < 0.0f) v -= into * n;
                });
                radius_[i] = rf;
            } else {
                radius_[i] = c.R - c.p.k_r * wet_[i];
                if (c.model == SW_MODEL_STATIC) store(omega_[i], v3(omega_[i]) + v3(spinAcc_[i]) * dt);
            }
            for (int a = 0; a < 3; ++a) x[a] = std::clamp(x[a], c.domainMin[a], c.domainMax[a]);
            store(pos_[i], x);
            store(vel_[i], v);
        }
        if (clamped) flags_.fetch_or(SW_FLAG_SPEED_CLAMPED, std::memory_order_relaxed);
    });
}

// ------------------------------------------------------------------ pass: compact

void CpuBackend::compact(const SimConstants&) {
    uint32_t out = 0;
    for (uint32_t i = 0; i < n_; ++i) {
        if (dead_[i]) continue;
        if (out != i) {
            // Only the state that lives on; accelerations, densities and cells are recomputed.
            pos_[out] = pos_[i]; vel_[out] = vel_[i]; omega_[out] = omega_[i];
            wet_[out] = wet_[i]; water_[out] = water_[i]; radius_[out] = radius_[i];
            phase_[out] = phase_[i]; id_[out] = id_[i];
            if (phase_[i] == SW_PHASE_SAND) {  // only grains have contact slots
                const size_t from = size_t(i) * maxContacts_, to = size_t(out) * maxContacts_;
                std::copy_n(&contactKey_[from], maxContacts_, &contactKey_[to]);
                std::copy_n(&contactXi_[from], maxContacts_, &contactXi_[to]);
                std::copy_n(&contactRoll_[from], maxContacts_, &contactRoll_[to]);
            }
        }
        dead_[out] = 0;
        ++out;
    }
    n_ = out;
}

// ------------------------------------------------------------------ reduction and views

Reduction CpuBackend::reduce(const SimConstants& c) {
    Reduction r;
    r.particles = n_;
    float maxSpeed2 = 0.0f;
    uint64_t total = 0, inSand = 0;
    for (uint32_t i = 0; i < n_; ++i) {
        const float w = wet_[i];
        total += water_[i];
        if (phase_[i] == SW_PHASE_FLUID) {
            ++r.fluid;
        } else {
            ++r.sand;
            inSand += water_[i];
            if (w <= 0.0f) ++r.dry;
            else if (w <= c.p.w_threshold) ++r.wet;
            else ++r.overwet;
        }
        maxSpeed2 = std::max(maxSpeed2, v3(vel_[i]).squaredNorm());
    }
    r.waterTotal = double(total) * kWaterUnit;
    r.waterInSand = double(inSand) * kWaterUnit;
    r.maxSpeed = std::sqrt(maxSpeed2);
    r.flags = flags_.exchange(0);
    return r;
}

swBufferView CpuBackend::map(swBufferType type) {
    swBufferView v{nullptr, n_, 0};
    switch (type) {
        case SW_BUFFER_POSITIONS: v.data = pos_.data(); v.stride = sizeof(F4); break;
        case SW_BUFFER_VELOCITIES: v.data = vel_.data(); v.stride = sizeof(F4); break;
        case SW_BUFFER_WETNESS: v.data = wet_.data(); v.stride = sizeof(float); break;
        case SW_BUFFER_RADIUS: v.data = radius_.data(); v.stride = sizeof(float); break;
        case SW_BUFFER_PHASE: v.data = phase_.data(); v.stride = sizeof(uint8_t); break;
        case SW_BUFFER_IDS: v.data = id_.data(); v.stride = sizeof(uint32_t); break;
        case SW_BUFFER_ANGULAR_VELOCITIES: v.data = omega_.data(); v.stride = sizeof(F4); break;
        default: break;
    }
    return v;
}

}  // namespace sw
