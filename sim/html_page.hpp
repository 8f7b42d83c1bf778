#pragma once
// One self-contained HTML page: a static header (readable without scripts), the page's data as a JSON
// blob, and the stylesheet and script inline (page_assets.hpp), so that the file opens offline from file://.
#include <string>

#include "sim/page_assets.hpp"

namespace knotspan {

// Text as HTML content or attribute value: & < > " ' escaped.
std::string html_escape(const std::string& text);

// `header_html` is trusted markup (build it with html_escape); `data_json` is any JSON text, embedded in
// <script type="application/json" id="knotspan-data"> with every "</" written "<\/", so no value ends the
// element. The script reads it and fills <main id="app">.
std::string html_page_text(const std::string& title, const std::string& header_html,
                           const std::string& data_json, const PageAssets& assets);

// Base64 of raw bytes (the pages' bulk float32/int32 arrays).
std::string base64(const void* bytes, std::size_t size);

}  // namespace knotspan
