#include "psoplan/geometry/polygon_validity.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include <CGAL/Polygon_2_algorithms.h>

#include "epick.h"
#include "psoplan/geometry/box_grid.h"

namespace psoplan {
namespace {
using detail::orient;
using detail::to_cgal;

void drop_repeated_vertices(Ring& ring) {
  Ring out;
  for (Point p : ring)
    if (out.empty() || out.back() != p) out.push_back(p);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  ring.swap(out);
}

std::size_t distinct_vertices(const Ring& ring) {
  std::set<std::pair<double, double>> s;
  for (Point p : ring) s.insert({p.x, p.y});
  return s.size();
}

struct Edge {
  std::size_t ring, index;
  Point a, b;
  double xmin() const { return std::min(a.x, b.x); }
  double xmax() const { return std::max(a.x, b.x); }
  double ymin() const { return std::min(a.y, b.y); }
  double ymax() const { return std::max(a.y, b.y); }
};

std::string ring_name(std::size_t ring) {
  return ring == 0 ? "outer ring" : "hole " + std::to_string(ring - 1);
}

// Edges a-b and b-c of one ring meet at b; they overlap iff collinear and c doubles back.
bool spike(Point a, Point b, Point c) {
  return orient(a, b, c) == 0 && CGAL::angle(to_cgal(a), to_cgal(b), to_cgal(c)) == CGAL::ACUTE;
}

// "" when e and f meet at most in points that do not cross; else what they do.
std::string contact(const Edge& e, const Edge& f) {
  int o1 = orient(e.a, e.b, f.a), o2 = orient(e.a, e.b, f.b);
  int o3 = orient(f.a, f.b, e.a), o4 = orient(f.a, f.b, e.b);
  if (o1 == 0 && o2 == 0) {  // collinear: overlapping for a positive length?
    const bool by_x = e.a.x != e.b.x;  // compare along x unless the common line is vertical
    auto key = [by_x](Point p) { return by_x ? p.x : p.y; };
    double lo = std::max(std::min(key(e.a), key(e.b)), std::min(key(f.a), key(f.b)));
    double hi = std::min(std::max(key(e.a), key(e.b)), std::max(key(f.a), key(f.b)));
    return lo < hi ? "share a piece of edge" : "";
  }
  if (o1 * o2 < 0 && o3 * o4 < 0) return "overlap (their edges cross)";
  return "";
}

// Checks one pair of edges; returns a fault or "".
std::string check_pair(const Edge& e, const Edge& f, const std::vector<Ring>& rings) {
  const std::size_t n = rings[e.ring].size();
  if (e.ring == f.ring && ((e.index + 1) % n == f.index || (f.index + 1) % n == e.index)) {
    const Edge& first = (e.index + 1) % n == f.index ? e : f;
    const Edge& second = &first == &e ? f : e;
    if (!spike(first.a, first.b, second.b)) return "";
    return ring_name(e.ring) + " doubles back on itself at vertex " + std::to_string(second.index);
  }
  if (e.ring != f.ring) {  // rings may touch at points (OGC), not cross or share an edge
    std::string c = contact(e, f);
    if (c.empty()) return "";
    return ring_name(std::min(e.ring, f.ring)) + " and " + ring_name(std::max(e.ring, f.ring)) +
           (c[0] == 's' ? " share a piece of edge" : " cross");
  }
  detail::Epick::Segment_2 s(to_cgal(e.a), to_cgal(e.b)), t(to_cgal(f.a), to_cgal(f.b));
  if (!CGAL::do_intersect(s, t)) return "";
  return ring_name(e.ring) + " is self-intersecting (edges " +
         std::to_string(std::min(e.index, f.index)) + " and " +
         std::to_string(std::max(e.index, f.index)) + ")";
}

// Sweep over x: only edges whose x-ranges overlap are compared.
std::string first_crossing(const std::vector<Ring>& rings) {
  std::vector<Edge> edges;
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t i = 0; i < rings[r].size(); ++i)
      edges.push_back({r, i, rings[r][i], rings[r][(i + 1) % rings[r].size()]});
  std::sort(edges.begin(), edges.end(),
            [](const Edge& e, const Edge& f) { return e.xmin() < f.xmin(); });
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size() && edges[j].xmin() <= edges[i].xmax(); ++j) {
      if (edges[j].ymin() > edges[i].ymax() || edges[j].ymax() < edges[i].ymin()) continue;
      std::string fault = check_pair(edges[i], edges[j], rings);
      if (!fault.empty()) return fault;
    }
  }
  return "";
}

CGAL::Bounded_side side_of(const Ring& ring, Point p) {
  std::vector<detail::EPoint> pts;
  pts.reserve(ring.size());
  for (Point q : ring) pts.push_back(to_cgal(q));
  return CGAL::bounded_side_2(pts.begin(), pts.end(), to_cgal(p), detail::Epick());
}

// Orientation of a simple ring, read at its lexicographically smallest vertex (exact).
bool counter_clockwise(const Ring& ring) {
  auto lower = [](Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::size_t m = std::min_element(ring.begin(), ring.end(), lower) - ring.begin();
  std::size_t n = ring.size();
  return orient(ring[(m + n - 1) % n], ring[m], ring[(m + 1) % n]) > 0;
}

std::vector<Edge> all_edges(const Polygon& p) {
  std::vector<Edge> out;
  std::vector<const Ring*> rings{&p.outer};
  for (const Ring& h : p.holes) rings.push_back(&h);
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t i = 0; i < rings[r]->size(); ++i)
      out.push_back({r, i, (*rings[r])[i], (*rings[r])[(i + 1) % rings[r]->size()]});
  return out;
}

// Strictly inside the region (inside the shell, outside every hole's closure).
bool region_contains(const Polygon& p, Point q) {
  if (side_of(p.outer, q) != CGAL::ON_BOUNDED_SIDE) return false;
  for (const Ring& h : p.holes)
    if (side_of(h, q) != CGAL::ON_UNBOUNDED_SIDE) return false;
  return true;
}

}  // namespace

std::string multipolygon_fault(const std::vector<Polygon>& members) {
  for (std::size_t i = 0; i < members.size(); ++i)
    for (std::size_t j = i + 1; j < members.size(); ++j) {
      const std::string pair = "polygons " + std::to_string(i) + " and " + std::to_string(j) + " ";
      if (!boxes_meet(bounding_box(members[i].outer), bounding_box(members[j].outer))) continue;
      const std::vector<Edge> ei = all_edges(members[i]), ej = all_edges(members[j]);
      for (const Edge& e : ei)
        for (const Edge& f : ej) {
          if (std::max(e.a.x, e.b.x) < std::min(f.a.x, f.b.x) || std::max(f.a.x, f.b.x) < std::min(e.a.x, e.b.x) ||
              std::max(e.a.y, e.b.y) < std::min(f.a.y, f.b.y) || std::max(f.a.y, f.b.y) < std::min(e.a.y, e.b.y))
            continue;
          std::string c = contact(e, f);
          if (!c.empty()) return pair + c;
        }
      for (Point q : members[i].outer)
        if (region_contains(members[j], q)) return pair + "overlap";
      for (Point q : members[j].outer)
        if (region_contains(members[i], q)) return pair + "overlap";
    }
  return "";
}

std::string normalise_polygon(Polygon& polygon) {
  std::vector<Ring> rings;
  rings.push_back(polygon.outer);
  for (const Ring& h : polygon.holes) rings.push_back(h);
  for (std::size_t r = 0; r < rings.size(); ++r) {
    drop_repeated_vertices(rings[r]);
    if (distinct_vertices(rings[r]) < 3)
      return ring_name(r) + " has fewer than 3 distinct vertices";
  }
  std::string fault = first_crossing(rings);
  if (!fault.empty()) return fault;
  // Rings cross nowhere, so one vertex off a ring's boundary tells on which side all of them are.
  auto side_of_ring = [&](std::size_t of, std::size_t ring) {
    for (Point q : rings[ring]) {
      CGAL::Bounded_side b = side_of(rings[of], q);
      if (b != CGAL::ON_BOUNDARY) return b;
    }
    return CGAL::ON_BOUNDARY;
  };
  for (std::size_t h = 1; h < rings.size(); ++h) {
    if (side_of_ring(0, h) != CGAL::ON_BOUNDED_SIDE) return ring_name(h) + " lies outside the outer ring";
    for (std::size_t g = 1; g < rings.size(); ++g)
      if (g != h && side_of_ring(g, h) != CGAL::ON_UNBOUNDED_SIDE)
        return ring_name(h) + " lies inside " + ring_name(g);
  }
  for (std::size_t r = 0; r < rings.size(); ++r)
    if (counter_clockwise(rings[r]) != (r == 0)) std::reverse(rings[r].begin(), rings[r].end());
  polygon.outer = rings[0];
  polygon.holes.assign(rings.begin() + 1, rings.end());
  return "";
}

}  // namespace psoplan
