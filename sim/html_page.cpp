#include "sim/html_page.hpp"

#include <cstdint>

namespace knotspan {

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 16);
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html_page_text(const std::string& title, const std::string& header_html,
                           const std::string& data_json, const PageAssets& assets) {
  std::string data;
  data.reserve(data_json.size() + 64);
  for (std::size_t i = 0; i < data_json.size(); ++i) {
    if (data_json[i] == '<' && i + 1 < data_json.size() && data_json[i + 1] == '/') {
      data += "<\\/";
      ++i;
    } else {
      data += data_json[i];
    }
  }
  std::string page;
  page.reserve(data.size() + header_html.size() + 1024 * 1024);
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<title>" + html_escape(title) + "</title>\n<style>\n";
  page += assets.style;
  page += "\n</style>\n</head>\n<body>\n<header>\n" + header_html + "\n</header>\n<main id=\"app\"></main>\n";
  page += "<script type=\"application/json\" id=\"knotspan-data\">" + data + "</script>\n<script>\n";
  page += assets.script;
  page += "\n</script>\n</body>\n</html>\n";
  return page;
}

std::string base64(const void* bytes, std::size_t size) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const std::uint8_t*>(bytes);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const std::uint32_t v = (b[i] << 16) | (b[i + 1] << 8) | b[i + 2];
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (i < size) {
    const std::uint32_t v = (b[i] << 16) | (i + 1 < size ? b[i + 1] << 8 : 0);
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < size ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace knotspan
