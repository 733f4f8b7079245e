// The marks of moving scenes beside their shapes: courses, stops and their time labels, placed
// where they cover nothing else drawn (motion_marks.h).
#include "motion_marks.h"

namespace psoplan::svg_drawing {
namespace {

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

// Stops left without their times: for want of room, or beyond the labels a track may have.
struct Unlabelled {
  std::size_t no_room = 0, not_tried = 0;
  Unlabelled& operator+=(const Unlabelled& o) {
    no_room += o.no_room, not_tried += o.not_tried;
    return *this;
  }
};

// Labels for at most this many stops of one track are tried (a motion of 100,000 keys is drawn
// whole, its times labelled at evenly spaced stops, the first and the last among them): more
// would bury the figure.
constexpr std::size_t kMaxLabelled = 50;

// Whether stop i of n is one whose time a label is tried for (all of them, up to kMaxLabelled).
bool tried(std::size_t i, std::size_t n) {
  const std::size_t every = n > kMaxLabelled ? (n + kMaxLabelled - 1) / kMaxLabelled : 1;
  return i % every == 0 || i + 1 == n;
}

Unlabelled label_stops(std::ostringstream& o, const Canvas& c, const std::vector<Stop>& stops, const char* colour,
                       LabelPlacer& placer) {
  const std::size_t n = stops.size();
  Unlabelled unlabelled;
  for (std::size_t i = 0; i < n; ++i) {
    if (!tried(i, n)) {
      ++unlabelled.not_tried;
      continue;
    }
    const std::string text = stop_label(stops[i]);
    const auto at = placer.place(text, c.X(stops[i].at.x), c.Y(stops[i].at.y), kTickFont);
    if (!at) {
      ++unlabelled.no_room;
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

constexpr double kCell = 24;  // px: the grid's cells

LabelPlacer::LabelPlacer(const Canvas& c)
    : c_(c),
      columns_(std::clamp(static_cast<int>(std::ceil(c.width() / kCell)), 1, 1000)),
      rows_(std::clamp(static_cast<int>(std::ceil(c.height() / kCell)), 1, 1000)),
      cells_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_)) {}

int LabelPlacer::column(double x) const {
  const double k = std::floor((x - c_.left()) / kCell);
  return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(columns_ - 1)));  // (NaN: never drawn, never asked)
}
int LabelPlacer::row(double y) const {
  const double k = std::floor((y - c_.top()) / kCell);
  return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(rows_ - 1)));
}

void LabelPlacer::file(Item item, const PageRect& box) {
  for (int r = row(box.y0); r <= row(box.y1); ++r)
    for (int k = column(box.x0); k <= column(box.x1); ++k) cells_[static_cast<std::size_t>(r) * columns_ + k].push_back(item);
}

void LabelPlacer::avoid(const PageRect& r) {
  rects_.push_back(r);
  file({Kind::rect, static_cast<std::uint32_t>(rects_.size() - 1)}, r);
}

bool LabelPlacer::take_if_free(const PageRect& r) {
  if (!is_free(r)) return false;
  avoid(r);
  return true;
}

void LabelPlacer::avoid(const Obstacle& shape) {
  if (shape.kind == Obstacle::Kind::circle) {
    const Disc d{{c_.X(shape.circle.center.x), c_.Y(shape.circle.center.y)}, shape.circle.radius * c_.scale()};
    discs_.push_back(d);
    file({Kind::disc, static_cast<std::uint32_t>(discs_.size() - 1)},
         {d.centre.x - d.radius, d.centre.y - d.radius, d.centre.x + d.radius, d.centre.y + d.radius});
    return;
  }
  for (const Polygon& p : shape.polygons) {
    const int id = shapes_++;
    auto add = [&](const psoplan::Ring& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Point a = ring[i], b = ring[(i + 1) % ring.size()];
        if (a == b) continue;
        add_segment({c_.X(a.x), c_.Y(a.y)}, {c_.X(b.x), c_.Y(b.y)}, id);
      }
    };
    add(p.outer);
    for (const psoplan::Ring& h : p.holes) add(h);
  }
}

void LabelPlacer::avoid_line(const std::vector<Point>& world_points) {
  const std::size_t n = world_points.size();
  for (std::size_t i = 0; i < n && (i + 1 < n || n == 1); ++i) {  // each segment; one point: a dot
    const Point a = world_points[i], b = world_points[std::min(i + 1, n - 1)];
    add_segment({c_.X(a.x), c_.Y(a.y)}, {c_.X(b.x), c_.Y(b.y)}, -1);
  }
}

bool LabelPlacer::crosses_no_rect(Point a, Point b) const {
  const PageRect span{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
  for (int y = row(span.y0); y <= row(span.y1); ++y)
    for (int k = column(span.x0); k <= column(span.x1); ++k)
      for (const Item& item : cells_[static_cast<std::size_t>(y) * columns_ + k]) {
        if (item.kind != Kind::rect) continue;
        const PageRect& r = rects_[item.index];
        if (!(r.x0 <= a.x && a.x <= r.x1 && r.y0 <= a.y && a.y <= r.y1) && segment_meets(r, a, b)) return false;
      }
  return true;
}

void LabelPlacer::add_segment(Point a, Point b, int shape) {
  segments_.push_back({a, b, shape});
  file({Kind::segment, static_cast<std::uint32_t>(segments_.size() - 1)},
       {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)});
}

bool LabelPlacer::inside_a_shape(Point p) const {
  if (shapes_ == 0) return false;
  ++query_;
  seen_.resize(segments_.size());
  std::vector<char> parity(static_cast<std::size_t>(shapes_), 0);
  const int r = row(p.y);
  for (int k = column(p.x); k < columns_; ++k)
    for (const Item& item : cells_[static_cast<std::size_t>(r) * columns_ + k]) {
      if (item.kind != Kind::segment || seen_[item.index] == query_) continue;
      seen_[item.index] = query_;
      const Segment& s = segments_[item.index];
      if (s.shape < 0 || (s.a.y > p.y) == (s.b.y > p.y)) continue;
      if (p.x < s.a.x + (p.y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y)) parity[static_cast<std::size_t>(s.shape)] ^= 1;
    }
  return std::find(parity.begin(), parity.end(), 1) != parity.end();
}

bool LabelPlacer::is_free(const PageRect& r) const {
  if (r.x0 < c_.left() || r.y0 < c_.top() || r.x1 > c_.left() + c_.width() || r.y1 > c_.top() + c_.height()) return false;
  for (int y = row(r.y0); y <= row(r.y1); ++y)
    for (int k = column(r.x0); k <= column(r.x1); ++k)
      for (const Item& item : cells_[static_cast<std::size_t>(y) * columns_ + k]) {
        if (item.kind == Kind::rect && rects_[item.index].overlaps(r)) return false;
        if (item.kind == Kind::segment && segment_meets(r, segments_[item.index].a, segments_[item.index].b)) return false;
        if (item.kind == Kind::disc) {
          const Disc& d = discs_[item.index];
          const double dx = std::clamp(d.centre.x, r.x0, r.x1) - d.centre.x, dy = std::clamp(d.centre.y, r.y0, r.y1) - d.centre.y;
          if (dx * dx + dy * dy < d.radius * d.radius) return false;
        }
      }
  return !inside_a_shape({r.x0, r.y0});  // no edge meets the box: it is inside a shape or outside them all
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
      const Point leader{std::clamp(ax, box.x0, box.x1), std::clamp(ay, box.y0, box.y1)};
      if (g > 5 && !crosses_no_rect({ax, ay}, leader)) continue;
      avoid(box);
      if (g > 5) p.leader = leader, add_segment({ax, ay}, leader, -1);  // later labels leave it alone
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
  const std::string from = time_text(s.from), to = time_text(s.to);  // (a wait shorter than the digits: one time)
  return from == to ? from + " s" : from + "\xE2\x80\x93" + to + " s";
}

namespace {

// The course of each moving obstacle: its reference point (the centre of its shape's box) through
// its keys, dashed, a dot at each stop whose time may stand beside it; the stops, for their labels.
std::vector<std::vector<Stop>> draw_course_lines(std::ostringstream& o, const Canvas& c, const World& w, const Colours& k,
                                                 LabelPlacer& placer) {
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
    for (std::size_t i = 0; i < all.back().size(); ++i) {  // a dot where a time may stand
      if (!tried(i, all.back().size())) continue;
      const Stop& s = all.back()[i];
      o << "<circle cx=\"" << num(c.X(s.at.x)) << "\" cy=\"" << num(c.Y(s.at.y)) << "\" r=\"2\" fill=\"" << k.obstacle << "\"/>\n";
      placer.avoid(PageRect{c.X(s.at.x) - 2, c.Y(s.at.y) - 2, c.X(s.at.x) + 2, c.Y(s.at.y) + 2});
    }
  }
  return all;
}

LabelPlacer placer_for(const Canvas& c, const Figure& page) {
  LabelPlacer placer(c);
  for (const Obstacle& ob : page.world->obstacles()) placer.avoid(ob);
  const std::pair<const std::optional<Point>*, const char*> ends[] = {{&page.start, "SP"}, {&page.goal, "GP"}};
  for (const auto& [p, name] : ends) {
    if (!*p) continue;
    const double x = c.X((*p)->x), y = c.Y((*p)->y);
    placer.avoid(PageRect{x - 5, y - 5, x + 5, y + 5});
  }
  return placer;
}

// "SP" or "GP" at the first of its places that is free (else where it has always gone), taken.
EndpointLabel place_endpoint(const Canvas& c, Point p, const char* text, LabelPlacer& placer) {
  const std::vector<EndpointLabel> places = endpoint_label_places(c, p, text);
  for (const EndpointLabel& l : places)
    if (placer.take_if_free(l.box)) return l;
  placer.avoid(places.front().box);
  return places.front();
}

}  // namespace

void draw_motion_marks(std::ostringstream& o, const Canvas& c, const Figure& page, const Colours& k, const MarkedScene& scene,
                       std::vector<std::string>* warnings, EndpointLabels* endpoints) {
  LabelPlacer placer = placer_for(c, page);
  for (const Obstacle& shape : scene.shapes) placer.avoid(shape);
  for (const std::vector<Point>& line : scene.lines) placer.avoid_line(line);
  for (const auto& [path, colour] : scene.timed) {  // a dot at each of a path's stops whose time may stand beside it
    const std::vector<Stop> stops = stops_of(*path);
    for (std::size_t i = 0; i < stops.size(); ++i) {
      if (!tried(i, stops.size())) continue;
      const double x = c.X(stops[i].at.x), y = c.Y(stops[i].at.y);
      o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"1.8\" fill=\"" << colour << "\"/>\n";
      placer.avoid(PageRect{x - 2, y - 2, x + 2, y + 2});
    }
  }
  const std::vector<std::vector<Stop>> courses = draw_course_lines(o, c, *page.world, k, placer);
  const EndpointLabel start = page.start ? place_endpoint(c, *page.start, "SP", placer) : EndpointLabel{};
  const EndpointLabel goal = page.goal ? place_endpoint(c, *page.goal, "GP", placer) : EndpointLabel{};
  if (endpoints && page.start) endpoints->start = start;
  if (endpoints && page.goal) endpoints->goal = goal;
  Unlabelled unlabelled;
  for (const std::vector<Stop>& stops : courses) unlabelled += label_stops(o, c, stops, k.obstacle, placer);
  for (const auto& [path, colour] : scene.timed) unlabelled += label_stops(o, c, stops_of(*path), colour, placer);
  if (!warnings) return;
  auto stops = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " stop" : " stops"); };
  if (unlabelled.no_room)
    warnings->push_back(stops(unlabelled.no_room) + " of the moving obstacles' courses or the path not labelled with "
                        "their times: no room beside them that covers nothing else drawn");
  if (unlabelled.not_tried)
    warnings->push_back(stops(unlabelled.not_tried) + " of the moving obstacles' courses or the path not labelled with "
                        "their times: at most " + std::to_string(kMaxLabelled) + " of a course or path are, evenly spaced");
}

}  // namespace psoplan::svg_drawing
