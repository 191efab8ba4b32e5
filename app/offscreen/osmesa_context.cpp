// OSMesa, loaded at run time: the library may be missing (Mesa 25.1 removed it), and then only
// this backend is unavailable.

#include <cstdlib>
#include <vector>

#include "shared_library.hpp"

namespace posekit::offscreen {
namespace {

// From GL/osmesa.h, so the header need not be installed.
using OsMesaHandle = struct osmesa_context*;
constexpr int kOsMesaFormat = 0x22, kOsMesaRgba = 0x1908 /* GL_RGBA */, kOsMesaDepthBits = 0x30, kOsMesaStencilBits = 0x31,
              kOsMesaProfile = 0x33, kOsMesaCoreProfile = 0x34, kOsMesaMajorVersion = 0x36, kOsMesaMinorVersion = 0x37;
constexpr unsigned kGlUnsignedByte = 0x1401;
constexpr int kBufferSize = 16;  // OSMesa's own framebuffer, unused: drawing goes to FBOs

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : library_(std::getenv("POSEKIT_OSMESA_LIBRARY") ? std::getenv("POSEKIT_OSMESA_LIBRARY") : "libOSMesa.so.8", "OSMesa") {
    createContext_ = library_.find<CreateContext>("OSMesaCreateContextAttribs");
    destroyContext_ = library_.find<DestroyContext>("OSMesaDestroyContext");
    makeCurrent_ = library_.find<MakeCurrent>("OSMesaMakeCurrent");
    currentContext_ = library_.find<CurrentContext>("OSMesaGetCurrentContext");
    procAddress_ = library_.find<render::GlProcLoader>("OSMesaGetProcAddress");
    if (!createContext_ || !destroyContext_ || !makeCurrent_ || !currentContext_ || !procAddress_) {
      throw std::runtime_error("OSMesa: the library lacks OSMesaCreateContextAttribs and friends");
    }
    const int attributes[] = {kOsMesaFormat, kOsMesaRgba, kOsMesaDepthBits, 24, kOsMesaStencilBits, 0, kOsMesaProfile,
                              kOsMesaCoreProfile, kOsMesaMajorVersion, 3, kOsMesaMinorVersion, 3, 0};
    context_ = createContext_(attributes, nullptr);
    if (!context_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    buffer_.resize(kBufferSize * kBufferSize * 4);
    if (!makeCurrent_(context_, buffer_.data(), kGlUnsignedByte, kBufferSize, kBufferSize)) {
      destroyContext_(context_);
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
    if (const std::string error = detail::loadGlFor(GlBackend::OsMesa, procAddress_, true); !error.empty()) {
      destroyContext_(context_);
      throw std::runtime_error("OSMesa: " + error);
    }
  }
  ~OsMesaContext() override { destroyContext_(context_); }

  void makeCurrent() override {
    if (currentContext_() != context_) makeCurrent_(context_, buffer_.data(), kGlUnsignedByte, kBufferSize, kBufferSize);
    detail::loadGlFor(GlBackend::OsMesa, procAddress_);
  }
  GlBackend backend() const override { return GlBackend::OsMesa; }

 private:
  using CreateContext = OsMesaHandle (*)(const int*, OsMesaHandle);
  using DestroyContext = void (*)(OsMesaHandle);
  using MakeCurrent = unsigned char (*)(OsMesaHandle, void*, unsigned, int, int);
  using CurrentContext = OsMesaHandle (*)();

  detail::SharedLibrary library_;
  CreateContext createContext_ = nullptr;
  DestroyContext destroyContext_ = nullptr;
  MakeCurrent makeCurrent_ = nullptr;
  CurrentContext currentContext_ = nullptr;
  render::GlProcLoader procAddress_ = nullptr;
  OsMesaHandle context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> makeOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace posekit::offscreen
