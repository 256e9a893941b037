#pragma once

#include <string>

#include "render/canvas.h"

// The vector back end: a Canvas drawn by cairo as SVG or PDF, one pixel of
// the canvas to one unit (px in SVG, pt in PDF), text in DejaVu Sans.
namespace tandem::render {

enum class VectorFormat { kSvg, kPdf };

// The document's bytes. The same canvas gives the same bytes: the PDF has no
// creation date.
std::string DrawVector(const Canvas& canvas, VectorFormat format);

}  // namespace tandem::render
