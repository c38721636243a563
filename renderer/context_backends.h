#pragma once
// Internal: the concrete context factories behind createContext().
#include <memory>
#include <string>

#include "renderer/gl_context.h"

namespace proreff::detail {

std::unique_ptr<GlContext> createOsMesaContext(int w, int h);
std::unique_ptr<GlContext> createGlfwContext(int w, int h, const std::string& title);

}  // namespace proreff::detail
