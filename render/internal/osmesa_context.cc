#include "render/internal/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <stdexcept>

namespace simloc::render::internal {

struct OsmesaContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer = std::vector<uint8_t>(16 * 16 * 4);
};

OsmesaContext::OsmesaContext(int threads) : impl_(std::make_unique<Impl>()) {
  if (threads > 0 && std::getenv("LP_NUM_THREADS") == nullptr) {
    setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error("OSMesaCreateContextAttribs failed: no GL 3.3 core profile context (is libOSMesa installed?)");
  }
  MakeCurrent();
}

OsmesaContext::~OsmesaContext() {
  if (impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void OsmesaContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

void* OsmesaContext::ProcAddress(const char* name) const {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace simloc::render::internal
