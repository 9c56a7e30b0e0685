// A world's snapshot: everything it holds, as one versioned, checksummed byte string that any
// backend loads (swWorld_Save, swLoadWorld). This file is the format; World::save and
// World::restore (core/world.cpp) fill it and check what its values mean.
//
// Layout (every number little-endian):
//   header, 32 bytes: the magic "SWSNAP\x1a\n", u32 version, u32 0, u64 payload size, u64 FNV-1a
//   checksum of the payload;
//   payload (version 1): the world's def, its parameters by name, its counters, the faucet and
//   collider slots (a free slot keeps its generation), the particles in the backend's order with
//   each grain's contact history from both sides, and the cpu backend's neighbour-list state.
// Any single changed byte is caught: by the magic, version, reserved word or size in the header,
// by the checksum in the payload (FNV-1a maps a one-byte change to a different sum).
#pragma once

#include "core/backend.h"

#include <sandwater/sandwater.h>

#include <cstdint>
#include <string>
#include <vector>

namespace sw {

constexpr uint32_t kSnapshotVersion = 2;  // 2: the lists' listGrid
constexpr size_t kSnapshotHeaderBytes = 32;

struct SnapshotFaucet {
    uint32_t generation = 0;
    bool live = false;
    swFaucetDef def{};
    double pending = 0;
    uint64_t emitted = 0;
    uint32_t cursor = 0;
    std::vector<uint32_t> order;
    uint64_t rngState = 0, rngInc = 0;
};

struct SnapshotCollider {
    uint32_t generation = 0;
    bool live = false;
    swColliderDef def{};
    // Where a kinematic collider has moved to (its def follows it), and its velocities.
    swVec3 position{}, linearVelocity{}, angularVelocity{};
    swQuat rotation{};
    swVec3 force{}, torque{};
};

struct Snapshot {
    // The world as created (backendSaved: the backend it ran on), with the parameters in force.
    swBackend backendRequested = SW_BACKEND_AUTO, backendSaved = SW_BACKEND_CPU;
    swModel model = SW_MODEL_STATIC;  // resolved
    float particleRadius = 0;
    swVec3 domainMin{}, domainMax{}, gravity{};
    uint32_t maxParticles = 0, threadCount = 0, maxContactsPerGrain = 0;
    uint64_t seed = 0;
    swModelParams params{};
    uint32_t paramsMissing = 0;  // names this version knows that the snapshot did not carry
    // The world's counters.
    uint32_t nextId = 0, sandBoxes = 0, flags = 0, lastSubsteps = 0;
    uint64_t substepsTotal = 0;
    double time = 0, waterEmitted = 0, waterAdded = 0;
    std::vector<SnapshotFaucet> faucets;    // by slot
    std::vector<SnapshotCollider> colliders;  // by slot
    ParticleState particles;
};

/// The snapshot's bytes (header and payload).
void encodeSnapshot(const Snapshot& s, std::vector<uint8_t>& out);

/// Reads a snapshot, checking its form: the header, the checksum, every count against the bytes
/// that hold it, the parameters' names. What the values mean (a def in range, particles in the
/// domain) is World::restore's to check. False with the reason in `message`.
bool decodeSnapshot(const uint8_t* data, size_t size, Snapshot& out, std::string& message);

/// FNV-1a, 64 bits.
uint64_t snapshotChecksum(const uint8_t* data, size_t size);

}  // namespace sw
