#include "svg_writer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "spaplan/render/render.hpp"

namespace spaplan::render {

std::string escape_xml(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters other than tab/newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r')
          out += '?';
        else
          out += c;
    }
  }
  return out;
}

}  // namespace spaplan::render

namespace spaplan::render::detail {

std::string num(double v) {
  if (!std::isfinite(v)) v = 0;  // never emit nan/inf into an attribute
  std::string s = fmt::format("{:.2f}", v);
  if (s == "-0.00") s = "0.00";
  return s;
}

std::string points_attr(const std::vector<P>& pts) {
  std::string s;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i) s += ' ';
    s += num(pts[i].x) + ',' + num(pts[i].y);
  }
  return s;
}

std::string path_d(const std::vector<P>& pts, bool closed) {
  std::string s;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    s += i ? " L" : "M";
    s += num(pts[i].x) + ' ' + num(pts[i].y);
  }
  if (closed && !pts.empty()) s += " Z";
  return s;
}

double nice_floor(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1;
  double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x * (1 + 1e-9)) return m * p;
  return p;
}

double nice_ceil(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1;
  double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= x * (1 - 1e-9)) return m * p;
  return 10 * p;
}

double text_width(std::string_view s, double font_size) { return 0.6 * font_size * static_cast<double>(s.size()); }

const char* ink_on(const std::string& fill) {
  if (fill.size() != 7 || fill[0] != '#') return "#000000";
  auto channel = [&](std::size_t i) {
    double c = std::stoi(fill.substr(i, 2), nullptr, 16) / 255.0;
    return c <= 0.03928 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);  // sRGB to linear
  };
  const double lum = 0.2126 * channel(1) + 0.7152 * channel(3) + 0.0722 * channel(5);
  // Equal WCAG contrast against black and white is at luminance ~0.18.
  return lum > 0.18 ? "#000000" : "#FFFFFF";
}

SvgWriter::SvgWriter(double width, double height) {
  out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out_ += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n",
      num(width), num(height));
  stack_.push_back("svg");
}

void SvgWriter::indent() { out_.append(2 * stack_.size(), ' '); }

// `<tag` and its attributes, indented, left open for `>` or `/>`.
void SvgWriter::start_tag(std::string_view tag, const Attrs& a) {
  indent();
  out_ += '<';
  out_ += tag;
  for (const auto& [k, v] : a) out_ += fmt::format(" {}=\"{}\"", k, escape_xml(v));
}

void SvgWriter::open(std::string_view tag, const Attrs& a) {
  start_tag(tag, a);
  out_ += ">\n";
  stack_.emplace_back(tag);
}

void SvgWriter::close() {
  if (stack_.size() <= 1) return;  // the root is closed by finish()
  std::string tag = std::move(stack_.back());
  stack_.pop_back();
  indent();
  out_ += "</" + tag + ">\n";
}

void SvgWriter::leaf(std::string_view tag, const Attrs& a) {
  start_tag(tag, a);
  out_ += "/>\n";
}

void SvgWriter::text(std::string_view content, const Attrs& a) {
  start_tag("text", a);
  out_ += '>' + escape_xml(content) + "</text>\n";
}

void SvgWriter::raw(std::string_view s) { out_ += s; }

std::string SvgWriter::finish() {
  while (stack_.size() > 1) close();
  out_ += "</svg>\n";
  stack_.clear();
  return std::move(out_);
}

}  // namespace spaplan::render::detail
