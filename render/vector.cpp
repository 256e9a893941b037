#include "render/vector.h"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <memory>
#include <mutex>

#include "core/errors.h"
#include "render/fonts.h"

namespace tandem::render {
namespace {

// The two faces, loaded once per process and kept for its life: cairo's
// font faces refer to FreeType faces that must outlive them.
class VectorFonts {
 public:
  static VectorFonts& Get() {
    static VectorFonts fonts;
    return fonts;
  }
  cairo_font_face_t* Face(bool bold) {
    const std::lock_guard lock(mutex_);
    cairo_font_face_t*& face = bold ? bold_ : regular_;
    if (face) return face;
    if (!library_ && FT_Init_FreeType(&library_) != 0) throw RuntimeFailure("cannot start FreeType for the figures");
    FT_Face ft_face = nullptr;
    const std::string file = FontFile(bold).string();
    if (FT_New_Face(library_, file.c_str(), 0, &ft_face) != 0) throw RuntimeFailure("cannot read the font " + file);
    face = cairo_ft_font_face_create_for_ft_face(ft_face, 0);
    return face;
  }

 private:
  std::mutex mutex_;
  FT_Library library_{};
  cairo_font_face_t* regular_{};
  cairo_font_face_t* bold_{};
};

cairo_status_t Append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void SetColour(cairo_t* cr, const Colour& c, double opacity = 1.0) {
  cairo_set_source_rgba(cr, c[2] / 255.0, c[1] / 255.0, c[0] / 255.0, opacity);  // BGR
}

class Painter {
 public:
  explicit Painter(cairo_t* cr) : cr_(cr) {}

  void operator()(const LineOp& op) {
    Trace(op.points);
    Stroke(op.colour, op.width);
  }
  void operator()(const PolygonOp& op) {
    Trace(op.points);
    cairo_close_path(cr_);
    SetColour(cr_, op.colour, std::min(op.opacity, 1.0));
    cairo_fill(cr_);
  }
  void operator()(const RectangleOp& op) {
    cairo_rectangle(cr_, op.rect.x, op.rect.y, op.rect.width, op.rect.height);
    FillOrStroke(op.colour, op.width);
  }
  void operator()(const CircleOp& op) {
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, op.centre.x, op.centre.y, op.radius, 0.0, 2.0 * M_PI);
    FillOrStroke(op.colour, op.width);
  }
  void operator()(const TextOp& op) {
    cairo_save(cr_);
    cairo_set_font_face(cr_, VectorFonts::Get().Face(op.bold));
    cairo_set_font_size(cr_, op.size_px);
    cairo_translate(cr_, op.origin.x, op.origin.y);
    if (op.vertical) cairo_rotate(cr_, -M_PI / 2.0);
    cairo_move_to(cr_, 0.0, 0.0);
    SetColour(cr_, op.colour);
    cairo_show_text(cr_, op.text.c_str());
    cairo_restore(cr_);
  }
  void operator()(const ClipOp& op) {
    cairo_reset_clip(cr_);
    if (op.rect.area() <= 0.0) return;
    cairo_rectangle(cr_, op.rect.x, op.rect.y, op.rect.width, op.rect.height);
    cairo_clip(cr_);
  }

 private:
  void Trace(const std::vector<cv::Point2d>& points) {
    cairo_move_to(cr_, points.front().x, points.front().y);
    for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x, points[i].y);
  }
  // A width of 0 fills the shape (canvas.h).
  void FillOrStroke(const Colour& colour, double width) {
    if (width > 0.0) {
      Stroke(colour, width);
      return;
    }
    SetColour(cr_, colour);
    cairo_fill(cr_);
  }
  void Stroke(const Colour& colour, double width) {
    SetColour(cr_, colour);
    cairo_set_line_width(cr_, width);
    cairo_stroke(cr_);
  }
  cairo_t* cr_;
};

// cairo names the drawing's group after a counter of every surface the
// process made ("surface6"), so the same figure drawn after others would
// differ in that one attribute: it gets a fixed name. Nothing refers to it.
void NameTheDrawing(std::string& svg) {
  const std::string group = "<g id=\"surface";
  const std::size_t at = svg.find(group);
  if (at == std::string::npos) return;
  const std::size_t end = svg.find('"', at + group.size());
  if (end != std::string::npos) svg.replace(at, end - at, "<g id=\"figure");
}

}  // namespace

std::string DrawVector(const Canvas& canvas, VectorFormat format) {
  std::string bytes;
  const double width = canvas.width(), height = canvas.height();
  cairo_surface_t* surface = format == VectorFormat::kSvg
                                 ? cairo_svg_surface_create_for_stream(Append, &bytes, width, height)
                                 : cairo_pdf_surface_create_for_stream(Append, &bytes, width, height);
  if (format == VectorFormat::kSvg) {
    cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PX);
  } else {
    // No creation date, so that the same figure gives the same bytes.
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "");
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "Tandem");
  }
  cairo_t* cr = cairo_create(surface);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  Painter painter(cr);
  for (const DrawOp& op : canvas.ops()) std::visit(painter, op);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS || finished != CAIRO_STATUS_SUCCESS) {
    throw RuntimeFailure(std::string("cairo cannot draw the figure: ") +
                         cairo_status_to_string(status != CAIRO_STATUS_SUCCESS ? status : finished));
  }
  if (format == VectorFormat::kSvg) NameTheDrawing(bytes);
  return bytes;
}

}  // namespace tandem::render
