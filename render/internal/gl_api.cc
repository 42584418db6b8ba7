#include "render/internal/gl_api.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace simloc::render::internal {

GlApi LoadGlApi() {
  GlApi api;
#define SIMLOC_GL_LOAD(type, name)                                                       \
  api.name = reinterpret_cast<type>(OSMesaGetProcAddress("gl" #name));                  \
  if (api.name == nullptr) throw std::runtime_error("OSMesa lacks the GL function gl" #name);
  SIMLOC_GL_FUNCTIONS(SIMLOC_GL_LOAD)
#undef SIMLOC_GL_LOAD
  return api;
}

}  // namespace simloc::render::internal
