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

// Calls fn(distance, normal, surfaceVelocity) for every wall within `reach` of x: the domain's six
// faces, then the colliders in order.
template <class Fn>
inline void forWalls(const SimConstants& c, const Vec3& x, float reach, Fn&& fn) {
    for (int a = 0; a < 3; ++a) {
        const float below = x[a] - c.domainMin[a];
        if (below < reach) { Vec3 n = Vec3::Zero(); n[a] = 1.0f; fn(below, n, Vec3::Zero()); }
        const float above = c.domainMax[a] - x[a];
        if (above < reach) { Vec3 n = Vec3::Zero(); n[a] = -1.0f; fn(above, n, Vec3::Zero()); }
    }
    for (uint32_t k = 0; k < c.colliderCount; ++k) {
        const SurfaceContact s = colliderContact(c.colliders[k], x);
        if (s.distance < reach) fn(s.distance, s.normal, s.velocity);
    }
}

}  // namespace

CpuBackend::CpuBackend(uint32_t capacity, uint32_t threadCount) : pool_(threadCount), cap_(capacity) {
    pos_.resize(cap_); vel_.resize(cap_); acc_.resize(cap_);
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
    return uint32_t(4 * sizeof(F4) + 5 * sizeof(float) + (11 + kMaxListed) * sizeof(uint32_t) + sizeof(uint64_t) +
                    4 * sizeof(uint8_t));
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
            const uint32_t cx = axisCell(x.x, c.domainMin.x(), c.h, nx);
            const uint32_t cy = axisCell(x.y, c.domainMin.y(), c.h, ny);
            const uint32_t cz = axisCell(x.z, c.domainMin.z(), c.h, nz);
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
    const float h2 = c.kernels.h2;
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
                forWalls(c, xi, ri, [&](float dist, const Vec3& n, const Vec3& vs) {
                    f += grainWallForce(c, dist, n, vi - vs, ri, wi);
                });
                store(acc_[i], f / c.grainMass + c.gravity);
            }
        }
    });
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
                forWalls(c, x, rf, [&](float dist, const Vec3& n, const Vec3& vs) {
                    x += (rf - dist) * n;
                    const float into = (v - vs).dot(n);
                    if (into < 0.0f) v -= into * n;
                });
                radius_[i] = rf;
            } else {
                radius_[i] = c.R - c.p.k_r * wet_[i];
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
            pos_[out] = pos_[i]; vel_[out] = vel_[i]; acc_[out] = acc_[i];
            wet_[out] = wet_[i]; water_[out] = water_[i]; radius_[out] = radius_[i];
            density_[out] = density_[i]; pressure_[out] = pressure_[i];
            phase_[out] = phase_[i]; id_[out] = id_[i]; cell_[out] = cell_[i];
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
        default: break;
    }
    return v;
}

}  // namespace sw
