// Picks and creates a backend. The only place that knows every backend.
#include "backends/cpu/cpu_backend.h"
#if SANDWATER_HAVE_GL
#include "backends/gl/gl_backend.h"
#endif

#include <new>

namespace sw {

std::unique_ptr<Backend> createBackend(const BackendOptions& o, std::string& message) {
    switch (o.backend) {
        case SW_BACKEND_CPU:
            try {
                return std::make_unique<CpuBackend>(o.capacity, o.threadCount, o.maxContactsPerGrain);
            } catch (const std::bad_alloc&) {
                message = "out of memory allocating the cpu backend's buffers for " + std::to_string(o.capacity) +
                          " particles";
                return nullptr;
            }
        case SW_BACKEND_GL:
#if SANDWATER_HAVE_GL
            return createGlBackend(o, message);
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

swBackend resolveAutoBackend(std::string* why) {
    if (why) *why = "cpu: the gl backend is not finished yet";
    return SW_BACKEND_CPU;
}

}  // namespace sw
