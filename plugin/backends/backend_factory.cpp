// Picks and creates a backend. The only place that knows every backend.
#include "backends/cpu/cpu_backend.h"
#if SANDWATER_HAVE_GL
#include "backends/gl/gl_backend.h"
#include "platform/gl/gl_context.h"
#endif

#include <new>

namespace sw {

std::unique_ptr<Backend> createBackend(const BackendOptions& o, std::string& message, bool& outOfMemory) {
    outOfMemory = false;
    switch (o.backend) {
        case SW_BACKEND_CPU:
            try {
                return std::make_unique<CpuBackend>(o.capacity, o.threadCount, o.maxContactsPerGrain);
            } catch (const std::bad_alloc&) {
                message = "out of memory allocating the cpu backend's buffers for " + std::to_string(o.capacity) +
                          " particles";
                outOfMemory = true;
                return nullptr;
            }
        case SW_BACKEND_GL:
#if SANDWATER_HAVE_GL
            // createGlBackend puts back what the thread had current once its own context is made.
            return createGlBackend(o, message, outOfMemory);
#else
            message = "the gl backend is not built in this version of sandwater (no EGL headers at build time); "
                      "use SW_BACKEND_CPU or AUTO";
            return nullptr;
#endif
        default:
            message = "unknown backend";
            return nullptr;
    }
}

namespace {

struct AutoChoice {
    swBackend backend;
    std::string why;
};

#if SANDWATER_HAVE_GL
// The first clause of a context error: "no headless OpenGL context: libEGL.so.1 not found (...)"
// becomes "no headless OpenGL context: libEGL.so.1 not found", short enough for swWorldInfo.renderer.
std::string firstClause(const std::string& text) {
    const size_t cut = text.find(" (");
    return cut == std::string::npos ? text : text.substr(0, cut);
}
#endif

// Creates a headless context to read its renderer, destroys it, and puts back whatever the calling
// thread had current.
AutoChoice probeAuto() {
#if SANDWATER_HAVE_GL
    const gl::EglThreadState before = gl::EglThreadState::capture();
    std::string error;
    std::unique_ptr<gl::GlContext> context = gl::GlContext::createHeadless(&error);
    AutoChoice choice{SW_BACKEND_CPU, {}};
    if (!context) {
        choice.why = "cpu: " + firstClause(error);
    } else if (context->info().software) {
        choice.why = "cpu: the only OpenGL is " + context->info().renderer + ", a software rasteriser";
    } else {
        choice = {SW_BACKEND_GL, "gl: " + context->info().renderer + ", a hardware GPU"};
    }
    context.reset();
    before.restore(nullptr);
    return choice;
#else
    return {SW_BACKEND_CPU, "cpu: this build has no gl backend (no EGL headers at build time)"};
#endif
}

}  // namespace

swBackend resolveAutoBackend(std::string* why) {
    // Once per process: the answer does not change while it runs, and a context costs milliseconds.
    // A function-local static is initialised once even when worlds are created on several threads.
    static const AutoChoice choice = probeAuto();
    if (why) *why = choice.why;
    return choice.backend;
}

}  // namespace sw
