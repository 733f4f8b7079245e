#include "psoplan/io/svg.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "psoplan/geometry/predicates.h"

namespace psoplan {
namespace {

constexpr double kPlot = 560;  // the longer side of the plot area, in px
constexpr double kLeft = 64, kRight = 24, kTop = 48, kBottom = 48;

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

// An arc of a curve as drawn (doubles are plenty for a picture): the circle through its three
// points, and the signed angle from its start to its end (> 0 counter-clockwise).
struct DrawnArc {
  Point c;
  double radius = 0, start = 0, sweep = 0;
  bool degenerate = false;  // collinear points: drawn as a straight line
};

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

// Calls f(a, m, b, is_arc) for each piece of the curve: (a, -, b) for a segment.
template <class F>
void for_each_piece(const CurvedPath& curve, F f) {
  for (std::size_t i = 0; i + 1 < curve.size();) {
    const bool arc = curve[i + 1].arc_middle && i + 2 < curve.size();
    f(curve[i].p, curve[i + 1].p, curve[arc ? i + 2 : i + 1].p, arc);
    i += arc ? 2 : 1;
  }
}

// The curve's vertices, and points along its arcs so that bulges stay in the window.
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

// The world window: the bounds, or everything drawn plus a 5 % margin.
Box world_box(const Figure& f) {
  const Scenario& s = *f.scenario;
  if (s.bounds) return *s.bounds;
  Point seed = s.start ? *s.start : Point{0, 0};
  Box b{seed.x, seed.y, seed.x, seed.y};
  if (s.goal) extend(b, *s.goal);
  for (const Obstacle& o : s.obstacles) extend(b, o);
  if (f.cspace && f.cspace->extent()) {
    extend(b, *f.cspace->extent());
  }
  if (f.curve) extend_by_curve(b, *f.curve);
  else if (f.path)
    for (Point p : *f.path) extend(b, p);
  double m = 0.05 * std::max({b.xmax - b.xmin, b.ymax - b.ymin, 1e-9});
  return {b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m};
}

// 1, 2 or 5 times a power of ten, about eight ticks across the range.
double tick_step(double range) {
  double raw = range / 8, p = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

class Canvas {
 public:
  Canvas(const Box& world) : w_(world) {
    double sx = w_.xmax - w_.xmin, sy = w_.ymax - w_.ymin;
    scale_ = kPlot / std::max(sx, sy);
    width_ = sx * scale_;
    height_ = sy * scale_;
  }
  double X(double x) const { return kLeft + (x - w_.xmin) * scale_; }
  double Y(double y) const { return kTop + (w_.ymax - y) * scale_; }  // y points up
  double scale() const { return scale_; }
  double width() const { return width_; }
  double height() const { return height_; }
  const Box& world() const { return w_; }

  std::string ring_path(const Ring& ring) const {
    std::string d;
    for (std::size_t i = 0; i < ring.size(); ++i)
      d += (i ? " L" : "M") + num(X(ring[i].x)) + " " + num(Y(ring[i].y));
    return d + " Z ";
  }
  // "M x y L x y A rx ry 0 large sweep x y ...". SVG's sweep flag 1 is the direction of
  // growing angles in page coordinates, whose y points down: clockwise as seen. The figure
  // shows the world y up, so a world arc drawn clockwise (sweep < 0) takes flag 1.
  std::string curve_path(const CurvedPath& curve) const {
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
  std::string polygon_path(const Polygon& p) const {
    std::string d = ring_path(p.outer);
    for (const Ring& h : p.holes) d += ring_path(h);
    return d;
  }
  // A closed curve ring: L for straight pieces, A (elliptical arc, here a circle) for arcs.
  std::string curve_ring_path(const CurvedPath& ring) const {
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
  std::string curve_polygon_path(const CurvePolygon& p) const {
    std::string d = curve_ring_path(p.outer);
    for (const CurvedPath& h : p.holes) d += curve_ring_path(h);
    return d;
  }

 private:
  // " A rx ry 0 large sweep x y" for the arc from a through m to b (world coordinates). The
  // figure flips y, so a counter-clockwise arc in the world is drawn with sweep-flag 0.
  std::string arc(Point a, Point m, Point b) const {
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

 public:

 private:
  Box w_;
  double scale_, width_, height_;
};

void axes(std::ostringstream& o, const Canvas& c) {
  const Box& w = c.world();
  o << "<g font-family=\"Helvetica, Arial, sans-serif\" font-size=\"11\" fill=\"#000\">\n";
  auto ticks = [&](double lo, double hi, bool x_axis) {
    double step = tick_step(hi - lo);
    const double first = std::ceil(lo / step);
    for (int k = 0; k <= 40; ++k) {  // by index: a step below an ulp of lo must not loop forever
      double t = (first + k) * step;
      if (!(t <= hi + 1e-9 * step)) break;
      double v = std::abs(t) < 1e-12 * step ? 0 : t;
      char label[32];
      std::snprintf(label, sizeof label, "%g", v);
      if (x_axis) {
        double X = c.X(v), Y = kTop + c.height();
        o << "<line x1=\"" << num(X) << "\" y1=\"" << num(Y) << "\" x2=\"" << num(X) << "\" y2=\""
          << num(Y + 5) << "\" stroke=\"#000\"/>\n<text x=\"" << num(X) << "\" y=\"" << num(Y + 18)
          << "\" text-anchor=\"middle\">" << label << "</text>\n";
      } else {
        double X = kLeft, Y = c.Y(v);
        o << "<line x1=\"" << num(X - 5) << "\" y1=\"" << num(Y) << "\" x2=\"" << num(X) << "\" y2=\""
          << num(Y) << "\" stroke=\"#000\"/>\n<text x=\"" << num(X - 8) << "\" y=\"" << num(Y + 4)
          << "\" text-anchor=\"end\">" << label << "</text>\n";
      }
    }
  };
  ticks(w.xmin, w.xmax, true);
  ticks(w.ymin, w.ymax, false);
  o << "<text x=\"" << num(kLeft + c.width() / 2) << "\" y=\"" << num(kTop + c.height() + 38)
    << "\" text-anchor=\"middle\">x</text>\n";
  o << "<text x=\"" << num(kLeft - 44) << "\" y=\"" << num(kTop + c.height() / 2)
    << "\" text-anchor=\"middle\">y</text>\n</g>\n";
}

void marker(std::ostringstream& o, const Canvas& c, Point p, const char* label, const char* color) {
  o << "<circle cx=\"" << num(c.X(p.x)) << "\" cy=\"" << num(c.Y(p.y)) << "\" r=\"5\" fill=\""
    << color << "\" stroke=\"#000\" stroke-width=\"1\"/>\n";
  o << "<text x=\"" << num(c.X(p.x) + 8) << "\" y=\"" << num(c.Y(p.y) - 8)
    << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"13\" font-weight=\"bold\">"
    << label << "</text>\n";
}

}  // namespace

std::string render_svg(const Figure& f) {
  const Scenario& s = *f.scenario;
  const Canvas c(world_box(f));
  const double W = kLeft + c.width() + kRight, H = kTop + c.height() + kBottom;
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(W)
    << "\" height=\"" << num(H) << "\" viewBox=\"0 0 " << num(W) << " " << num(H) << "\">\n"
    << "<title>" << escape(f.title) << "</title>\n"
    << "<defs><clipPath id=\"plot\"><rect x=\"" << num(kLeft) << "\" y=\"" << num(kTop)
    << "\" width=\"" << num(c.width()) << "\" height=\"" << num(c.height())
    << "\"/></clipPath></defs>\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << num(W) << "\" height=\"" << num(H) << "\" fill=\"#fff\"/>\n"
    << "<text x=\"" << num(W / 2) << "\" y=\"28\" text-anchor=\"middle\" font-family=\"Helvetica, "
       "Arial, sans-serif\" font-size=\"15\">" << escape(f.title) << "</text>\n"
    << "<g clip-path=\"url(#plot)\">\n";
  if (f.grid)
    for (const GridLine& g : *f.grid) {
      if (!(g.lo <= g.hi)) continue;
      Point a = g.at(g.lo), b = g.at(g.hi);
      o << "<line x1=\"" << num(c.X(a.x)) << "\" y1=\"" << num(c.Y(a.y)) << "\" x2=\"" << num(c.X(b.x))
        << "\" y2=\"" << num(c.Y(b.y)) << "\" stroke=\"#8fb3d9\" stroke-width=\"0.5\"/>\n";
    }
  // the C-space: the true disk's (curve polygons) in model disk, the k-gon's in model kgon
  const char* cspace_style = "\" fill=\"#d9d9d9\" fill-rule=\"evenodd\" stroke=\"#555\" stroke-width=\"1\" "
                             "stroke-dasharray=\"4 3\"/>\n";
  if (f.cspace && f.cspace->options().model == CSpaceModel::disk)
    for (const CurvePolygon& p : f.cspace->disk_union()) o << "<path d=\"" << c.curve_polygon_path(p) << cspace_style;
  else if (f.cspace)
    for (const Polygon& p : f.cspace->exact_union()) o << "<path d=\"" << c.polygon_path(p) << cspace_style;
  for (const Obstacle& ob : s.obstacles) {
    if (ob.kind == Obstacle::Kind::circle) {
      o << "<circle cx=\"" << num(c.X(ob.circle.center.x)) << "\" cy=\"" << num(c.Y(ob.circle.center.y))
        << "\" r=\"" << num(ob.circle.radius * c.scale()) << "\" fill=\"#222\"/>\n";
      continue;
    }
    for (const Polygon& p : ob.polygons)
      o << "<path d=\"" << c.polygon_path(p) << "\" fill=\"#222\" fill-rule=\"evenodd\"/>\n";
  }
  if (f.curve && !f.curve->empty()) {
    o << "<path fill=\"none\" stroke=\"#d7191c\" stroke-width=\"2\" stroke-linejoin=\"round\" d=\"" << c.curve_path(*f.curve)
      << "\"/>\n";
  } else if (f.path && !f.path->empty()) {
    o << "<polyline fill=\"none\" stroke=\"#d7191c\" stroke-width=\"2\" stroke-linejoin=\"round\" points=\"";
    for (Point p : *f.path) o << num(c.X(p.x)) << "," << num(c.Y(p.y)) << " ";
    o << "\"/>\n";
  }
  if (s.start && s.robot_radius && *s.robot_radius > 0)
    o << "<circle cx=\"" << num(c.X(s.start->x)) << "\" cy=\"" << num(c.Y(s.start->y)) << "\" r=\""
      << num(*s.robot_radius * c.scale()) << "\" fill=\"none\" stroke=\"#1a9641\" stroke-width=\"1\"/>\n";
  o << "</g>\n";
  o << "<rect x=\"" << num(kLeft) << "\" y=\"" << num(kTop) << "\" width=\"" << num(c.width())
    << "\" height=\"" << num(c.height()) << "\" fill=\"none\" stroke=\"#000\"/>\n";
  axes(o, c);
  if (s.start) marker(o, c, *s.start, "SP", "#1a9641");
  if (s.goal) marker(o, c, *s.goal, "GP", "#2c7bb6");
  o << "</svg>\n";
  return o.str();
}

}  // namespace psoplan

namespace psoplan {

std::string render_convergence_svg(const std::vector<double>& series, const std::string& title,
                                   bool log_scale) {
  constexpr double W = 640, H = 400, L = 80, R = 24, T = 48, B = 56;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : series)
    if (std::isfinite(v) && (!log_scale || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
       "version=\"1.1\" width=\"640\" height=\"400\" viewBox=\"0 0 640 400\">\n<title>"
    << escape(title) << "</title>\n<rect width=\"640\" height=\"400\" fill=\"#fff\"/>\n"
    << "<text x=\"320\" y=\"28\" text-anchor=\"middle\" font-family=\"Helvetica, Arial, sans-serif\" "
       "font-size=\"15\">" << escape(title) << "</text>\n"
    << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\"" << H - T - B
    << "\" fill=\"none\" stroke=\"#000\"/>\n";
  o << "<g font-family=\"Helvetica, Arial, sans-serif\" font-size=\"11\">\n";
  o << "<text x=\"" << num(L + (W - L - R) / 2) << "\" y=\"" << H - 14
    << "\" text-anchor=\"middle\">iteration</text>\n<text x=\"18\" y=\"" << num(T + (H - T - B) / 2)
    << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " << num(T + (H - T - B) / 2) << ")\">best cost"
    << (log_scale ? " (log scale)" : "") << "</text>\n";
  if (std::isfinite(lo) && series.size() > 0) {
    auto f = [&](double v) { return log_scale ? std::log10(v) : v; };
    double flo = f(lo), fhi = f(hi);
    if (fhi - flo < 1e-12 * std::max(1.0, std::abs(fhi))) flo -= 0.5, fhi += 0.5;
    const double n = std::max<double>(1, series.size() - 1);
    auto X = [&](double i) { return L + i / n * (W - L - R); };
    auto Y = [&](double v) { return T + (fhi - f(v)) / (fhi - flo) * (H - T - B); };
    for (int k = 0; k <= 4; ++k) {
      double fv = flo + (fhi - flo) * k / 4, v = log_scale ? std::pow(10, fv) : fv;
      char label[32];
      std::snprintf(label, sizeof label, "%.6g", v);
      double y = T + (fhi - fv) / (fhi - flo) * (H - T - B);
      o << "<line x1=\"" << L - 5 << "\" y1=\"" << num(y) << "\" x2=\"" << L << "\" y2=\"" << num(y)
        << "\" stroke=\"#000\"/><text x=\"" << L - 8 << "\" y=\"" << num(y + 4)
        << "\" text-anchor=\"end\">" << label << "</text>\n";
    }
    for (int k = 0; k <= 4; ++k) {
      double i = n * k / 4;
      o << "<line x1=\"" << num(X(i)) << "\" y1=\"" << H - B << "\" x2=\"" << num(X(i)) << "\" y2=\""
        << H - B + 5 << "\" stroke=\"#000\"/><text x=\"" << num(X(i)) << "\" y=\"" << H - B + 18
        << "\" text-anchor=\"middle\">" << std::lround(i + 1) << "</text>\n";
    }
    o << "<polyline fill=\"none\" stroke=\"#d7191c\" stroke-width=\"2\" points=\"";
    for (std::size_t i = 0; i < series.size(); ++i)
      if (std::isfinite(series[i]) && (!log_scale || series[i] > 0))
        o << num(X(i)) << "," << num(Y(series[i])) << " ";
    o << "\"/>\n";
  } else {
    o << "<text x=\"320\" y=\"200\" text-anchor=\"middle\">"
      << (series.empty() ? "no PSO iterations ran: the guide route needed no search" : "no feasible particle")
      << "</text>\n";
  }
  o << "</g>\n</svg>\n";
  return o.str();
}

}  // namespace psoplan
