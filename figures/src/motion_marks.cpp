// The marks of moving scenes beside their shapes: courses, stops and their time labels, placed
// where they cover nothing else drawn (motion_marks.h).
#include "motion_marks.h"

namespace psoplan::svg_drawing {
namespace {

PageRect box_of(const std::vector<Point>& page) {
  PageRect b{page.front().x, page.front().y, page.front().x, page.front().y};
  for (Point p : page) b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
  return b;
}

bool inside(const PageRect& r, Point p) { return r.x0 <= p.x && p.x <= r.x1 && r.y0 <= p.y && p.y <= r.y1; }

// Does the segment a-b meet the rectangle (Liang-Barsky: clip its parameter to each slab)?
bool segment_meets(const PageRect& r, Point a, Point b) {
  double lo = 0, hi = 1;
  const double d[2] = {b.x - a.x, b.y - a.y}, from[2] = {a.x, a.y}, min[2] = {r.x0, r.y0}, max[2] = {r.x1, r.y1};
  for (int i = 0; i < 2; ++i) {
    if (d[i] == 0) {
      if (from[i] < min[i] || from[i] > max[i]) return false;
      continue;
    }
    double t0 = (min[i] - from[i]) / d[i], t1 = (max[i] - from[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0), hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

bool line_meets(const PageRect& r, const std::vector<Point>& line) {
  if (line.size() == 1) return inside(r, line.front());
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    if (segment_meets(r, line[i], line[i + 1])) return true;
  return false;
}

// Even-odd over the polygon's rings.
bool inside_rings(Point p, const std::vector<std::vector<Point>>& rings) {
  bool in = false;
  for (const std::vector<Point>& ring : rings)
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      if ((ring[i].y > p.y) != (ring[j].y > p.y) &&
          p.x < ring[j].x + (p.y - ring[j].y) * (ring[i].x - ring[j].x) / (ring[i].y - ring[j].y))
        in = !in;
  return in;
}

std::string time_text(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", t);
  return b;
}

// The centre of the shape's box: the point a course follows.
Point reference_point(const Obstacle& shape) {
  if (shape.kind == Obstacle::Kind::circle) return shape.circle.center;
  Box b{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  extend(b, shape);
  return {(b.xmin + b.xmax) / 2, (b.ymin + b.ymax) / 2};
}

// Labels for at most this many stops of one track are tried (a motion of 100,000 keys is drawn
// whole, its times labelled at evenly spaced stops): the first and the last among them.
constexpr std::size_t kMaxLabelled = 400;

std::size_t label_stops(std::ostringstream& o, const Canvas& c, const std::vector<Stop>& stops, const char* colour,
                        LabelPlacer& placer) {
  const std::size_t n = stops.size(), every = n > kMaxLabelled ? (n + kMaxLabelled - 1) / kMaxLabelled : 1;
  std::size_t unlabelled = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % every != 0 && i + 1 != n) {
      ++unlabelled;
      continue;
    }
    const std::string text = stop_label(stops[i]);
    const auto at = placer.place(text, c.X(stops[i].at.x), c.Y(stops[i].at.y), kTickFont);
    if (!at) {
      ++unlabelled;
      continue;
    }
    if (at->leader)
      o << "<line x1=\"" << num(c.X(stops[i].at.x)) << "\" y1=\"" << num(c.Y(stops[i].at.y)) << "\" x2=\"" << num(at->leader->x)
        << "\" y2=\"" << num(at->leader->y) << "\" stroke=\"" << colour << "\" stroke-width=\"0.6\"/>\n";
    o << "<text class=\"time-label\" x=\"" << num(at->x) << "\" y=\"" << num(at->baseline) << "\""
      << (at->end_anchor ? " text-anchor=\"end\"" : "") << " font-family=\"" << kFontFamily << "\" font-size=\""
      << num(kTickFont) << "\" fill=\"" << colour << "\">" << escape(text) << "</text>\n";
  }
  return unlabelled;
}

}  // namespace

void LabelPlacer::avoid(const Obstacle& shape) {
  if (shape.kind == Obstacle::Kind::circle) {
    discs_.push_back({{c_.X(shape.circle.center.x), c_.Y(shape.circle.center.y)}, shape.circle.radius * c_.scale()});
    return;
  }
  for (const Polygon& p : shape.polygons) {
    std::vector<PageRing> rings;
    auto add = [&](const psoplan::Ring& ring) {
      if (ring.empty()) return;
      PageRing pr;
      for (Point q : ring) pr.page.push_back({c_.X(q.x), c_.Y(q.y)});
      pr.box = box_of(pr.page);
      rings.push_back(std::move(pr));
    };
    add(p.outer);
    for (const psoplan::Ring& h : p.holes) add(h);
    if (!rings.empty()) shapes_.push_back(std::move(rings));
  }
}

void LabelPlacer::avoid_line(const std::vector<Point>& world_points) {
  std::vector<Point> page;
  for (Point p : world_points) page.push_back({c_.X(p.x), c_.Y(p.y)});
  if (!page.empty()) lines_.push_back(std::move(page));
}

bool LabelPlacer::is_free(const PageRect& r) const {
  if (r.x0 < c_.left() || r.y0 < c_.top() || r.x1 > c_.left() + c_.width() || r.y1 > c_.top() + c_.height()) return false;
  for (const PageRect& t : taken_)
    if (t.overlaps(r)) return false;
  for (const Disc& d : discs_) {
    const double dx = std::clamp(d.centre.x, r.x0, r.x1) - d.centre.x, dy = std::clamp(d.centre.y, r.y0, r.y1) - d.centre.y;
    if (dx * dx + dy * dy < d.radius * d.radius) return false;
  }
  for (const std::vector<PageRing>& shape : shapes_) {
    if (!shape.front().box.overlaps(r)) continue;
    std::vector<std::vector<Point>> rings;
    for (const PageRing& ring : shape) {
      if (inside(r, ring.page.front())) return false;  // a ring inside the box
      std::vector<Point> closed = ring.page;
      closed.push_back(ring.page.front());
      if (line_meets(r, closed)) return false;
      rings.push_back(ring.page);
    }
    if (inside_rings({r.x0, r.y0}, rings)) return false;  // the box inside the shape
  }
  for (const std::vector<Point>& line : lines_)
    if (line_meets(r, line)) return false;
  return true;
}

std::optional<LabelPlacer::Placed> LabelPlacer::place(const std::string& text, double ax, double ay, double font) {
  // beside the anchor, then farther out (past the shape the anchor is in: a mover's centre, the
  // robot's start), with a leader line from the anchor; right, left, above and below
  for (double g : {5.0, 9.0, 14.0, 20.0, 28.0, 38.0, 50.0, 65.0}) {
    const double w = fit_width(text, font);
    const Placed candidates[] = {{ax + g, ay + 0.3 * font, false, {}},
                                 {ax - g, ay + 0.3 * font, true, {}},
                                 {ax + 0.7 * g, ay - 0.7 * g, false, {}},
                                 {ax - 0.7 * g, ay - 0.7 * g, true, {}},
                                 {ax + 0.7 * g, ay + 0.7 * g + 0.8 * font, false, {}},
                                 {ax - 0.7 * g, ay + 0.7 * g + 0.8 * font, true, {}},
                                 {ax - w / 2, ay - g, false, {}},
                                 {ax - w / 2, ay + g + 0.8 * font, false, {}}};
    for (Placed p : candidates) {
      const PageRect box = text_box(text, p.x, p.baseline, font, p.end_anchor);
      if (!is_free(box)) continue;
      taken_.push_back(box);
      if (g > 5) p.leader = Point{std::clamp(ax, box.x0, box.x1), std::clamp(ay, box.y0, box.y1)};
      return p;
    }
  }
  return std::nullopt;
}

std::vector<Stop> stops_of(const TimedPath& track) {
  std::vector<Stop> stops;
  for (const TimedPoint& q : track) {
    if (!stops.empty() && stops.back().at == q.p()) stops.back().to = q.t;
    else stops.push_back({q.p(), q.t, q.t});
  }
  return stops;
}

std::string stop_label(const Stop& s) {
  return s.from == s.to ? time_text(s.from) + " s" : time_text(s.from) + "\xE2\x80\x93" + time_text(s.to) + " s";
}

std::size_t draw_courses(std::ostringstream& o, const Canvas& c, const World& w, const Colours& k, LabelPlacer& placer) {
  std::vector<std::vector<Stop>> all;
  for (const MovingObstacle& m : w.moving_obstacles()) {  // the lines and dots first: no label covers one
    const Point ref = reference_point(m.shape);
    TimedPath track;
    for (const MotionKey& key : m.motion) track.push_back({ref.x + key.dx, ref.y + key.dy, key.t});
    all.push_back(stops_of(track));
    if (all.back().size() > 1) {
      o << polyline_svg(c, timed_points(track), k.obstacle, 1, " stroke-dasharray=\"4 2\"");
      placer.avoid_line(timed_points(track));
    }
    for (const Stop& s : all.back()) {
      o << "<circle cx=\"" << num(c.X(s.at.x)) << "\" cy=\"" << num(c.Y(s.at.y)) << "\" r=\"2\" fill=\"" << k.obstacle << "\"/>\n";
      placer.avoid(PageRect{c.X(s.at.x) - 2, c.Y(s.at.y) - 2, c.X(s.at.x) + 2, c.Y(s.at.y) + 2});
    }
  }
  std::size_t unlabelled = 0;
  for (const std::vector<Stop>& stops : all) unlabelled += label_stops(o, c, stops, k.obstacle, placer);
  return unlabelled;
}

namespace {

LabelPlacer placer_for(const Canvas& c, const Figure& page) {
  LabelPlacer placer(c);
  for (const Obstacle& ob : page.world->obstacles()) placer.avoid(ob);
  const std::pair<const std::optional<Point>*, const char*> ends[] = {{&page.start, "SP"}, {&page.goal, "GP"}};
  for (const auto& [p, name] : ends) {
    if (!*p) continue;
    const double x = c.X((*p)->x), y = c.Y((*p)->y);
    placer.avoid(PageRect{x - 5, y - 5, x + 5, y + 5});
    placer.avoid(endpoint_label_at(c, **p, name).box);
  }
  return placer;
}

}  // namespace

void draw_motion_marks(std::ostringstream& o, const Canvas& c, const Figure& page, const Colours& k, const MarkedScene& scene,
                       std::vector<std::string>* warnings) {
  LabelPlacer placer = placer_for(c, page);
  for (const Obstacle& shape : scene.shapes) placer.avoid(shape);
  for (const std::vector<Point>& line : scene.lines) placer.avoid_line(line);
  for (const auto& [path, colour] : scene.timed)  // a path's stops: the lines are there already
    for (const Stop& s : stops_of(*path)) placer.avoid(PageRect{c.X(s.at.x) - 2, c.Y(s.at.y) - 2, c.X(s.at.x) + 2, c.Y(s.at.y) + 2});
  std::size_t unlabelled = draw_courses(o, c, *page.world, k, placer);
  for (const auto& [path, colour] : scene.timed) unlabelled += label_stops(o, c, stops_of(*path), colour, placer);
  if (unlabelled && warnings)
    warnings->push_back(std::to_string(unlabelled) + (unlabelled == 1 ? " stop" : " stops") +
                        " of a moving obstacle's course or the path not labelled with its time: no room beside it that "
                        "covers nothing else drawn");
}

}  // namespace psoplan::svg_drawing
