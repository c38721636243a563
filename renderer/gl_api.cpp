#include "renderer/gl_api.h"

#include <fmt/core.h>

#include <stdexcept>
#include <type_traits>

#define PROREFF_GL_DEFINE(name, required) decltype(proreff_gl_##name) proreff_gl_##name = nullptr;
PROREFF_GL_FUNCTIONS(PROREFF_GL_DEFINE)
#undef PROREFF_GL_DEFINE

// gl##name is rescanned after pasting, so it names the pointer only when the header remaps it.
#define PROREFF_GL_CHECK_REMAPPED(name, required)                                  \
    static_assert(std::is_same_v<decltype(gl##name), decltype(proreff_gl_##name)>, \
                  "gl" #name " is not remapped in renderer/gl_api.h");
PROREFF_GL_FUNCTIONS(PROREFF_GL_CHECK_REMAPPED)
#undef PROREFF_GL_CHECK_REMAPPED

namespace proreff::gl {

namespace {
std::string& backendName() {
    static std::string name;
    return name;
}
}  // namespace

void loadFunctions(GetProcAddress getProc, const std::string& backend) {
    std::string missing;
#define PROREFF_GL_LOAD(name, required)                                                     \
    proreff_gl_##name = reinterpret_cast<decltype(proreff_gl_##name)>(getProc("gl" #name)); \
    if (required && !proreff_gl_##name) missing += " gl" #name;
    PROREFF_GL_FUNCTIONS(PROREFF_GL_LOAD)
#undef PROREFF_GL_LOAD
    if (!missing.empty()) {
        backendName().clear();
        throw std::runtime_error(
            fmt::format("OpenGL loader ({}): functions not found:{}", backend, missing));
    }
    backendName() = backend;
}

void unloadFunctions() {
#define PROREFF_GL_UNLOAD(name, required) proreff_gl_##name = nullptr;
    PROREFF_GL_FUNCTIONS(PROREFF_GL_UNLOAD)
#undef PROREFF_GL_UNLOAD
    backendName().clear();
}

const std::string& loadedBackend() {
    return backendName();
}

std::vector<std::string> managedFunctions() {
    std::vector<std::string> names;
#define PROREFF_GL_NAME(name, required) names.emplace_back(#name);
    PROREFF_GL_FUNCTIONS(PROREFF_GL_NAME)
#undef PROREFF_GL_NAME
    return names;
}

void checkError(const char* what) {
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        throw std::runtime_error(fmt::format("OpenGL error 0x{:04x} in {}", err, what));
    }
}

}  // namespace proreff::gl
