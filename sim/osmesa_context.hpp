#pragma once
// A current OSMesa (software) GL context for MuJoCo's renderer: no display, GPU, EGL or GLFW involved.
//
// How MuJoCo 2.2 finds GL functions: mjr_makeContext runs its bundled glad loader, which looks up
// OSMesaGetProcAddress (then eglGetProcAddress, glXGetProcAddressARB) in the symbols already loaded into the
// process and only dlopen()s libGLX/libGL/libEGL/libOSMesa itself when none is found. knotspan_sim links
// libOSMesa and calls it directly, so OSMesaGetProcAddress is always found first and every gl* call goes to
// the OSMesa context made current here, even on machines that also have libGL/libGLX installed.
#include <vector>

namespace knotspan {

class OsmesaContext {
 public:
  // Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer and makes it current on this thread
  // with a width x height colour buffer. Throws SimError on failure.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

 private:
  void* context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace knotspan
