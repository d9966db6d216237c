#pragma once
// report.html: the whole mission in one self-contained page (docs/render.md, "report.html").
//
// The data goes into the page as one JSON document of kind gs-report/1 (schemas/report.schema.json):
// the base map and the contamination of each frame as base64 PNGs, the rings, the sweep lines per
// step, the UAVs' positions per frame and Table I. The page's script and style live in
// lib/render/report/ and are compiled into the library, so the tool needs no files at run time and
// the page needs no network when it is viewed.
#include <string>

#include "core/json_io.h"
#include "render/render.h"

namespace gs::render {

// The body of the gs-report/1 document (the members after the envelope). Requires scene.plan or
// scene.flight (the frames replay contamination along the UAVs' motion); throws gs::Error otherwise.
// `frames_out`, when given, receives the number of frames.
Json report_body(const Scene& scene, const RenderOptions& options, const visibility::DetectionSets& sets,
                 int* frames_out = nullptr);

// The page: the HTML template with the style, the script and `document` (a complete gs-report/1
// document) put in. Deterministic: the same document gives the same bytes.
std::string report_html(const Json& document, const std::string& title);

// Standard base64 (RFC 4648, with padding), for the images embedded in the document.
std::string base64(std::string_view bytes);

}  // namespace gs::render
