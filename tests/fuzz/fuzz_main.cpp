// The fuzz harnesses without libFuzzer, for the ordinary test run (any compiler): replays every
// input of the given corpus folders or files, then a seeded batch of new inputs, each a corpus
// input mutated (bytes flipped, set, cut, inserted, copied from another input) or, with no corpus,
// random bytes. The same seed gives the same inputs. A broken promise aborts the run (the harness
// prints what broke); the run ends with the count of inputs and their rate.
//   fuzz_replay [--mutations N | --seconds T] [--seed S] corpus...
// --seconds makes new inputs until T seconds have passed since the start (a bounded-time run, as
// the sanitizer lane of .ci/run makes); --mutations makes exactly N (the same inputs every run).
//   fuzz_replay --make-snapshot-corpus DIR   (writes the snapshot harness's seed corpus)
#include <sandwater/sandwater.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

// The input running now: a broken promise aborts, and the handler leaves it in crash-replay.bin
// (in the working folder) to be run again alone: fuzz_replay crash-replay.bin.
std::vector<uint8_t> g_current;

extern "C" void keepCrashInput(int sig) {
    if (std::FILE* f = std::fopen("crash-replay.bin", "wb")) {
        std::fwrite(g_current.data(), 1, g_current.size(), f);
        std::fclose(f);
        std::fprintf(stderr, "fuzz_replay: the input is in crash-replay.bin (%zu bytes)\n", g_current.size());
    }
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

void run(const std::vector<uint8_t>& input) {
    g_current = input;
    LLVMFuzzerTestOneInput(input.data(), input.size());
}

std::vector<uint8_t> readFile(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// Small worlds of both models, saved at a few moments: sand damp and overwet, water, a faucet, a
// kinematic box.
int makeSnapshotCorpus(const char* dir) {
    std::filesystem::create_directories(dir);
    int written = 0;
    for (swModel model : {SW_MODEL_DEFAULT, SW_MODEL_PAPER})
        for (int steps : {0, 3, 12}) {
            swWorldDef def = swDefaultWorldDef();
            def.backend = SW_BACKEND_CPU;
            def.model = model;
            def.domainMax = swVec3{0.2f, 0.2f, 0.2f};
            def.maxParticles = 300;
            def.threadCount = 1;
            swWorldId w{};
            if (swCreateWorld(&def, &w) != SW_OK) return 1;
            swBoxDef b = swDefaultBoxDef();
            b.lo = swVec3{0.05f, 0.0f, 0.05f};
            b.hi = swVec3{0.11f, 0.04f, 0.11f};
            b.wetness = 0.1f;
            swWorld_AddSandBox(w, &b, nullptr);
            b.lo = swVec3{0.12f, 0.0f, 0.05f};
            b.hi = swVec3{0.16f, 0.02f, 0.09f};
            b.wetness = 0.9f;
            swWorld_AddSandBox(w, &b, nullptr);
            b.lo = swVec3{0.05f, 0.06f, 0.12f};
            b.hi = swVec3{0.09f, 0.08f, 0.16f};
            swWorld_AddWaterBox(w, &b, nullptr);
            swFaucetDef f = swDefaultFaucetDef();
            f.position = swVec3{0.1f, 0.15f, 0.1f};
            f.radius = 0.01f;
            f.rate = 300.0f;
            swEmitterId e;
            swWorld_CreateFaucet(w, &f, &e);
            swColliderDef c = swDefaultColliderDef();
            c.position = swVec3{0.03f, 0.03f, 0.1f};
            c.halfExtents = swVec3{0.01f, 0.03f, 0.03f};
            c.kinematic = 1;
            c.linearVelocity = swVec3{0.2f, 0.0f, 0.0f};
            swColliderId cid;
            swWorld_CreateCollider(w, &c, &cid);
            for (int k = 0; k < steps; ++k) swWorld_Step(w, 1.0f / 240.0f, 4);
            uint64_t size = 0;
            swWorld_SaveToMemory(w, nullptr, 0, &size);
            std::vector<uint8_t> bytes(size);
            swWorld_SaveToMemory(w, bytes.data(), size, &size);
            swDestroyWorld(w);
            char name[64];
            std::snprintf(name, sizeof name, "%s_%02d.swsnap", model == SW_MODEL_PAPER ? "paper" : "static", steps);
            std::ofstream((std::filesystem::path(dir) / name), std::ios::binary)
                .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
            ++written;
        }
    std::printf("%d snapshots written to %s\n", written, dir);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    uint64_t mutations = 0, seed = 1;
    double seconds = 0.0;
    std::vector<std::vector<uint8_t>> corpus;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        if (arg == "--make-snapshot-corpus" && a + 1 < argc) return makeSnapshotCorpus(argv[++a]);
        if (arg == "--mutations" && a + 1 < argc) mutations = std::strtoull(argv[++a], nullptr, 10);
        else if (arg == "--seconds" && a + 1 < argc) {
            seconds = std::strtod(argv[++a], nullptr);
            mutations = UINT64_MAX;
        } else if (arg == "--seed" && a + 1 < argc) seed = std::strtoull(argv[++a], nullptr, 10);
        else if (std::filesystem::is_directory(arg)) {
            std::vector<std::filesystem::path> files;  // in name order: the same inputs on any file system
            for (const auto& e : std::filesystem::directory_iterator(arg))
                if (e.is_regular_file()) files.push_back(e.path());
            std::sort(files.begin(), files.end());
            for (const auto& f : files) corpus.push_back(readFile(f));
        } else if (std::filesystem::is_regular_file(arg)) {
            corpus.push_back(readFile(arg));
        } else {
            std::fprintf(stderr, "fuzz_replay: no such corpus '%s'\n", arg.c_str());
            return 2;
        }
    }
    std::signal(SIGABRT, keepCrashInput);
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& input : corpus) run(input);
    std::mt19937_64 rng(seed);
    std::vector<uint8_t> input;
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    uint64_t made = 0;
    for (; made < mutations; ++made) {
        if (seconds > 0.0 && (made & 15) == 0 && elapsed() >= seconds) break;
        if (corpus.empty()) {
            input.resize(16 + rng() % 600);
            for (uint8_t& b : input) b = uint8_t(rng());
        } else {
            input = corpus[rng() % corpus.size()];
            const int edits = 1 + int(rng() % 4);
            for (int e = 0; e < edits && !input.empty(); ++e) {
                const size_t at = rng() % input.size();
                switch (rng() % 5) {
                    case 0: input[at] ^= uint8_t(1u << (rng() % 8)); break;
                    case 1: input[at] = uint8_t(rng()); break;
                    case 2: input.resize(at); break;
                    case 3: input.insert(input.begin() + long(at), uint8_t(rng())); break;
                    default: {
                        const auto& other = corpus[rng() % corpus.size()];
                        const size_t from = rng() % other.size(), n = std::min<size_t>(1 + rng() % 64, other.size() - from);
                        for (size_t q = 0; q < n && at + q < input.size(); ++q) input[at + q] = other[from + q];
                    }
                }
            }
        }
        run(input);
    }
    const double s = elapsed();
    const uint64_t total = corpus.size() + made;
    std::printf("%llu inputs (%zu from the corpus, %llu new) in %.1f s, %.0f inputs/s: no promise broken\n",
                (unsigned long long)total, corpus.size(), (unsigned long long)made, s, double(total) / s);
    return 0;
}
