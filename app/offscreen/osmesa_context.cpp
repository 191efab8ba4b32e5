#include "offscreen/osmesa_context.hpp"

#include <stdexcept>
#include <vector>

#include <GL/osmesa.h>

#include "render/gl_loader.hpp"

namespace posekit::offscreen {
namespace {

constexpr int kBufferSize = 16;  // OSMesa's own framebuffer, unused: drawing goes to FBOs

}  // namespace

struct OsMesaContext::State {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;
};

OsMesaContext::OsMesaContext() : state_(std::make_unique<State>()) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  state_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (state_->context == nullptr) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
  state_->buffer.resize(kBufferSize * kBufferSize * 4);
  if (!OSMesaMakeCurrent(state_->context, state_->buffer.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize)) {
    OSMesaDestroyContext(state_->context);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  const std::string error = render::initGl(reinterpret_cast<render::GlProcLoader>(&OSMesaGetProcAddress));
  if (!error.empty()) {
    OSMesaDestroyContext(state_->context);
    throw std::runtime_error("OSMesa: " + error);
  }
}

OsMesaContext::~OsMesaContext() { OSMesaDestroyContext(state_->context); }

void OsMesaContext::makeCurrent() {
  if (OSMesaGetCurrentContext() != state_->context) {
    OSMesaMakeCurrent(state_->context, state_->buffer.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize);
  }
}

}  // namespace posekit::offscreen
