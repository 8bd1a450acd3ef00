#include "swarmplan/render/Canvas.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

Colour distinctColour(int index, double alpha) {
  static const Colour palette[] = {{0.122, 0.467, 0.706, 1}, {1.000, 0.498, 0.055, 1},
                                   {0.173, 0.627, 0.173, 1}, {0.839, 0.153, 0.157, 1},
                                   {0.580, 0.404, 0.741, 1}, {0.549, 0.337, 0.294, 1},
                                   {0.890, 0.467, 0.761, 1}, {0.498, 0.498, 0.498, 1},
                                   {0.737, 0.741, 0.133, 1}, {0.090, 0.745, 0.812, 1}};
  const int n = static_cast<int>(sizeof palette / sizeof palette[0]);
  Colour c = palette[((index % n) + n) % n];
  // Darken on each cycle so that more than ten parts stay distinguishable.
  const double shade = std::pow(0.8, (index / n) % 4);
  return {c.r * shade, c.g * shade, c.b * shade, alpha};
}

Colour heatColour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // A short viridis-like ramp, linearly interpolated.
  static const Colour stops[] = {{0.267, 0.005, 0.329, 1},
                                 {0.230, 0.322, 0.546, 1},
                                 {0.128, 0.567, 0.551, 1},
                                 {0.369, 0.789, 0.383, 1},
                                 {0.993, 0.906, 0.144, 1}};
  const double x = t * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  const Colour& a = stops[i];
  const Colour& b = stops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), 1};
}

struct Canvas::Impl {
  std::string path;
  std::string tmpPath;
  bool svg = false;
  bool saved = false;
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  Box2 world;
  double scale = 1.0;
  double offsetX = 0.0;
  double offsetY = 0.0;
  int width = 0;
  int height = 0;
  int mapHeight = 0;
  int legend = 0;

  [[nodiscard]] double px(double x) const { return offsetX + (x - world.min.x()) * scale; }
  [[nodiscard]] double py(double y) const { return offsetY + (world.max.y() - y) * scale; }
  void setColour(const Colour& c) const { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }
  void pathRing(const Ring& ring) const {
    if (ring.empty()) return;
    cairo_move_to(cr, px(ring[0].x()), py(ring[0].y()));
    for (std::size_t i = 1; i < ring.size(); ++i)
      cairo_line_to(cr, px(ring[i].x()), py(ring[i].y()));
    cairo_close_path(cr);
  }
};

Canvas::Canvas(const std::string& path, const Box2& world, int widthPx, int legendPx)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".png" && ext != ".svg")
    throw InputError("picture '" + path + "': the name must end in .png or .svg");
  d.svg = ext == ".svg";
  d.path = path;
  d.tmpPath = path + ".tmp" + ext;
  d.world = world;
  const Vec2 size = world.size().cwiseMax(Vec2(1e-9, 1e-9));
  const double margin = 20.0;
  d.width = widthPx;
  d.scale = (widthPx - 2 * margin) / size.x();
  d.mapHeight = static_cast<int>(std::ceil(size.y() * d.scale + 2 * margin));
  d.legend = legendPx;
  d.height = d.mapHeight + legendPx;
  d.offsetX = margin;
  d.offsetY = margin;
  if (d.svg) {
    d.surface = cairo_svg_surface_create(d.tmpPath.c_str(), d.width, d.height);
  } else {
    d.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, d.width, d.height);
  }
  if (cairo_surface_status(d.surface) != CAIRO_STATUS_SUCCESS)
    throw InputError("picture '" + path + "': cannot create the drawing surface");
  d.cr = cairo_create(d.surface);
  cairo_set_line_join(d.cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(d.cr, CAIRO_LINE_CAP_ROUND);
  cairo_select_font_face(d.cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

Canvas::~Canvas() {
  if (impl_->cr) cairo_destroy(impl_->cr);
  if (impl_->surface) cairo_surface_destroy(impl_->surface);
  if (!impl_->saved) {
    std::error_code ec;
    std::filesystem::remove(impl_->tmpPath, ec);
  }
}

double Canvas::metresToPx(double metres) const {
  return metres * impl_->scale;
}

void Canvas::fillBackground(const Colour& c) {
  impl_->setColour(c);
  cairo_paint(impl_->cr);
}

void Canvas::fillRing(const Ring& ring, const Colour& fill) {
  impl_->pathRing(ring);
  impl_->setColour(fill);
  cairo_fill(impl_->cr);
}

void Canvas::fillPolygon(const PolygonWithHoles& polygon, const Colour& fill) {
  cairo_set_fill_rule(impl_->cr, CAIRO_FILL_RULE_EVEN_ODD);
  impl_->pathRing(polygon.outer);
  for (const Ring& h : polygon.holes) impl_->pathRing(h);
  impl_->setColour(fill);
  cairo_fill(impl_->cr);
  cairo_set_fill_rule(impl_->cr, CAIRO_FILL_RULE_WINDING);
}

void Canvas::strokeRing(const Ring& ring, const Colour& stroke, double widthPx) {
  impl_->pathRing(ring);
  impl_->setColour(stroke);
  cairo_set_line_width(impl_->cr, widthPx);
  cairo_stroke(impl_->cr);
}

void Canvas::polyline(const std::vector<Vec2>& points, const Colour& stroke, double widthPx) {
  if (points.size() < 2) return;
  cairo_t* cr = impl_->cr;
  cairo_move_to(cr, impl_->px(points[0].x()), impl_->py(points[0].y()));
  for (std::size_t i = 1; i < points.size(); ++i)
    cairo_line_to(cr, impl_->px(points[i].x()), impl_->py(points[i].y()));
  impl_->setColour(stroke);
  cairo_set_line_width(cr, widthPx);
  cairo_stroke(cr);
}

void Canvas::circle(const Vec2& centre, double radiusM, const Colour& fill) {
  dot(centre, std::max(0.5, radiusM * impl_->scale), fill);
}

void Canvas::dot(const Vec2& centre, double radiusPx, const Colour& fill) {
  cairo_new_sub_path(impl_->cr);
  cairo_arc(impl_->cr, impl_->px(centre.x()), impl_->py(centre.y()), radiusPx, 0, 2 * kPi);
  impl_->setColour(fill);
  cairo_fill(impl_->cr);
}

void Canvas::rect(const Vec2& min, const Vec2& max, const Colour& fill) {
  const double x0 = impl_->px(min.x());
  const double y0 = impl_->py(max.y());
  cairo_rectangle(impl_->cr, x0, y0, std::max(0.5, (max.x() - min.x()) * impl_->scale),
                  std::max(0.5, (max.y() - min.y()) * impl_->scale));
  impl_->setColour(fill);
  cairo_fill(impl_->cr);
}

void Canvas::image(const Box2& area, int cols, int rows, const std::vector<Colour>& rgba) {
  if (cols <= 0 || rows <= 0 ||
      rgba.size() != static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows))
    throw InputError("picture '" + impl_->path + "': an image of " + std::to_string(cols) + " x " +
                     std::to_string(rows) + " pixels needs as many colours");
  cairo_surface_t* raster = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, cols, rows);
  if (cairo_surface_status(raster) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(raster);
    throw InputError("picture '" + impl_->path + "': cannot create an image of " +
                     std::to_string(cols) + " x " + std::to_string(rows) + " pixels");
  }
  cairo_surface_flush(raster);
  unsigned char* data = cairo_image_surface_get_data(raster);
  const int stride = cairo_image_surface_get_stride(raster);
  auto channel = [](double v, double a) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(v * a, 0.0, 1.0) * 255.0));
  };
  for (int r = 0; r < rows; ++r) {
    auto* line = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(r) * stride);
    for (int c = 0; c < cols; ++c) {
      const Colour& k = rgba[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                             static_cast<std::size_t>(c)];
      const double a = std::clamp(k.a, 0.0, 1.0);
      // Cairo's ARGB32 is premultiplied, in native byte order.
      line[c] = (channel(1.0, a) << 24) | (channel(k.r, a) << 16) | (channel(k.g, a) << 8) |
                channel(k.b, a);
    }
  }
  cairo_surface_mark_dirty(raster);
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_translate(cr, impl_->px(area.min.x()), impl_->py(area.max.y()));
  cairo_scale(cr, (area.max.x() - area.min.x()) * impl_->scale / cols,
              (area.max.y() - area.min.y()) * impl_->scale / rows);
  cairo_set_source_surface(cr, raster, 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0.0, 0.0, cols, rows);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_surface_destroy(raster);
}

void Canvas::arrow(const Vec2& from, const Vec2& to, const Colour& stroke, double widthPx) {
  polyline({from, to}, stroke, widthPx);
  const Vec2 d = to - from;
  const double len = d.norm();
  if (len < 1e-12) return;
  const Vec2 u = d / len;
  const Vec2 n(-u.y(), u.x());
  const double head = std::min(len * 0.4, 6.0 * widthPx / impl_->scale);
  Ring tip = {to, to - head * u + 0.5 * head * n, to - head * u - 0.5 * head * n};
  fillRing(tip, stroke);
}

void Canvas::text(const Vec2& at, const std::string& s, double sizePx, const Colour& c) {
  cairo_set_font_size(impl_->cr, sizePx);
  impl_->setColour(c);
  cairo_move_to(impl_->cr, impl_->px(at.x()), impl_->py(at.y()));
  cairo_show_text(impl_->cr, s.c_str());
}

void Canvas::caption(int line, const std::string& s, const Colour& c) {
  cairo_set_font_size(impl_->cr, 14.0);
  impl_->setColour(c);
  cairo_move_to(impl_->cr, 20.0, impl_->mapHeight + 4.0 + 18.0 * (line + 1));
  cairo_show_text(impl_->cr, s.c_str());
}

void Canvas::legendItem(int slot, const Colour& c, const std::string& label) {
  const double x = 20.0 + 150.0 * (slot % 6);
  const double y = impl_->mapHeight + 4.0 + 18.0 * (slot / 6 + 2) + 6.0;
  cairo_rectangle(impl_->cr, x, y - 10.0, 12.0, 12.0);
  impl_->setColour(c);
  cairo_fill(impl_->cr);
  cairo_set_font_size(impl_->cr, 13.0);
  impl_->setColour({0.1, 0.1, 0.1, 1});
  cairo_move_to(impl_->cr, x + 17.0, y);
  cairo_show_text(impl_->cr, label.c_str());
}

void Canvas::save() {
  Impl& d = *impl_;
  cairo_surface_flush(d.surface);
  if (!d.svg) {
    if (cairo_surface_write_to_png(d.surface, d.tmpPath.c_str()) != CAIRO_STATUS_SUCCESS)
      throw InputError("picture '" + d.path + "': cannot write the file");
  }
  cairo_destroy(d.cr);
  d.cr = nullptr;
  cairo_surface_finish(d.surface);
  cairo_surface_destroy(d.surface);
  d.surface = nullptr;
  std::error_code ec;
  std::filesystem::rename(d.tmpPath, d.path, ec);
  if (ec) throw InputError("picture '" + d.path + "': cannot move into place: " + ec.message());
  d.saved = true;
}

}  // namespace swarmplan
