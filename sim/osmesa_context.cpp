#include "sim/osmesa_context.hpp"

#include <GL/osmesa.h>

#include "sim/sim_error.hpp"

namespace knotspan {

OsmesaContext::OsmesaContext(int width, int height) : buffer_(static_cast<std::size_t>(width) * height * 4) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx) throw SimError("OSMesaCreateContextExt failed (is libOSMesa's software rasteriser available?)");
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    throw SimError("OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" + std::to_string(height) +
                   " buffer");
  }
  context_ = ctx;
}

OsmesaContext::~OsmesaContext() {
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

}  // namespace knotspan
