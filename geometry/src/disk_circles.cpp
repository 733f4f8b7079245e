// The true disk's bending places, certified: the circles a shortest path bends round (radius
// r round the obstacles' convex vertices, R + r round circle obstacles), each grown a hair and
// marked isolated, tight or unresolved by exact tests against the world; their exact contacts
// at doors exactly 2r wide; the tangents between two circles; and the polylines that stand
// for arcs. What the world is, apart from how a search walks it (planner/search/tangent_graph.cpp).
#include "psoplan/geometry/disk_circles.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/predicates.h"
#include "rational.h"

namespace psoplan {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
// Angular slack of the cone and order tests (radians). Loose on purpose: they only pick the
// candidates; a tangent point a hair outside its cone is judged by the exact segment test, and
// the planner's whole path by the exact validator.
constexpr double kSlack = 1e-9;
// Half-angle of the polylines that stand for arcs in the graph's arc tests (the whole exposed

Point unit(Point v) {
  const double l = std::hypot(v.x, v.y);
  return {v.x / l, v.y / l};
}

// w (a unit direction) inside the circle's exposed cone, within the slack?
bool in_cone(const DiskCircle& c, Point w) {
  if (c.full || c.grown == 0) return true;
  return c.cone_from.x * w.y - c.cone_from.y * w.x >= -kSlack && w.x * c.cone_to.y - w.y * c.cone_to.x >= -kSlack;
}
}  // namespace

namespace {

// Two circles that touch exactly (a door exactly 2r wide between them: each is the other's
// contact) have one inner tangent, of length 0, at the contact point: the route turns from one to
// the other there, along the door's line. The grown circles overlap: tangent() finds none.
// c's contact with the circle or vertex centred at `other`, if any.
const DiskContact* contact_with(const DiskCircle& c, Point other) {
  for (const DiskContact& k : *c.contacts)
    if (k.other_center && *k.other_center == other && k.line) return &k;
  return nullptr;
}

bool touching_tangent(const DiskCircle& a, const DiskCircle& b, Tangent& out) {
  const DiskContact* at_a = contact_with(a, b.center);
  const DiskContact* at_b = contact_with(b, a.center);
  if (!at_a || !at_b || !in_cone(a, at_a->dir) || !in_cone(b, at_b->dir)) return false;
  out.from_point = out.to_point = at_a->point;
  out.from_dir = at_a->dir;
  out.to_dir = at_b->dir;
  out.length = 0;
  return true;
}

// A point (a point robot's vertex, not grown: at a door of width 0) on the true circle c,
// c's exact contact there: the tangent between them has length 0, at the point, whichever way
// the route turns round c, from the point to c or back.
bool point_on_circle(const DiskCircle& point, const DiskCircle& c, Tangent& out) {
  const DiskContact* k = contact_with(c, point.center);
  if (!k || !k->exact || !(k->point == point.center) || !in_cone(c, k->dir)) return false;
  out.from_point = out.to_point = point.center;
  out.from_dir = out.to_dir = k->dir;
  out.length = 0;
  return true;
}

}  // namespace

bool circles_touch(const DiskCircle& a, const DiskCircle& b) {
  if (!a.contacts || !b.contacts) return false;
  const DiskContact* at_a = contact_with(a, b.center);
  const DiskContact* at_b = contact_with(b, a.center);
  return at_a && at_b && at_a->exact && at_b->exact;
}

bool disk_tangent(const DiskCircle& a, int side_a, const DiskCircle& b, int side_b, Tangent& out) {
  const double dx = b.center.x - a.center.x, dy = b.center.y - a.center.y;
  const double l2 = dx * dx + dy * dy;
  const double k = side_b * b.grown - side_a * a.grown;
  const double d = l2 - k * k;
  if (d < 0) {
    if (a.grown == 0 && b.contacts) return point_on_circle(a, b, out);
    if (b.grown == 0 && a.contacts) return point_on_circle(b, a, out);
    if (side_a == -side_b && a.contacts && b.contacts) return touching_tangent(a, b, out);
  }
  if (!(l2 > 0) || d < 0) return false;
  const double root = std::sqrt(d);
  // n: the unit normal of the tangent line, centres at signed distance side * radius from it
  const Point n{(root * -dy + k * dx) / l2, (root * dx + k * dy) / l2};
  const Point wa{-side_a * n.x, -side_a * n.y}, wb{-side_b * n.x, -side_b * n.y};
  if (!in_cone(a, wa) || !in_cone(b, wb)) return false;
  out.from_point = {a.center.x + a.grown * wa.x, a.center.y + a.grown * wa.y};
  out.to_point = {b.center.x + b.grown * wb.x, b.center.y + b.grown * wb.y};
  out.from_dir = wa;
  out.to_dir = wb;
  out.length = root;
  return true;
}

// Both directions inside a cone narrower than pi (tangent() checked): forward iff the cross is
// >= 0 (within the slack). A full circle turns forward all the way round.
bool sweeps_backwards(const DiskCircle& c, int side, Point from_dir, Point to_dir) {
  if (c.grown == 0 || c.full) return false;
  return side * (from_dir.x * to_dir.y - from_dir.y * to_dir.x) < -kSlack;
}

double sweep_between(const DiskCircle& c, int side, Point from_dir, Point to_dir) {
  if (c.grown == 0) return 0;
  const double cross = side * (from_dir.x * to_dir.y - from_dir.y * to_dir.x);
  const double dot = from_dir.x * to_dir.x + from_dir.y * to_dir.y;
  if (c.full) {
    double s = std::atan2(cross, dot);
    if (s < 0) s += kTwoPi;
    return s > kTwoPi - kSlack ? 0 : s;
  }
  if (sweeps_backwards(c, side, from_dir, to_dir)) return -1;
  return std::max(std::atan2(cross, dot), 0.0);
}

struct ExactLine {
  rational::Q a, b, c;  // a x + b y = c, (a, b) != 0
};

bool same_line(const ExactLine& p, const ExactLine& q) {
  return p.a * q.b == p.b * q.a && p.a * q.c == p.c * q.a && p.b * q.c == p.c * q.b;
}

std::optional<Point> snap_onto(const ExactLine& line, Point near) {
  using rational::Q;
  // step the steeper axis's coordinate ulp by ulp away from `near`, solving for the other: on a
  // line of a small rational slope (axis-parallel, Pythagorean) one of the first few is a double
  constexpr int kTries = 256;
  const bool by_y = CGAL::abs(line.a) >= CGAL::abs(line.b);  // x = (c - b y) / a
  const Q& along = by_y ? line.a : line.b;
  const Q& other = by_y ? line.b : line.a;
  const double start = by_y ? near.y : near.x;
  if (!std::isfinite(start)) return std::nullopt;
  double up = start, down = start;
  for (int k = 0; k < kTries; ++k) {
    for (double t : {up, down}) {
      const Q solved = (line.c - other * Q(t)) / along;
      const double d = CGAL::to_double(solved);
      if (std::isfinite(d) && Q(d) == solved) return by_y ? Point{d, t} : Point{t, d};
      if (up == down) break;
    }
    up = std::nextafter(up, INFINITY), down = std::nextafter(down, -INFINITY);
  }
  return std::nullopt;
}

bool on_line(const ExactLine& line, Point p) {
  using rational::Q;
  return line.a * Q(p.x) + line.b * Q(p.y) == line.c;
}

namespace {

// Is `angle` within a hair of the contact's (radians)? A route's tangent points are computed
// in doubles on grown circles: at a contact they lie within ~2^-40 of it.
constexpr double kAtContact = 1e-7;
double angle_apart(double a, double b) {
  const double d = std::remainder(a - b, kTwoPi);
  return std::abs(d);
}

// The sub-arcs' vertices, each circumscribing the arc of c between two cuts (arc_polyline: the
// first on the tangent line at its start, the last at its end), at least two next to a contact.
// A vertex next to a contact is put exactly on its line.
bool append_piece(std::vector<Point>& out, const DiskCircle& c, int side, double from, double swept, double h,
                  const DiskContact* at_start, const DiskContact* at_end) {
  if (at_start || at_end) h = std::min(h, swept / 4);
  std::vector<Point> v = arc_polyline(c, side, from, swept, h);
  if (v.empty()) return !at_start && !at_end;
  if (at_start) {
    const std::optional<Point> p = snap_onto(*at_start->line, v.front());
    if (!p) return false;
    v.front() = *p;
  }
  if (at_end) {
    const std::optional<Point> p = snap_onto(*at_end->line, v.back());
    if (!p) return false;
    v.back() = *p;
  }
  out.insert(out.end(), v.begin(), v.end());
  return true;
}


// The vertex one piece from a tangent point, along the tangent line through it (travelling
// `direction` = +1 onwards, -1 back), `step` away.
Point along_tangent(const DiskCircle& c, int side, Point touch, double step, double direction) {
  const double dx = touch.x - c.center.x, dy = touch.y - c.center.y, l = std::hypot(dx, dy);
  const Point u = travel_direction({dx / l, dy / l}, side);
  return Point{touch.x + direction * step * u.x, touch.y + direction * step * u.y};
}

}  // namespace

namespace {

// A part of a turn's arc, circumscribed on its own with half-angle <= h: between two cuts (a
// contact, or where a blocked piece was refined), from `from` (angle) sweeping `swept`.
struct ArcPart {
  double from, swept, h;
  const DiskContact* at_start;
  const DiskContact* at_end;
};

// The parts' vertices, one after the other (and for each vertex, its part); nullopt when a
// contact's line holds no double where a vertex must go.
std::optional<std::vector<Point>> part_vertices(const DiskCircle& c, int side, const std::vector<ArcPart>& parts,
                                                std::vector<std::uint32_t>& part_of) {
  std::vector<Point> out;
  part_of.clear();
  for (std::uint32_t k = 0; k < parts.size(); ++k) {
    const ArcPart& p = parts[k];
    if (!append_piece(out, c, side, p.from, p.swept, p.h, p.at_start, p.at_end)) return std::nullopt;
    part_of.resize(out.size(), k);
  }
  return out;
}

// The point of the grown circle nearest the line through a and b (a piece tangent to it).
Point touching_point(const DiskCircle& c, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? ((c.center.x - a.x) * dx + (c.center.y - a.y) * dy) / l2 : 0;
  const double fx = a.x + t * dx - c.center.x, fy = a.y + t * dy - c.center.y, l = std::hypot(fx, fy);
  if (!(l > 0)) return a;
  return {c.center.x + c.grown * fx / l, c.center.y + c.grown * fy / l};
}

// The step from a tangent point to the part's end vertex on its tangent line (a piece's
// half-angle as append_piece and arc_polyline make it).
double end_step(const DiskCircle& c, const ArcPart& p) {
  const double hp = p.at_start || p.at_end ? std::min(p.h, p.swept / 4) : p.h;
  const int n = static_cast<int>(std::min(std::ceil(p.swept / (2 * hp)), 1e7));
  return c.grown * std::tan(p.swept / (2 * std::max(n, 1)));
}

}  // namespace

std::optional<std::vector<Point>> turn_polyline(const DiskCircle& c, int side, double from, double swept, double h,
                                                const Point* arrive, const Point* leave, const PieceTest& piece_free,
                                                double least_h) {
  // a circle of radius 0 not grown (a point robot's vertex at a door of width 0): the route
  // turns at the vertex itself
  if (c.grown == 0) return std::vector<Point>{c.center};
  // the contacts the arc meets: at its start, inside it (by how far along), at its end
  const DiskContact* at_start = nullptr;
  const DiskContact* at_end = nullptr;
  std::vector<std::pair<double, const DiskContact*>> inside;
  if (c.contacts && swept > 1e-15)
    for (const DiskContact& k : *c.contacts) {
      if (!k.line) continue;
      if (angle_apart(k.angle, from) < kAtContact) at_start = &k;
      else if (angle_apart(k.angle, from + side * swept) < kAtContact) at_end = &k;
      else {
        double along = std::remainder(side * (k.angle - from), kTwoPi);
        if (along < 0) along += kTwoPi;
        if (along < swept) inside.push_back({along, &k});
      }
    }
  std::sort(inside.begin(), inside.end());
  // an arc that only touches the circle at a contact (a route along the door's line, turning
  // from one circle to the next there): no vertex of its own, the pieces either side lie on the line
  if ((at_start || at_end) && inside.empty() && swept < 2 * kAtContact) return std::vector<Point>{};
  std::vector<ArcPart> parts;
  double at = 0;
  const DiskContact* previous = at_start;
  for (const auto& [cut, contact] : inside) {
    parts.push_back({from + side * at, cut - at, h, previous, contact});
    at = cut, previous = contact;
  }
  parts.push_back({from + side * at, swept - at, h, previous, at_end});
  std::vector<std::uint32_t> part_of;
  std::set<std::array<double, 4>> known_free;  // pieces tested free (a refinement keeps most)
  for (;;) {
    std::optional<std::vector<Point>> out = part_vertices(c, side, parts, part_of);
    if (!out) return std::nullopt;
    // the end vertices on the tangent lines through the rounded tangent points themselves (along
    // the segments that arrive and leave): in a passage exactly 2r wide those lines are the only
    // free ones, and a vertex found by angle is a hair off (a contact's vertex is on its line)
    if (out->size() >= 2) {
      if (arrive && !at_start) out->front() = along_tangent(c, side, *arrive, end_step(c, parts.front()), 1);
      if (leave && !at_end) out->back() = along_tangent(c, side, *leave, end_step(c, parts.back()), -1);
    }
    if (!piece_free) return out;
    // each blocked piece's parts are cut in two, each with a quarter of the half-angle (its
    // vertices then stick out a sixteenth as far): a door a hair wider than 2r beside the arc
    // leaves room only for pieces that hug it there
    std::vector<char> refine(parts.size(), 0);
    bool blocked = false;
    const std::vector<Point>& v = *out;
    for (std::size_t k = 0; k + 1 < v.size(); ++k) {
      const std::array<double, 4> piece{v[k].x, v[k].y, v[k + 1].x, v[k + 1].y};
      if (known_free.count(piece)) continue;
      if (piece_free(v[k], v[k + 1])) {
        known_free.insert(piece);
        continue;
      }
      // where the piece touches the grown circle: if that point is blocked, so is the arc there
      // (a finer polyline passes no nearer), and it is not refined
      const Point touch = touching_point(c, v[k], v[k + 1]);
      if (!piece_free(touch, touch)) return std::nullopt;
      blocked = true;
      refine[part_of[k]] = refine[part_of[k + 1]] = 1;
    }
    if (v.size() == 1 && !piece_free(v[0], v[0])) blocked = true, refine[0] = 1;
    if (!blocked) return out;
    std::vector<ArcPart> finer;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const ArcPart& p = parts[k];
      if (!refine[k]) {
        finer.push_back(p);
        continue;
      }
      if (!(p.h / 4 >= least_h) || !(p.swept > 1e-12)) return std::nullopt;  // blocked, as fine as it goes
      const double half = p.swept / 2;
      finer.push_back({p.from, half, p.h / 4, p.at_start, nullptr});
      finer.push_back({p.from + side * half, half, p.h / 4, nullptr, p.at_end});
    }
    parts = std::move(finer);
  }
}

double least_half_angle(const DiskCircle& c) {
  return c.grown > c.radius ? std::sqrt((c.grown - c.radius) / (2 * c.grown)) : 0;
}

std::vector<Point> arc_polyline(const DiskCircle& c, int side, double from, double swept, double h) {
  std::vector<Point> out;
  if (!(swept > 1e-15) || c.grown == 0) return out;
  const int n = static_cast<int>(std::min(std::ceil(swept / (2 * h)), 1e7));
  const double half = swept / (2 * std::max(n, 1));
  // every vertex a hair further out than the tangent lines meet: each piece then stays
  // outside the grown circle after rounding
  const double reach = c.grown / std::cos(half) * (1 + 0x1p-44);
  for (int k = 0; k < std::max(n, 1); ++k) {
    const double angle = from + side * (2 * k + 1) * half;
    out.push_back({c.center.x + reach * std::cos(angle), c.center.y + reach * std::sin(angle)});
  }
  return out;
}

namespace {

// Is the point v at distance >= reach from the piece? Through its edge grid when it has one.
bool clears(const ConvexPiece& piece, double reach, Point v) {
  return piece.edges ? detail::segment_clears_piece(*piece.edges, reach, v, v)
                     : detail::segment_clears_piece(*piece.vertices, reach, v, v);
}

// The certificate of DiskCircle::isolated, decided exactly piece by piece (a box first).
// A convex piece with the vertex among its own is skipped: its angle there is at most the
// obstacle's, so its normal cone holds the circle's, and from a point in that cone its nearest
// point is the vertex itself (distance >= the radius). Every other piece and circle must stay
// r clear of the whole disk out to the ring.
// The obstacles whose boxes may lie within `reach` of v (a box grid: a superset of those the
// scans below keep, whose test is fl(b.xmin - v.x) <= reach and the like: the query is
// widened, box_grid.h, and rounded outwards).
template <class F>
void for_obstacles_near(const BoxGrid& grid, Point v, double reach, F f) {
  grid.query(grown_box(v, v, widened(reach)), [&](std::uint32_t j) { f(j); });
}

bool isolated(const DiskCircle& c, const std::vector<Obstacle>& obstacles, const std::vector<Box>& boxes,
              const BoxGrid& grid, const std::vector<std::vector<ConvexPiece>>& pieces, double r,
              const std::optional<Box>& free_box) {
  const double ring = c.grown / std::cos(kIsolationHalfAngle) * (1 + 0x1p-40);
  const double reach = (ring + r) * (1 + 0x1p-50);  // a hair up: the sum rounds
  const Point v = c.center;
  if (free_box && !(free_box->xmin <= v.x - ring && v.x + ring <= free_box->xmax && free_box->ymin <= v.y - ring &&
                    v.y + ring <= free_box->ymax))
    return false;
  auto far = [&](const Box& b) {
    return b.xmin - v.x > reach || v.x - b.xmax > reach || b.ymin - v.y > reach || v.y - b.ymax > reach;
  };
  bool clear = true;
  for_obstacles_near(grid, v, reach, [&](std::size_t j) {
    if (!clear || far(boxes[j])) return;
    if (obstacles[j].kind == Obstacle::Kind::circle) {
      if (!c.owns(j, {}) && !detail::segment_clears_circle(obstacles[j].circle, reach, v, v)) clear = false;
      return;
    }
    for (const ConvexPiece& piece : pieces[j]) {
      if (far(piece.box) || c.owns(j, *piece.vertices, piece.edges)) continue;
      if (!clears(piece, reach, v)) return void(clear = false);
    }
  });
  return clear;
}

// The circle's own inflation near a pinch, and whether it is tight. Near a pinch:
// some material not the circle's own (see isolated), or the free box's edge, lies at a distance
// from the centre inside [radius + r - w, radius + r + w). Each side of the window is an exact
// test; the window itself is wide (2^10 inflations, far above rounding), so a passage exactly 2r
// wide is never left out of it.
// The inflation: the largest inflation / 2^k (k <= kPinchSteps) with every such material that
// does not overlap the circle's disk (it clears radius + r exactly: a door of at least 2r) at
// least radius + r + 4 times it away, exactly. Grown by a quarter of its width from both sides,
// a door stays open by half of it. None: tight, some door is narrower than 2r plus 4 times the
// least inflation (exactly 2r among them), and the grown circles close it.
constexpr int kPinchSteps = 8;

// An edge a tight circle touches along its length: the circles at its ends run along the same
// line (a path through the door may follow it to them).
struct EdgeContact {
  std::size_t obstacle;
  Point p, q;
  std::shared_ptr<const ExactLine> line;
  Point away;  // unit, from the edge towards the door (across the line)
};

struct PinchInflation {
  double inflation = 0;
  bool tight = false;
  bool unresolved = false;
  std::vector<DiskContact> contacts;
  std::vector<EdgeContact> edges;
};

using rational::Q;

// The contact at the point (px, py), exact, whose line runs through it perpendicular to
// (nx, ny), the direction from the circle's centre towards the door.
DiskContact contact_through(const Q& px, const Q& py, const Q& nx, const Q& ny, bool exact) {
  DiskContact k;
  k.point = {CGAL::to_double(px), CGAL::to_double(py)};
  k.dir = unit({CGAL::to_double(nx), CGAL::to_double(ny)});
  k.angle = std::atan2(k.dir.y, k.dir.x);
  k.line = std::make_shared<const ExactLine>(ExactLine{nx, ny, nx * px + ny * py});
  k.exact = exact;
  return k;
}

// The contact with material at M (exact), the nearest point to the centre c of material at
// distance rho + r: the point where the circle of radius rho touches the door, and the line
// through it perpendicular to M - c.
DiskContact contact_towards(Point c, const Q& mx, const Q& my, const Q& rho, const Q& distance) {
  const Q nx = mx - Q(c.x), ny = my - Q(c.y);
  return contact_through(Q(c.x) + rho / distance * nx, Q(c.y) + rho / distance * ny, nx, ny, true);
}

// Appends the contact unless one at the same point is there already.
void add_contact(std::vector<DiskContact>& contacts, DiskContact k) {
  const bool seen = std::any_of(contacts.begin(), contacts.end(), [&](const DiskContact& o) { return o.point == k.point; });
  if (!seen) contacts.push_back(std::move(k));
}

// The circle's true radius, exactly: r round a vertex, R + r round a circle obstacle.
Q true_radius(const DiskCircle& c, const std::vector<Obstacle>& obstacles, double r) {
  return c.full ? Q(obstacles[c.obstacle].circle.radius) + Q(r) : Q(r);
}

// A door a hair wider than 2r on the segment from the centre c to M (the material's nearest
// point, `clear` beyond the door's far side, at squared distance d2 > (rho + clear)^2): the line
// across it through c + t (M - c), a rational t with both sides of the door clear, exactly.
std::optional<DiskContact> across_door(Point c, const Q& mx, const Q& my, const Q& rho, const Q& clear, const Q& d2) {
  const long double d = std::sqrt(static_cast<long double>(CGAL::to_double(d2)));
  const long double mid = (CGAL::to_double(rho) + (d - CGAL::to_double(clear))) / (2 * d);
  const Q nx = mx - Q(c.x), ny = my - Q(c.y);
  for (double t = static_cast<double>(mid), k = 0; k < 8; ++k, t = std::nextafter(t, k < 4 ? 1.0 : 0.0)) {
    const Q qt(t);
    if (!(qt * qt * d2 >= rho * rho) || !((1 - qt) * (1 - qt) * d2 >= clear * clear)) continue;
    return contact_through(Q(c.x) + qt * nx, Q(c.y) + qt * ny, nx, ny, false);
  }
  return std::nullopt;
}

// Where the circle touches a tight material exactly, or a line across a door a hair wider than 2r
// (appended to `out`); false when there is none (a door wider than a double can split) or the
// piece is too large to look at edge by edge.
bool touch_circle(const DiskCircle& c, const Circle& other, const Q& rho, double r, PinchInflation& out) {
  const Q distance = rho + Q(other.radius) + Q(r);
  const Q dx = Q(other.center.x) - Q(c.center.x), dy = Q(other.center.y) - Q(c.center.y);
  const Q d2 = dx * dx + dy * dy;
  if (d2 > distance * distance) {  // a hair wider than 2r: across it, towards the other centre
    std::optional<DiskContact> k =
        across_door(c.center, Q(other.center.x), Q(other.center.y), rho, Q(other.radius) + Q(r), d2);
    if (!k) return false;
    k->other_center = other.center;
    out.contacts.push_back(std::move(*k));
    return true;
  }
  if (d2 != distance * distance) return false;
  const Q to_surface = distance - Q(other.radius);  // M: the obstacle's nearest point
  DiskContact k = contact_towards(c.center, Q(c.center.x) + to_surface / distance * dx,
                                  Q(c.center.y) + to_surface / distance * dy, rho, to_surface);
  k.other_center = other.center;
  out.contacts.push_back(std::move(k));
  return true;
}

// (a piece of obstacle `obstacle`; tight_reach: the distance within which it leaves the door tight)
bool touch_piece(const DiskCircle& c, const ConvexPiece& piece, std::size_t obstacle, const Q& rho, double r,
                 const Q& tight_reach, PinchInflation& out) {
  if (piece.edges) return false;
  const std::vector<Point>& v = *piece.vertices;
  const Q distance = rho + Q(r), cx(c.center.x), cy(c.center.y);
  bool touched = false;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Point p = v[k], q = v[(k + 1) % v.size()];
    const Q ex = Q(q.x) - Q(p.x), ey = Q(q.y) - Q(p.y), l2 = ex * ex + ey * ey;
    if (l2 == 0) continue;
    Q t = ((cx - Q(p.x)) * ex + (cy - Q(p.y)) * ey) / l2;
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    const Q mx = Q(p.x) + t * ex, my = Q(p.y) + t * ey;
    const Q d2 = (mx - cx) * (mx - cx) + (my - cy) * (my - cy);
    const bool at_end = t == 0 || t == 1;
    if (d2 > distance * distance) {  // a hair wider than 2r: across it, if this edge is what makes it tight
      if (d2 >= tight_reach * tight_reach) continue;
      std::optional<DiskContact> across = across_door(c.center, mx, my, rho, Q(r), d2);
      if (!across) continue;
      if (at_end) across->other_center = t == 0 ? p : q;
      touched = true;
      out.contacts.push_back(std::move(*across));
      continue;
    }
    if (d2 != distance * distance) continue;
    DiskContact contact = contact_towards(c.center, mx, my, rho, distance);
    if (at_end) contact.other_center = t == 0 ? p : q;
    else out.edges.push_back({obstacle, p, q, contact.line, {-contact.dir.x, -contact.dir.y}});
    touched = true;
    add_contact(out.contacts, std::move(contact));
  }
  return touched;
}

// Is v strictly inside the convex piece (one of many vertices, searched through its edge grid,
// is not looked at: false)? Exact.
bool strictly_inside(const ConvexPiece& piece, Point v) {
  return !piece.edges && detail::strictly_inside_convex(*piece.vertices, v);
}

PinchInflation near_pinch(const DiskCircle& c, const std::vector<Obstacle>& obstacles, const std::vector<Box>& boxes,
                          const BoxGrid& grid, const std::vector<std::vector<ConvexPiece>>& pieces, double r,
                          double inflation, const std::optional<Box>& free_box) {
  const double window = std::ldexp(inflation, 10), touch = c.radius + r;
  const double inner = touch - window, outer = touch + window, least = std::ldexp(inflation, -kPinchSteps);
  const Point v = c.center;
  const Q rho = true_radius(c, obstacles, r);
  PinchInflation out{inflation, false, false, {}, {}};
  // (a vertex of a point robot, radius 0, has no contact line: a door there is left unresolved)
  const bool may_touch = rho > 0;
  // a material in the window at distance d (clears(reach): d >= reach): the inflation it allows,
  // and where it touches the circle when it leaves less than the least (buried(): the centre is
  // strictly inside it, exactly)
  auto allow = [&](auto clears, auto touches, auto buried) {
    if (!clears(touch)) {  // overlapping: a door narrower than 2r, closed however grown
      // (but a point robot's vertex on another obstacle's boundary is a door too, of width 0:
      // unresolved; strictly inside one, no path comes near it)
      if (!may_touch && !buried()) out.tight = out.unresolved = true;
      return;
    }
    while (out.inflation > least && !clears(touch + 4 * out.inflation)) out.inflation /= 2;
    if (clears(touch + 4 * least)) return;
    out.tight = true;
    if (!may_touch || !touches()) out.unresolved = true;
  };
  if (free_box) {
    // the box's side bounds the centre: at distance d from v it clears `reach` when d >= reach - r
    struct Side {
      double high, low;
      bool vertical;  // the side is x = const
      double at;      // its coordinate
    };
    const Side sides[] = {{v.x, free_box->xmin, true, free_box->xmin}, {free_box->xmax, v.x, true, free_box->xmax},
                          {v.y, free_box->ymin, false, free_box->ymin}, {free_box->ymax, v.y, false, free_box->ymax}};
    for (const Side& side : sides) {
      const double gap = side.high - side.low;
      if (!(gap >= c.radius - window && gap < c.radius + window)) continue;
      allow([&](double reach) { return Q(side.high) - Q(side.low) >= Q(reach) - Q(r); },
            [&] {
              // (a hair wider than 2r: the side itself is the line across the door, clear of the circle)
              const bool exact = Q(side.high) - Q(side.low) == rho;
              // the contact is the side's point nearest v, its line the side
              const Q px = side.vertical ? Q(side.at) : Q(v.x), py = side.vertical ? Q(v.y) : Q(side.at);
              out.contacts.push_back(contact_through(px, py, px - Q(v.x), py - Q(v.y), exact));
              return true;
            },
            [] { return false; });
    }
  }
  auto far = [&](const Box& b) {
    return b.xmin - v.x > outer || v.x - b.xmax > outer || b.ymin - v.y > outer || v.y - b.ymax > outer;
  };
  // the material's distance d from v, against the window: d < outer, and inner <= d (inner > 0)
  auto in_window = [&](auto clears) { return !clears(outer) && (!(inner > 0) || clears(inner)); };
  auto consider = [&](auto clears, auto touches, auto buried) {
    if (in_window(clears)) allow(clears, touches, buried);
  };
  for_obstacles_near(grid, v, outer, [&](std::size_t j) {
    if (far(boxes[j])) return;
    if (obstacles[j].kind == Obstacle::Kind::circle) {
      if (!c.owns(j, {}))
        consider([&](double reach) { return detail::segment_clears_circle(obstacles[j].circle, reach, v, v); },
                 [&] { return touch_circle(c, obstacles[j].circle, rho, r, out); },
                 // (a circle's clears(0) is false only strictly inside it)
                 [] { return true; });
      return;
    }
    for (const ConvexPiece& piece : pieces[j])
      if (!far(piece.box) && !c.owns(j, *piece.vertices, piece.edges))
        consider([&](double reach) { return clears(piece, reach, v); },
                 [&] { return touch_piece(c, piece, j, rho, r, Q(touch + 4 * least), out); },
                 [&] { return strictly_inside(piece, v); });
  });
  return out;
}

// The circles at the ends of an edge a tight circle touches run along the door's line: each gets
// a contact where that line touches it (the foot of its centre on the line, exactly).
void add_edge_ends(const std::vector<DiskCircle>& circles, const std::vector<EdgeContact>& edges,
                   std::vector<std::vector<DiskContact>>& contacts, double r) {
  for (const EdgeContact& e : edges)
    for (std::size_t i = 0; i < circles.size(); ++i) {
      const DiskCircle& c = circles[i];
      if (c.full || c.obstacle != e.obstacle || !((c.center == e.p) || (c.center == e.q))) continue;
      const ExactLine& l = *e.line;
      const Q cx(c.center.x), cy(c.center.y), n2 = l.a * l.a + l.b * l.b;
      const Q off = (l.a * cx + l.b * cy - l.c) / n2;  // the centre is off * (a, b) from the line
      const Q px = cx - off * l.a, py = cy - off * l.b;
      // (at distance r from the line: it is the edge's offset line, so always; kept exact)
      if ((px - cx) * (px - cx) + (py - cy) * (py - cy) != Q(r) * Q(r)) continue;
      DiskContact k = contact_through(px, py, px - cx, py - cy, true);
      k.line = e.line;  // (the same line: shared, as the door's)
      if (r == 0) {  // (the centre on the line: the direction is the edge's, towards the door)
        k.dir = e.away;
        k.angle = std::atan2(k.dir.y, k.dir.x);
      }
      add_contact(contacts[i], std::move(k));
    }
}

// An isolated circle has no material within (its ring + r) of its centre, and its ring inside
// the free box: beyond the pinch window whenever the window is narrower than the ring's margin.
bool isolation_rules_out_pinch(const DiskCircle& c, double inflation) {
  return c.isolated && std::ldexp(inflation, 10) < c.grown * (1 / std::cos(kIsolationHalfAngle) - 1) / 2;
}

}  // namespace

std::vector<DiskCircle> disk_circles(const std::vector<Obstacle>& obstacles,
                                     const std::vector<std::vector<ConvexPiece>>& pieces, double r, double inflation,
                                     const std::optional<Box>& free_box) {
  std::vector<DiskCircle> out;
  std::size_t vertices = 0;  // at most one circle each (a DiskCircle is large: no regrowth)
  for (const Obstacle& o : obstacles) {
    vertices += o.kind == Obstacle::Kind::circle;
    for (const Polygon& p : o.polygons) {
      vertices += p.outer.size();
      for (const Ring& h : p.holes) vertices += h.size();
    }
  }
  out.reserve(vertices);
  std::vector<Box> boxes;  // each obstacle's, once: every circle's certificate scans them
  for (const Obstacle& o : obstacles) {
    boxes.push_back({INFINITY, INFINITY, -INFINITY, -INFINITY});
    extend(boxes.back(), o);
  }
  const BoxGrid grid(boxes);
  // isolated, or near a pinch and grown there by its own inflation (the graph's, or less), and
  // its contacts when tight
  std::vector<std::vector<DiskContact>> contacts;  // per circle, while they are made
  std::vector<EdgeContact> edges;                  // the tight circles' edge contacts
  auto certify = [&](DiskCircle& c) {
    contacts.emplace_back();
    if (!(inflation > 0)) return;
    c.isolated = isolated(c, obstacles, boxes, grid, pieces, r, free_box);
    if (isolation_rules_out_pinch(c, inflation)) return;
    PinchInflation pinch = near_pinch(c, obstacles, boxes, grid, pieces, r, inflation, free_box);
    c.tight = pinch.tight;
    c.unresolved = pinch.unresolved;
    // (a point robot's vertex at a door of width 0, a point the route can turn at exactly: not
    // grown, which would close the door; unresolved all the same)
    c.grown = c.radius == 0 && pinch.tight ? 0 : c.radius + pinch.inflation;
    contacts.back() = std::move(pinch.contacts);
    edges.insert(edges.end(), pinch.edges.begin(), pinch.edges.end());
  };
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    if (o.kind == Obstacle::Kind::circle) {
      DiskCircle c;
      c.center = o.circle.center;
      c.radius = o.circle.radius + r;
      c.grown = c.radius + inflation;
      c.full = true;
      c.obstacle = i;
      certify(c);
      out.push_back(c);
      continue;
    }
    auto ring_circles = [&](const Ring& ring) {
      const std::size_t m = ring.size();
      for (std::size_t k = 0; k < m; ++k) {
        const Point u = ring[(k + m - 1) % m], v = ring[k], w = ring[(k + 1) % m];
        if (orientation(u, v, w) <= 0) continue;  // reflex or straight: no path bends there
        DiskCircle c;
        c.center = v;
        c.radius = r;
        c.grown = r + inflation;
        c.cone_from = unit({v.y - u.y, u.x - v.x});  // outward (right) normals: material on the left
        c.cone_to = unit({w.y - v.y, v.x - w.x});
        c.cone_start = std::atan2(c.cone_from.y, c.cone_from.x);
        c.cone_width = std::atan2(c.cone_from.x * c.cone_to.y - c.cone_from.y * c.cone_to.x,
                                  c.cone_from.x * c.cone_to.x + c.cone_from.y * c.cone_to.y);
        c.obstacle = i;
        certify(c);
        out.push_back(c);
      }
    };
    for (const Polygon& p : o.polygons) {
      ring_circles(p.outer);
      for (const Ring& h : p.holes) ring_circles(h);
    }
  }
  add_edge_ends(out, edges, contacts, r);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!contacts[i].empty()) out[i].contacts = std::make_shared<const std::vector<DiskContact>>(std::move(contacts[i]));
  return out;
}

const DiskContact* contact_at(const DiskCircle& c, Point dir) {
  if (!c.contacts) return nullptr;
  for (const DiskContact& k : *c.contacts)
    if (k.line && std::abs(dir.x * k.dir.y - dir.y * k.dir.x) < kAtContact && dir.x * k.dir.x + dir.y * k.dir.y > 0)
      return &k;
  return nullptr;
}

}  // namespace psoplan
