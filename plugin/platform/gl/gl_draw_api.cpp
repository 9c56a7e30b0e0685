#include "platform/gl/gl_draw_api.h"

#include <type_traits>

namespace sw::gl {

bool loadGlTables(GlProcLoader getProc, GlFunctions* gl, GlDrawFunctions* draw, std::string* missing) {
    missing->clear();
    auto load = [&](auto& fn, const char* name) {
        fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(getProc(name));
        if (!fn) *missing += (missing->empty() ? "" : ", ") + std::string(name);
    };
#define SW_GL_LOAD_COMPUTE(ret, name, args) load(gl->name, "gl" #name);
    SW_GL_FUNCTIONS(SW_GL_LOAD_COMPUTE)
#undef SW_GL_LOAD_COMPUTE
#define SW_GL_LOAD_DRAW(ret, name, args) load(draw->name, "gl" #name);
    SW_GL_DRAW_FUNCTIONS(SW_GL_LOAD_DRAW)
#undef SW_GL_LOAD_DRAW
    return missing->empty();
}

}  // namespace sw::gl
