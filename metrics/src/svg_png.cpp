#include "rtplan/metrics/svg_png.hpp"

#include <cmath>
#include <memory>

#include <cairo.h>
#include <fmt/format.h>
#include <librsvg/rsvg.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan::metrics {
namespace {

constexpr double kMaxSide = 16384.0;

struct HandleDeleter {
  void operator()(RsvgHandle* handle) const { g_object_unref(handle); }
};
struct SurfaceDeleter {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
struct ContextDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};

/// Takes the message out of a GError and frees it.
std::string takeMessage(GError* error) {
  std::string message = error != nullptr ? error->message : "unknown error";
  if (error != nullptr) {
    g_error_free(error);
  }
  return message;
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string renderSvgToPng(std::string_view svg) {
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, HandleDeleter> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!handle) {
    throw ConfigError(fmt::format("cannot read the SVG: {}", takeMessage(error)));
  }
  double width = 0.0;
  double height = 0.0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width, &height) ||
      !(width >= 1.0 && height >= 1.0 && width <= kMaxSide && height <= kMaxSide)) {
    throw ConfigError(
        fmt::format("the SVG has no pixel size in 1..{} (found {} x {})", kMaxSide, width, height));
  }
  const int w = static_cast<int>(std::ceil(width));
  const int h = static_cast<int>(std::ceil(height));
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
  std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS) {
    throw ConfigError(fmt::format("cannot make a {} x {} image: {}", w, h,
                                  cairo_status_to_string(cairo_status(cr.get()))));
  }
  cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);
  cairo_paint(cr.get());
  const RsvgRectangle viewport{0.0, 0.0, width, height};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error)) {
    throw ConfigError(fmt::format("cannot render the SVG: {}", takeMessage(error)));
  }
  cairo_surface_flush(surface.get());
  std::string png;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), appendBytes, &png);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw ConfigError(fmt::format("cannot encode the PNG: {}", cairo_status_to_string(status)));
  }
  return png;
}

}  // namespace rtplan::metrics
