// What the ABI layer's source files share: the per-thread error, the exception guard, and the
// world def check (swCreateWorld's, also run by swUnity_CreateWorld before it queues a world).
#pragma once

#include <sandwater/sandwater.h>

#include <exception>
#include <new>

namespace sw::capi {

/// Sets the calling thread's last error (printf-style) and returns code.
swResult fail(swResult code, const char* fmt, ...)
#if defined(__MINGW32__)
    __attribute__((format(gnu_printf, 2, 3)))  // MinGW's C99 printf (__USE_MINGW_ANSI_STDIO), not msvcrt's
#elif defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/// Runs body, turning any exception into an error code so nothing escapes the C ABI.
template <class Body>
swResult guarded(const char* fn, Body&& body) {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        return fail(SW_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
    } catch (const std::exception& e) {
        return fail(SW_ERROR_INTERNAL, "%s: internal error: %s", fn, e.what());
    } catch (...) {
        return fail(SW_ERROR_INTERNAL, "%s: internal error", fn);
    }
}

/// Every check of swCreateWorld on def; on success `resolved` is def with SANDWATER_BACKEND applied
/// to an AUTO backend. On failure the last error names `fn`.
swResult validateWorldDef(const swWorldDef* def, swWorldDef& resolved, const char* fn);

}  // namespace sw::capi
