#include "deixis/render/svg_legend.hpp"

#include <regex>

#include <fmt/format.h>

namespace deixis::render {

std::string with_legend(const std::string& svg, const world::Environment& env, const SvgMapOptions& opt,
                        const Legend& lg) {
  // The map's size, from its own header (viewBox "0 0 W H", width, height).
  static const std::regex head(R"re(viewBox="0 0 ([0-9.]+) ([0-9.]+)" width="([0-9.]+)" height="([0-9.]+)")re");
  std::smatch m;
  const auto end = svg.rfind("</svg>");
  if (!std::regex_search(svg, m, head) || end == std::string::npos) return svg;
  const double W = std::stod(m[1]), H = std::stod(m[2]);
  const double band = 44;
  std::string out = svg.substr(0, static_cast<std::size_t>(m.position(0)));
  out += fmt::format("viewBox=\"0 0 {:.0f} {:.0f}\" width=\"{:.0f}\" height=\"{:.0f}\"", W, H + band, W, H + band);
  out += svg.substr(static_cast<std::size_t>(m.position(0) + m.length(0)), end - static_cast<std::size_t>(m.position(0) + m.length(0)));
  std::string g;
  if (lg.failure) {
    const auto p = svg_point(env, opt, *lg.failure);
    g += fmt::format("<g class=\"failure-point\"><path d=\"M{0:.2f},{1:.2f} l12,12 m0,-12 l-12,12\" stroke=\"#000\" "
                     "stroke-width=\"5\"/><path d=\"M{0:.2f},{1:.2f} l12,12 m0,-12 l-12,12\" stroke=\"#d00\" "
                     "stroke-width=\"3\"/><title>{2}</title></g>\n",
                     p.x() - 6, p.y() - 6, xml_escape(lg.failure_title));
  }
  // One row of keys, then the outcome; all inside the drawing's width.
  const double y = H + 16, x0 = 24;
  g += fmt::format("<g class=\"legend\" font-size=\"11\"><rect x=\"0\" y=\"{:.0f}\" width=\"{:.0f}\" height=\"{:.0f}\" "
                   "fill=\"#fff\"/>",
                   H, W, band);
  double x = x0;
  auto key = [&](const std::string& mark, const char* text) {
    g += fmt::format("<g transform=\"translate({:.1f},{:.1f})\">{}<text x=\"14\" y=\"4\">{}</text></g>", x, y, mark, text);
    x += 24 + 6.2 * std::char_traits<char>::length(text);
  };
  key("<circle r=\"5\" fill=\"#1f77b4\"/>", "start");
  key("<circle r=\"6\" fill=\"#2ca02c\" fill-opacity=\"0.18\" stroke=\"#2ca02c\" stroke-dasharray=\"4 2\"/>", "goal");
  key("<polygon points=\"0,-5 5,0 0,5 -5,0\" fill=\"#ff7f0e\" stroke=\"#7a3d00\"/>", "landmark");
  key(fmt::format("<line x1=\"-6\" y1=\"0\" x2=\"8\" y2=\"0\" stroke=\"{}\" stroke-width=\"2\"/>", xml_escape(lg.path_color)),
      "path");
  key("<circle r=\"4\" fill=\"#fff\" stroke=\"#d62728\" stroke-width=\"2\"/>", "command start");
  if (lg.failure) key("<path d=\"M-5,-5 l10,10 m0,-10 l-10,10\" stroke=\"#d00\" stroke-width=\"3\"/>", "failure point");
  std::string text = lg.outcome;
  const std::size_t fit = static_cast<std::size_t>(std::max(10.0, (W - 2 * x0) / 6.2));
  if (text.size() > fit) text = text.substr(0, fit - 3) + "...";
  g += fmt::format("<text class=\"outcome\" x=\"{:.1f}\" y=\"{:.1f}\" font-weight=\"bold\" fill=\"{}\">{}</text></g>\n", x0,
                   y + 18, lg.success ? "#1a6e1a" : "#b00000", xml_escape(text));
  return out + g + svg.substr(end);
}

}  // namespace deixis::render
