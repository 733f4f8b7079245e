// What every figure draws with: the definitions of svg_drawing.h.
#include "svg_drawing.h"

#include "psoplan/geometry/predicates.h"

namespace psoplan::svg_drawing {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') o += '?';
    else o += c;
  }
  return o;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

DrawnArc drawn_arc(Point a, Point m, Point b) {
  DrawnArc arc;
  const int turn = orientation(a, m, b);
  // the circumcentre, relative to a
  const double mx = m.x - a.x, my = m.y - a.y, bx = b.x - a.x, by = b.y - a.y;
  const double d = 2 * (mx * by - my * bx);
  if (turn == 0 || d == 0) return arc.degenerate = true, arc;
  const double m2 = mx * mx + my * my, b2 = bx * bx + by * by;
  arc.c = {a.x + (by * m2 - my * b2) / d, a.y + (mx * b2 - bx * m2) / d};
  arc.radius = distance(arc.c, a);
  arc.start = std::atan2(a.y - arc.c.y, a.x - arc.c.x);
  double sweep = std::atan2(b.y - arc.c.y, b.x - arc.c.x) - arc.start;
  if (turn > 0 && sweep <= 0) sweep += 2 * M_PI;
  if (turn < 0 && sweep >= 0) sweep -= 2 * M_PI;
  arc.sweep = sweep;
  return arc;
}

void extend_by_curve(Box& b, const CurvedPath& curve) {
  for (const CurveVertex& v : curve) extend(b, v.p);
  for_each_piece(curve, [&](Point a, Point m, Point e, bool is_arc) {
    if (!is_arc) return;
    const DrawnArc arc = drawn_arc(a, m, e);
    if (arc.degenerate) return;
    for (int k = 1; k < 32; ++k) {
      const double t = arc.start + arc.sweep * k / 32;
      extend(b, Point{arc.c.x + arc.radius * std::cos(t), arc.c.y + arc.radius * std::sin(t)});
    }
  });
}

const Colours& colours(Palette p) {
  static const Colours okabe_ito{"#333333", "#dddddd", "#666666", "#56b4e9", "#e69f00", "#56b4e9", "#009e73", "#cc79a7",
                                 {"#d55e00", "#0072b2", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#f0e442"}};
  static const Colours grayscale{"#333333", "#e4e4e4", "#777777", "#aaaaaa", "#ffffff", "#000000", "#000000", "#999999",
                                 {"#000000", "#000000", "#444444", "#000000", "#444444", "#000000", "#444444", "#000000"}};
  static const Colours classic{"#222222", "#d9d9d9", "#555555", "#8fb3d9", "#1a9641", "#2c7bb6", "#1a9641", "#fdae61",
                               {"#d7191c", "#2c7bb6", "#1a9641", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#f0e442"}};
  switch (p) {
    case Palette::grayscale: return grayscale;
    case Palette::classic: return classic;
    case Palette::okabe_ito: break;
  }
  return okabe_ito;
}

PathStyle path_style(Palette p, std::size_t k) {
  return {colours(p).paths[k % 8], kDashes[k % kDashes.size()], kMarks[k % kMarks.size()]};
}

std::string dash_attribute(const char* dash) {
  return *dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : std::string();
}

std::string mark_svg(Mark m, double x, double y, const char* fill, double size) {
  const double h = size;
  std::ostringstream o;
  auto at = [&](double dx, double dy) { return num(x + dx) + " " + num(y + dy); };
  switch (m) {
    case Mark::circle:
      o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(h) << "\"";
      break;
    case Mark::square:
      o << "<rect x=\"" << num(x - h) << "\" y=\"" << num(y - h) << "\" width=\"" << num(2 * h) << "\" height=\"" << num(2 * h) << "\"";
      break;
    case Mark::triangle:
      o << "<path d=\"M" << at(0, -1.2 * h) << " L" << at(1.1 * h, 0.8 * h) << " L" << at(-1.1 * h, 0.8 * h) << " Z\"";
      break;
    case Mark::triangle_down:
      o << "<path d=\"M" << at(0, 1.2 * h) << " L" << at(1.1 * h, -0.8 * h) << " L" << at(-1.1 * h, -0.8 * h) << " Z\"";
      break;
    case Mark::diamond:
      o << "<path d=\"M" << at(0, -1.3 * h) << " L" << at(1.3 * h, 0) << " L" << at(0, 1.3 * h) << " L" << at(-1.3 * h, 0) << " Z\"";
      break;
    case Mark::cross:
      o << "<path d=\"M" << at(-h, -h) << " L" << at(h, h) << " M" << at(-h, h) << " L" << at(h, -h)
        << "\" stroke=\"" << fill << "\" stroke-width=\"1.6\" fill=\"none\"/>\n";
      return o.str();
  }
  o << " fill=\"" << fill << "\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n";
  return o.str();
}

std::string fixed_label(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals), v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos) return "0";  // no "-0"
  return s;
}

double nice_step(double range, int target) {
  const double raw = range / std::max(1, target);
  const double p = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw * 0.999) return m * p;
  return 10 * p;
}

std::vector<Tick> ticks_at_step(double lo, double hi, double step) {
  std::vector<Tick> out;
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  if (!(last - first <= 60)) return out;
  const int decimals = static_cast<int>(std::max(0.0, -std::floor(std::log10(step) + 1e-9)));
  // by index: where a step is below an ulp of lo, first + 1 == first and a "++k" never ends
  for (int i = 0; i <= static_cast<int>(last - first); ++i) {
    const double v = (first + i) * step;
    if (out.empty() || v > out.back().value) out.push_back({v, fixed_label(v, decimals)});
  }
  return out;
}

int tick_count(double lo, double hi, double step) {
  return static_cast<int>(std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9)) + 1;
}

double smaller_step(double step) {
  const double p = std::pow(10, std::floor(std::log10(step) + 1e-9)), m = step / p;
  return m > 4.5 ? 2 * p : m > 1.5 ? p : 0.5 * p;
}

double shared_step(const Box& w, double plot_w, double plot_h) {
  double step = std::min(nice_step(w.xmax - w.xmin, std::max(2, static_cast<int>(plot_w / 70))),
                         nice_step(w.ymax - w.ymin, std::max(2, static_cast<int>(plot_h / 55))));
  for (int i = 0; i < 12 && (tick_count(w.xmin, w.xmax, step) < 3 || tick_count(w.ymin, w.ymax, step) < 3); ++i)
    step = smaller_step(step);
  return step;
}

double text_width(const std::string& s, double font) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xc0) != 0x80;  // UTF-8: count characters, not bytes
  return 0.56 * font * static_cast<double>(chars);
}

double fit_width(const std::string& s, double font, bool bold) {
  double ems = 0;
  for (unsigned char c : s)
    if ((c & 0xc0) != 0x80) ems += c >= 32 && c < 127 ? kCharWidths[c - 32] / 1000.0 : 1.0;
  return std::max(text_width(s, font), ems * (bold ? 1.07 : 1.0) * font);
}

std::vector<std::string> wrap_words(const std::string& text, double width, double font) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (!lines.empty() && fit_width(lines.back() + " " + word, font) <= width) lines.back() += " " + word;
    else lines.push_back(word);
  }
  if (lines.empty()) lines.emplace_back();
  return lines;
}

FittedText fit_text(const std::string& text, double width, double font, int max_lines) {
  for (double f = font; f >= std::max(kMinFont, 0.8 * font) - 1e-9; f -= 0.5)
    if (fit_width(text, f) <= width) return {{text}, f, false};
  for (double f = font; f >= kMinFont - 1e-9; f -= 0.5) {
    std::vector<std::string> lines = wrap_words(text, width, f);
    bool fits = static_cast<int>(lines.size()) <= max_lines;
    for (const std::string& l : lines) fits = fits && fit_width(l, f) <= width;
    if (fits) return {lines, f, false};
  }
  // cut: fill the lines character by character (UTF-8 whole), the last ending in "..."
  FittedText t{{}, kMinFont, true};
  std::size_t at = 0;
  while (at < text.size() && static_cast<int>(t.lines.size()) < max_lines) {
    const bool last = static_cast<int>(t.lines.size()) + 1 == max_lines;
    std::string line;
    while (at < text.size()) {
      std::size_t next = at + 1;
      while (next < text.size() && (static_cast<unsigned char>(text[next]) & 0xc0) == 0x80) ++next;
      const std::string longer = line + text.substr(at, next - at);
      if (fit_width(last ? longer + "..." : longer, kMinFont) > width && !line.empty()) break;
      line = longer, at = next;
    }
    t.lines.push_back(last && at < text.size() ? line + "..." : line);
  }
  t.cut = at < text.size();
  return t;
}

std::string text_lines_svg(const FittedText& t, double x, double y, const char* anchor, const std::string& extra) {
  std::string o;
  for (std::size_t i = 0; i < t.lines.size(); ++i)
    o += "<text x=\"" + num(x) + "\" y=\"" + num(y + static_cast<double>(i) * 1.2 * t.font) + "\"" +
         (*anchor ? std::string(" text-anchor=\"") + anchor + "\"" : std::string()) + extra + ">" + escape(t.lines[i]) + "</text>\n";
  return o;
}

PageRect text_box(const std::string& text, double x, double baseline, double font, bool end_anchor, bool bold) {
  const double w = fit_width(text, font, bold);
  return {end_anchor ? x - w : x, baseline - 0.8 * font, end_anchor ? x : x + w, baseline + 0.25 * font};
}

EndpointLabel endpoint_label_at(const Canvas& c, Point p, const char* text) {
  const double x = c.X(p.x), y = c.Y(p.y), w = fit_width(text, kLabelFont, true);
  const bool left = x + 7 + w > c.left() + c.width(), down = y - 7 - kLabelFont < c.top();
  EndpointLabel l{left ? x - 7 : x + 7, down ? y + 7 + kLabelFont : y - 7, left, {}};
  l.box = text_box(text, l.x, l.baseline, kLabelFont, left, true);
  return l;
}

std::vector<EndpointLabel> endpoint_label_places(const Canvas& c, Point p, const char* text) {
  std::vector<EndpointLabel> places{endpoint_label_at(c, p, text)};
  const double x = c.X(p.x), y = c.Y(p.y);
  const double w = fit_width(text, kLabelFont, true);
  for (double g : {7.0, 11.0, 16.0, 23.0, 32.0, 45.0, 64.0}) {  // (farther: past a robot disk drawn at the marker)
    for (bool down : {false, true})
      for (bool left : {false, true}) places.push_back({left ? x - g : x + g, down ? y + g + kLabelFont : y - g, left, {}});
    for (bool left : {false, true}) places.push_back({left ? x - g : x + g, y + 0.35 * kLabelFont, left, {}});
    for (bool down : {false, true}) places.push_back({x - w / 2, down ? y + g + kLabelFont : y - g, false, {}});
  }
  for (EndpointLabel& l : places) l.box = text_box(text, l.x, l.baseline, kLabelFont, l.end_anchor, true);
  return places;
}

std::vector<std::vector<std::size_t>> legend_rows(const std::vector<LegendEntry>& entries, double width) {
  std::vector<std::vector<std::size_t>> rows;
  double x = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double w = kSwatch + kSwatchGap + text_width(entries[i].text, kLegendFont);
    if (rows.empty() || (x > 0 && x + w > width)) rows.emplace_back(), x = 0;
    rows.back().push_back(i);
    x += w + kEntryGap;
  }
  return rows;
}

double curve_length(const CurvedPath& curve) {
  double total = 0;
  for_each_piece(curve, [&](Point a, Point m, Point b, bool is_arc) {
    const DrawnArc arc = is_arc ? drawn_arc(a, m, b) : DrawnArc{};
    total += is_arc && !arc.degenerate ? arc.radius * std::abs(arc.sweep) : distance(a, b);
  });
  return total;
}

std::vector<Point> points_along(const std::vector<Point>& path, int count) {
  std::vector<Point> out;
  const double total = path_length(path);
  if (path.size() < 2 || !(total > 0)) return out;
  double walked = 0;
  std::size_t i = 0;
  for (int k = 1; k <= count; ++k) {
    const double want = total * k / (count + 1);
    while (i + 1 < path.size() && walked + distance(path[i], path[i + 1]) < want) walked += distance(path[i], path[i + 1]), ++i;
    if (i + 1 >= path.size()) break;
    const double seg = distance(path[i], path[i + 1]), t = seg > 0 ? (want - walked) / seg : 0;
    out.push_back({path[i].x + t * (path[i + 1].x - path[i].x), path[i].y + t * (path[i + 1].y - path[i].y)});
  }
  return out;
}

std::vector<Point> drawn_points(const FigurePath& p) {
  if (p.curve.empty()) return p.points;
  std::vector<Point> out{p.curve.front().p};
  for_each_piece(p.curve, [&](Point a, Point m, Point b, bool is_arc) {
    const DrawnArc arc = is_arc ? drawn_arc(a, m, b) : DrawnArc{};
    if (is_arc && !arc.degenerate)
      for (int k = 1; k < 16; ++k) {
        const double t = arc.start + arc.sweep * k / 16;
        out.push_back({arc.c.x + arc.radius * std::cos(t), arc.c.y + arc.radius * std::sin(t)});
      }
    out.push_back(b);
  });
  return out;
}

Box world_box(const Figure& f) {
  const Scene s = scene_of(f);
  if (f.style.crop) {
    Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const FigurePath& p : f.paths)
      for (Point q : drawn_points(p)) extend(b, q);
    if (s.start) extend(b, *s.start);
    if (s.goal) extend(b, *s.goal);
    if (!(b.xmin <= b.xmax)) throw InputError("--crop: there is no path to crop to");
    const double r = s.robot_radius.value_or(0);
    const double m = std::max({0.08 * std::max(b.xmax - b.xmin, b.ymax - b.ymin), 3 * r, 1e-9});
    return {b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m};
  }
  if (s.bounds && !f.world->has_motion()) return *s.bounds;
  if (s.bounds) {  // the bounds, grown to hold each mover at each of its keys when one leaves them
    Box b = *s.bounds;
    for (const MovingObstacle& m : f.world->moving_obstacles())
      for (const MotionKey& key : m.motion) extend(b, translated(m.shape, {key.dx, key.dy}));
    if (b.xmin == s.bounds->xmin && b.ymin == s.bounds->ymin && b.xmax == s.bounds->xmax && b.ymax == s.bounds->ymax) return b;
    const double m = 0.05 * std::max({b.xmax - b.xmin, b.ymax - b.ymin});
    return {b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m};
  }
  Point seed = s.start ? *s.start : Point{0, 0};
  Box b{seed.x, seed.y, seed.x, seed.y};
  if (s.goal) extend(b, *s.goal);
  for (const Obstacle& o : s.obstacles) extend(b, o);
  for (const MovingObstacle& m : f.world->moving_obstacles())  // where each is at each of its keys
    for (const MotionKey& key : m.motion) extend(b, translated(m.shape, {key.dx, key.dy}));
  if (f.cspace && f.cspace->extent()) extend(b, *f.cspace->extent());
  for (const FigurePath& p : f.paths) {
    if (!p.curve.empty()) extend_by_curve(b, p.curve);
    for (Point q : p.points) extend(b, q);
  }
  double m = 0.05 * std::max({b.xmax - b.xmin, b.ymax - b.ymin, 1e-9});
  return {b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m};
}

std::string obstacle_svg(const Canvas& c, const Obstacle& ob, const std::string& paint) {
  if (ob.kind == Obstacle::Kind::circle)
    return "<circle cx=\"" + num(c.X(ob.circle.center.x)) + "\" cy=\"" + num(c.Y(ob.circle.center.y)) + "\" r=\"" +
           num(ob.circle.radius * c.scale()) + "\" " + paint + "/>\n";
  std::string o;
  for (const Polygon& p : ob.polygons) o += "<path d=\"" + c.polygon_path(p) + "\" " + paint + " fill-rule=\"evenodd\"/>\n";
  return o;
}

void draw_movers_at(std::ostringstream& o, const Canvas& c, const World& w, double t, const Colours& k) {
  const std::string paint = std::string("fill=\"") + k.mover + "\" stroke=\"" + k.obstacle + "\" stroke-width=\"0.8\"";
  for (const MovingObstacle& m : w.moving_obstacles()) o << obstacle_svg(c, translated(m.shape, offset_at(m.motion, t)), paint);
}

std::string polyline_svg(const Canvas& c, const std::vector<Point>& path, const char* colour, double width, const char* extra) {
  std::ostringstream o;
  o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << num(width)
    << "\" stroke-linejoin=\"round\"" << extra << " points=\"";
  for (Point p : path) o << num(c.X(p.x)) << "," << num(c.Y(p.y)) << " ";
  o << "\"/>\n";
  return o.str();
}

std::string Canvas::ring_path(const Ring& ring) const {
  std::string d;
  for (std::size_t i = 0; i < ring.size(); ++i)
    d += (i ? " L" : "M") + num(X(ring[i].x)) + " " + num(Y(ring[i].y));
  return d + " Z ";
}

std::string Canvas::curve_path(const CurvedPath& curve) const {
  std::string d = "M" + num(X(curve[0].p.x)) + " " + num(Y(curve[0].p.y));
  for_each_piece(curve, [&](Point a, Point m, Point b, bool is_arc) {
    const std::string to = num(X(b.x)) + " " + num(Y(b.y));
    const DrawnArc arc = is_arc ? drawn_arc(a, m, b) : DrawnArc{};
    if (!is_arc || arc.degenerate) {
      d += " L" + to;
      return;
    }
    const std::string r = num(arc.radius * scale_);
    d += " A" + r + " " + r + " 0 " + (std::abs(arc.sweep) > M_PI ? "1 " : "0 ") + (arc.sweep < 0 ? "1 " : "0 ") + to;
  });
  return d;
}

std::string Canvas::polygon_path(const Polygon& p) const {
  std::string d = ring_path(p.outer);
  for (const Ring& h : p.holes) d += ring_path(h);
  return d;
}

std::string Canvas::curve_ring_path(const CurvedPath& ring) const {
  std::string d;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point p = ring[i].p;
    if (i == 0) {
      d += "M" + num(X(p.x)) + " " + num(Y(p.y));
    } else if (ring[i].arc_middle && i + 1 < n) {
      d += arc(ring[i - 1].p, p, ring[i + 1].p);
      ++i;
    } else {
      d += " L" + num(X(p.x)) + " " + num(Y(p.y));
    }
  }
  return d + " Z ";
}

std::string Canvas::curve_polygon_path(const CurvePolygon& p) const {
  std::string d = curve_ring_path(p.outer);
  for (const CurvedPath& h : p.holes) d += curve_ring_path(h);
  return d;
}

std::string Canvas::arc(Point a, Point m, Point b) const {
  const double ax = X(a.x), ay = Y(a.y), mx = X(m.x), my = Y(m.y), bx = X(b.x), by = Y(b.y);
  const double cross = (mx - ax) * (by - ay) - (my - ay) * (bx - ax);  // in screen coordinates
  const std::string to = num(bx) + " " + num(by);
  if (cross == 0) return " L" + to;
  // circumcentre of the three screen points, relative to a
  const double px = mx - ax, py = my - ay, qx = bx - ax, qy = by - ay;
  const double d = 2 * cross, p2 = px * px + py * py, q2 = qx * qx + qy * qy;
  const double cx = ax + (qy * p2 - py * q2) / d, cy = ay + (px * q2 - qx * p2) / d;
  const double radius = std::hypot(ax - cx, ay - cy);
  // the arc is large when the centre lies on the middle point's side of the chord
  const double side_m = (bx - ax) * (my - ay) - (by - ay) * (mx - ax);
  const double side_c = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const bool large = side_m * side_c > 0;
  // screen y points down: a positive cross product here turns clockwise on the page, which
  // is SVG's positive-angle direction (sweep-flag 1)
  const bool sweep = cross > 0;
  return " A" + num(radius) + " " + num(radius) + " 0 " + (large ? "1 " : "0 ") + (sweep ? "1 " : "0 ") + to;
}

std::string length_text(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

std::string size_attributes(const FigureStyle& st, double width_px, double height_px) {
  const bool mm = (st.width && st.width->mm) || (!st.width && st.height && st.height->mm);
  if (!mm) return "width=\"" + num(width_px) + "\" height=\"" + num(height_px) + "\"";
  return "width=\"" + num(width_px * 25.4 / 96) + "mm\" height=\"" + num(height_px * 25.4 / 96) + "mm\"";
}

}  // namespace psoplan::svg_drawing
