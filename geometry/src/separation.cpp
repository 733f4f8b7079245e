#include "psoplan/geometry/separation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>

#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/predicates.h"

namespace psoplan {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// One open convex blocked set: a piece or a circle grown by r (obstacle >= 0), or the half-plane
// outside one side of the free box (side 0..3: x < xmin, x > xmax, y < ymin, y > ymax).
struct Blocker {
  const std::vector<Point>* piece = nullptr;
  const Circle* circle = nullptr;
  int side = -1;
  std::size_t obstacle = 0;
  Box box;  // the grown set's box (a side's: unbounded)
  Point anchor;
};

class Blockers {
 public:
  // (start, goal: anchors and witnesses are kept off their line, so that the crossings counted
  // against their segment are proper ones)
  Blockers(const ConfigurationSpace& cs, Point start, Point goal)
      : r_(cs.options().robot_radius), free_box_(cs.free_box()), s_(start), g_(goal) {
    for (const ConvexCell& cell : cs.cells()) {
      Blocker b;
      b.obstacle = cell.obstacle;
      if (cell.piece.empty()) {
        b.circle = &cs.obstacles()[cell.obstacle].circle;
        b.anchor = b.circle->center;
        const double reach = (b.circle->radius + r_) * (1 + 0x1p-40);
        b.box = {b.anchor.x - reach, b.anchor.y - reach, b.anchor.x + reach, b.anchor.y + reach};
      } else {
        b.piece = &cell.piece;
        Box box{INFINITY, INFINITY, -INFINITY, -INFINITY};
        double x = 0, y = 0;
        for (Point p : cell.piece) extend(box, p), x += p.x, y += p.y;
        b.anchor = {x / cell.piece.size(), y / cell.piece.size()};
        b.box = grown_box({box.xmin, box.ymin}, {box.xmax, box.ymax}, widened(r_));
      }
      if (settle_anchor(b, cell)) all_.push_back(b);
    }
    if (free_box_) {
      const Box& f = *free_box_;
      const double w = std::max(f.xmax - f.xmin, f.ymax - f.ymin) + 1;
      const Point anchors[] = {{f.xmin - w, (f.ymin + f.ymax) / 2}, {f.xmax + w, (f.ymin + f.ymax) / 2},
                               {(f.xmin + f.xmax) / 2, f.ymin - w}, {(f.xmin + f.xmax) / 2, f.ymax + w}};
      for (int side = 0; side < 4; ++side) {
        Blocker b;
        b.side = side;
        b.anchor = anchors[side];
        b.box = {-INFINITY, -INFINITY, INFINITY, INFINITY};
        for (double shift : {0.0, 1.0, -1.0, 2.0})
          if (Point p = side < 2 ? Point{b.anchor.x, b.anchor.y + shift * w / 8} : Point{b.anchor.x + shift * w / 8, b.anchor.y};
              off_line(p) && inside(b, p)) {
            b.anchor = p;
            all_.push_back(b);
            break;
          }
      }
    }
  }
  const std::vector<Blocker>& all() const { return all_; }

  // Exactly: is p strictly inside the blocker (closer than r, or strictly outside the side)?
  bool inside(const Blocker& b, Point p) const {
    if (b.side >= 0) {
      const Box& f = *free_box_;
      return b.side == 0 ? p.x < f.xmin : b.side == 1 ? p.x > f.xmax : b.side == 2 ? p.y < f.ymin : p.y > f.ymax;
    }
    if (!(r_ > 0)) return false;  // (a point robot: the open piece; not decided here)
    return b.circle ? !detail::segment_clears_circle(*b.circle, r_, p, p) : !detail::segment_clears_piece(*b.piece, r_, p, p);
  }

  // A point strictly inside both, off the start-goal line, or nullopt (none found: they may still meet).
  std::optional<Point> witness(const Blocker& a, const Blocker& b) const {
    const double d = std::ldexp(r_, -20);
    for (Point c : candidates(a, b))
      for (Point shift : {Point{0, 0}, Point{d, 0}, Point{0, d}, Point{-d, 0}, Point{0, -d}}) {
        const Point p{c.x + shift.x, c.y + shift.y};
        if (std::isfinite(p.x) && std::isfinite(p.y) && off_line(p) && inside(a, p) && inside(b, p)) return p;
      }
    return std::nullopt;
  }

 private:
  // The point of the blocker's material nearest p (in doubles), and its side's.
  Point nearest(const Blocker& b, Point p) const {
    if (b.circle) {
      const double dx = p.x - b.circle->center.x, dy = p.y - b.circle->center.y, l = std::hypot(dx, dy);
      if (!(l > 0)) return b.circle->center;
      return {b.circle->center.x + b.circle->radius * dx / l, b.circle->center.y + b.circle->radius * dy / l};
    }
    const std::vector<Point>& v = *b.piece;
    Point best = v[0];
    double best_d = INFINITY;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Point a = v[k], c = v[(k + 1) % v.size()];
      const double dx = c.x - a.x, dy = c.y - a.y, l2 = dx * dx + dy * dy;
      double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      const Point q{a.x + t * dx, a.y + t * dy};
      const double d = std::hypot(q.x - p.x, q.y - p.y);
      if (d < best_d) best_d = d, best = q;
    }
    return best;
  }
  // The blocker's material furthest towards the side (least x for side 0, and so on).
  static Point extreme(const Blocker& b, int side) {
    const double sign = side % 2 == 0 ? -1 : 1;
    auto key = [&](Point p) { return sign * (side < 2 ? p.x : p.y); };
    if (b.circle) {
      const Point c = b.circle->center;
      const double R = b.circle->radius;
      return side < 2 ? Point{c.x + sign * R, c.y} : Point{c.x, c.y + sign * R};
    }
    Point best = b.piece->front();
    for (Point p : *b.piece)
      if (key(p) > key(best)) best = p;
    return best;
  }
  std::vector<Point> candidates(const Blocker& a, const Blocker& b) const {
    if (a.side >= 0 && b.side >= 0) {  // two sides: their corner region
      const Box& f = *free_box_;
      const double w = std::max(f.xmax - f.xmin, f.ymax - f.ymin) + 1;
      const double x = a.side == 0 || b.side == 0 ? f.xmin - w : f.xmax + w;
      const double y = a.side == 2 || b.side == 2 ? f.ymin - w : f.ymax + w;
      return {{x, y}};
    }
    if (b.side >= 0) return candidates(b, a);
    if (a.side >= 0) {  // b's material nearest the side, pushed out beyond it by less than r
      const Box& f = *free_box_;
      const Point m = extreme(b, a.side);
      const double edge[] = {f.xmin, f.xmax, f.ymin, f.ymax};
      const bool along_x = a.side < 2;
      const double sign = a.side % 2 == 0 ? -1 : 1;
      const double mine = along_x ? m.x : m.y;
      const double beyond = (mine + sign * r_ + edge[a.side]) / 2;  // between the side and mine + r
      return {along_x ? Point{beyond, m.y} : Point{m.x, beyond}};
    }
    // the nearest points of the two, and their midpoint, refined twice
    Point pa = nearest(a, b.anchor), pb = nearest(b, pa);
    for (int k = 0; k < 3; ++k) pa = nearest(a, pb), pb = nearest(b, pa);
    return {{(pa.x + pb.x) / 2, (pa.y + pb.y) / 2}, pa, pb};
  }

  bool off_line(Point p) const { return orientation(s_, g_, p) != 0; }
  // An anchor inside the blocker and off the line: its centre, else between it and a vertex.
  bool settle_anchor(Blocker& b, const ConvexCell& cell) const {
    std::vector<Point> tries{b.anchor};
    if (b.circle) {
      const double h = b.circle->radius / 2;
      for (Point d : {Point{h, 0}, Point{0, h}, Point{-h, 0}, Point{0, -h}})
        tries.push_back({b.anchor.x + d.x, b.anchor.y + d.y});
    } else {
      for (Point v : cell.piece) tries.push_back({(b.anchor.x + v.x) / 2, (b.anchor.y + v.y) / 2});
    }
    for (Point p : tries)
      if (off_line(p) && inside(b, p)) return b.anchor = p, true;
    return false;
  }

  double r_;
  std::optional<Box> free_box_;
  Point s_, g_;
  std::vector<Blocker> all_;
};

// Do segments pq and ab cross properly (each strictly on both sides of the other's line)?
// 1: yes, 0: no, -1: they touch or are collinear (not counted).
int crossing(Point p, Point q, Point a, Point b) {
  const int o1 = orientation(p, q, a), o2 = orientation(p, q, b), o3 = orientation(a, b, p), o4 = orientation(a, b, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return 1;
  if ((o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) && !(o1 * o2 > 0) && !(o3 * o4 > 0)) return -1;
  return 0;
}

// The winding number of the closed polygon round p (p not on it), exactly.
int winding(const std::vector<Point>& v, Point p) {
  int w = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Point a = v[k], b = v[(k + 1) % v.size()];
    if (a.y <= p.y) {
      if (b.y > p.y && orientation(a, b, p) > 0) ++w;
    } else if (b.y <= p.y && orientation(a, b, p) < 0) {
      --w;
    }
  }
  return w;
}

}  // namespace

std::optional<Separation> separating_curve(const ConfigurationSpace& cs, Point start, Point goal) {
  if (!(cs.options().robot_radius > 0)) return std::nullopt;
  if (start == goal) return std::nullopt;
  const Blockers blockers(cs, start, goal);
  const std::vector<Blocker>& all = blockers.all();
  if (all.empty()) return std::nullopt;
  // who meets whom: boxes first (a grid over the finite ones), then a witness
  std::vector<Box> boxes;
  for (const Blocker& b : all) boxes.push_back(b.side >= 0 ? Box{0, 0, 0, 0} : b.box);
  const BoxGrid grid(boxes);
  struct Edge {
    std::uint32_t to;
    Point witness;
    int parity;  // of the crossings of anchor -> witness -> anchor with start-goal
  };
  std::vector<std::vector<Edge>> edges(all.size());
  auto parity_of = [&](const Blocker& a, Point w, const Blocker& b) {
    const int c1 = crossing(a.anchor, w, start, goal), c2 = crossing(w, b.anchor, start, goal);
    return c1 < 0 || c2 < 0 ? -1 : (c1 + c2) & 1;
  };
  auto connect = [&](std::uint32_t i, std::uint32_t j) {
    const std::optional<Point> w = blockers.witness(all[i], all[j]);
    if (!w) return;
    const int parity = parity_of(all[i], *w, all[j]);
    if (parity < 0) return;
    edges[i].push_back({j, *w, parity});
    edges[j].push_back({i, *w, parity});
  };
  for (std::uint32_t i = 0; i < all.size(); ++i) {
    if (all[i].side >= 0) {
      for (std::uint32_t j = 0; j < all.size(); ++j)
        if (j != i && (all[j].side < 0 || j > i)) connect(i, j);
      continue;
    }
    grid.query(all[i].box, [&](std::uint32_t j) {
      if (j > i && all[j].side < 0 && boxes_meet(all[i].box, all[j].box)) connect(i, j);
    });
  }
  // parity labels by breadth-first search; an edge against them closes an odd cycle
  std::vector<int> label(all.size(), -1);
  std::vector<std::uint32_t> parent(all.size(), kNone);
  std::vector<Point> via(all.size());
  for (std::uint32_t root = 0; root < all.size(); ++root) {
    if (label[root] >= 0) continue;
    label[root] = 0;
    std::deque<std::uint32_t> queue{root};
    while (!queue.empty()) {
      const std::uint32_t u = queue.front();
      queue.pop_front();
      for (const Edge& e : edges[u]) {
        if (label[e.to] < 0) {
          label[e.to] = label[u] ^ e.parity, parent[e.to] = u, via[e.to] = e.witness;
          queue.push_back(e.to);
          continue;
        }
        if ((label[u] ^ e.parity) == label[e.to]) continue;
        // the cycle: u up to the common ancestor, then down to e.to, closed by the edge
        std::vector<std::uint32_t> up, down;
        for (std::uint32_t x = u; x != kNone; x = parent[x]) up.push_back(x);
        for (std::uint32_t x = e.to; x != kNone; x = parent[x]) down.push_back(x);
        while (up.size() > 1 && down.size() > 1 && up[up.size() - 2] == down[down.size() - 2]) up.pop_back(), down.pop_back();
        Separation s;
        auto visit = [&](std::uint32_t x) {
          s.curve.push_back(all[x].anchor);
          if (all[x].side >= 0) s.bounds = true;
          else s.obstacles.push_back(all[x].obstacle);
        };
        // u, its witness towards its parent, the parent, ..., the ancestor, ..., e.to's side back down
        for (std::size_t k = 0; k < up.size(); ++k) {
          visit(up[k]);
          if (k + 1 < up.size()) s.curve.push_back(via[up[k]]);
        }
        for (std::size_t k = down.size() - 1; k-- > 0;) {
          s.curve.push_back(via[down[k]]);
          visit(down[k]);
        }
        s.curve.push_back(e.witness);
        if (winding(s.curve, start) == winding(s.curve, goal)) continue;  // (not a proof: look on)
        std::sort(s.obstacles.begin(), s.obstacles.end());
        s.obstacles.erase(std::unique(s.obstacles.begin(), s.obstacles.end()), s.obstacles.end());
        return s;
      }
    }
  }
  return std::nullopt;
}

}  // namespace psoplan
