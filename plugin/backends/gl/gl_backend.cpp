#include "backends/gl/gl_backend.h"

namespace sw {

std::unique_ptr<Backend> createGlBackend(const BackendOptions&, std::string& message) {
    message = "the gl backend's passes are not finished yet";
    return nullptr;
}

}  // namespace sw
