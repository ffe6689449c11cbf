#pragma once
// Text placed in the HTML and SVG reports (compare, sweep): the four
// characters markup gives meaning to, as entities.
#include <string>

namespace vermeer::cli {

inline std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace vermeer::cli
