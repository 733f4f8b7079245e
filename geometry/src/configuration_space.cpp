#include "psoplan/geometry/configuration_space.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cstring>
#include <boost/iterator/function_output_iterator.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <typeindex>

#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/cspace_internals.h"
#include "psoplan/geometry/disk_circles.h"
#include "psoplan/geometry/path_validator.h"
#include "convex_cells.h"
#include "cspace_union.h"
#include "disk_cspace.h"
#include "disk_polygon.h"
#include "epick.h"

namespace psoplan {
namespace {
using detail::orient;

// Bounds shrunk by r, each side rounded inward so that a double inside it is exactly inside.
std::optional<Box> shrink_exactly(const Box& b, double r) {
  const double inf = std::numeric_limits<double>::infinity();
  auto lower = [&](double v) {
    double lo = v + r;
    if (CGAL::Gmpq(lo) < CGAL::Gmpq(v) + CGAL::Gmpq(r)) lo = std::nextafter(lo, inf);
    return lo;
  };
  auto upper = [&](double v) {
    double hi = v - r;
    if (CGAL::Gmpq(hi) > CGAL::Gmpq(v) - CGAL::Gmpq(r)) hi = std::nextafter(hi, -inf);
    return hi;
  };
  Box s{lower(b.xmin), lower(b.ymin), upper(b.xmax), upper(b.ymax)};
  if (s.xmin > s.xmax || s.ymin > s.ymax) return std::nullopt;
  return s;
}

// Hot: always inlined (as out-of-line calls the paper planner ran 1.5x slower).
[[gnu::always_inline]] inline bool inside_open(const ConvexCell& c, Point p) {
  if (!(c.box.xmin < p.x && p.x < c.box.xmax && c.box.ymin < p.y && p.y < c.box.ymax))
    return false;
  const std::size_t n = c.vertices.size();
  for (std::size_t i = 0; i < n; ++i)
    if (orient(c.vertices[i], c.vertices[(i + 1) % n], p) <= 0) return false;
  return true;
}

// Separating-axis test against the cell's open interior: the segment misses it iff one of the
// cell's edge lines, or the segment's own line, weakly separates the two. All predicates exact
// (the box, and the segment's line against the box first: the cell lies in its box, so a line
// that passes beside the box misses the cell).
[[gnu::always_inline]] inline bool meets_interior(const ConvexCell& c, Point a, Point b) {
  if (std::max(a.x, b.x) <= c.box.xmin || std::min(a.x, b.x) >= c.box.xmax ||
      std::max(a.y, b.y) <= c.box.ymin || std::min(a.y, b.y) >= c.box.ymax)
    return false;
  if (line_passes_beside(c.box, a, b)) return false;
  const std::size_t n = c.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    Point p = c.vertices[i], q = c.vertices[(i + 1) % n];
    if (orient(p, q, a) <= 0 && orient(p, q, b) <= 0) return false;
  }
  bool left = false, right = false;
  for (std::size_t i = 0; i < n && !(left && right); ++i) {
    const int o = orient(a, b, c.vertices[i]);
    left |= o > 0;
    right |= o < 0;
  }
  return left && right;
}

// Does segment ab (a == b: a point) meet the open box? Exact comparisons.
inline bool meets_open_box(const Box& box, Point a, Point b) {
  return !(std::max(a.x, b.x) <= box.xmin || std::min(a.x, b.x) >= box.xmax || std::max(a.y, b.y) <= box.ymin ||
           std::min(a.y, b.y) >= box.ymax);
}

// Point robot: a seam's relative interior is inside its obstacle.
bool on_seam_interior(const detail::Seam& s, Point p) {
  if (orient(s.a, s.b, p) != 0 || p == s.a || p == s.b) return false;
  return within_segment_box(s.a, s.b, p);
}

// Position along the seam's dominant axis; exact for collinear double points.
double along(const detail::Seam& s, Point p) {
  return std::abs(s.b.x - s.a.x) >= std::abs(s.b.y - s.a.y) ? p.x : p.y;
}

// Does ab share a piece of positive length with the seam?
bool overlaps_seam(const detail::Seam& s, Point a, Point b) {
  if (orient(s.a, s.b, a) != 0 || orient(s.a, s.b, b) != 0) return false;
  double s0 = along(s, s.a), s1 = along(s, s.b), t0 = along(s, a), t1 = along(s, b);
  return std::max(std::min(s0, s1), std::min(t0, t1)) < std::min(std::max(s0, s1), std::max(t0, t1));
}

Box bounding_box(const std::vector<ConvexCell>& cells, const std::optional<Box>& free) {
  Box e = free ? *free : cells.front().box;
  for (const ConvexCell& c : cells) extend(e, c.box);
  return e;
}

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using IndexPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using IndexBox = bg::model::box<IndexPoint>;
using IndexValue = std::pair<IndexBox, std::size_t>;
using CellIndex = bgi::rtree<IndexValue, bgi::quadratic<16>>;

IndexBox index_box(const Box& b) { return {{b.xmin, b.ymin}, {b.xmax, b.ymax}}; }

// The boxes of `pieces` consecutive pieces of segment ab, which together contain it exactly:
// it is cut at parameters t_i = i / pieces (doubles), each cut point computed in doubles and
// each box widened by a bound on that rounding, so no piece is missed. Box i (0-based) on call.
class CoveringBoxes {
 public:
  CoveringBoxes(Point a, Point b, std::size_t pieces) : a_(a), b_(b), d_{b.x - a.x, b.y - a.y}, pieces_(pieces) {
    // fl(a + t fl(b - a)) is within 4 u (|a| + |b|) of a + t (b - a) for t in [0, 1] (u = 2^-53,
    // to first order): u (|a| + |b|) from the difference, as much from the product, and twice
    // that from the sum (which is at most 2 (|a| + |b|)); 2^-50 is 8 u, and the floor covers
    // underflow
    margin_ = {0x1p-50 * (std::abs(a.x) + std::abs(b.x)) + 0x1p-1000,
               0x1p-50 * (std::abs(a.y) + std::abs(b.y)) + 0x1p-1000};
  }
  std::size_t size() const { return pieces_; }
  IndexBox operator[](std::size_t i) const {
    const Point p = at(i), q = at(i + 1);
    return {{std::min(p.x, q.x) - margin_.x, std::min(p.y, q.y) - margin_.y},
            {std::max(p.x, q.x) + margin_.x, std::max(p.y, q.y) + margin_.y}};
  }

 private:
  Point at(std::size_t i) const {
    if (i == 0) return a_;
    if (i == pieces_) return b_;
    const double t = static_cast<double>(i) / pieces_;
    return {a_.x + t * d_.x, a_.y + t * d_.y};
  }
  Point a_, b_, d_, margin_;
  std::size_t pieces_;
};

}  // namespace

struct ConfigurationSpace::Impl {
  std::vector<Obstacle> obstacles;
  CSpaceOptions options;
  std::vector<ConvexCell> cells;
  // The edge grids of the cells whose pieces have many vertices (index: the cell's; empty when
  // no piece has): the disk's tests on them look at the edges near the segment only.
  std::vector<std::unique_ptr<detail::PieceEdges>> piece_edges;
  // per cell of many vertices: a grid of its vertices' edges, made on first use
  struct CellEdges {
    std::once_flag made;
    BoxGrid grid;
  };
  std::vector<std::unique_ptr<CellEdges>> cell_edges;
  std::vector<detail::Seam> seams;
  std::vector<Point> kgon;
  std::optional<Box> free_box;
  bool bounds_empty = false;  // bounds too small for the disk: nothing is free
  std::optional<Box> extent;
  CellIndex index;  // (built only when the grid is not used)
  // A grid of the cells' boxes answers the same queries faster (Iron Harvest: 2 % of a query),
  // while no grid cell holds more than 64 boxes; a scene whose cells crowd into a few grid cells (a
  // small cluster and one far obstacle) keeps the R-tree, whose cost does not depend on that.
  BoxGrid grid;
  bool use_grid = false;
  double typical_cell_size = 1;  // median box diagonal: how finely long segments are cut
  double build_ms = 0;

  // Below 64 cells a scan with the box reject beats the tree (and stays inlined: measured
  // 1.5x faster on the paper's scenes than going through the callback below).
  bool scan() const { return cells.size() <= 64 || !options.spatial_index; }

  // Does cell c block ab (a == b: a point)? The k-gon cell first: outside it is free. Inside
  // it, model disk asks the exact distance to the cell's own piece (a polygon's k-gon cells are
  // exact for r = 0; a circle's never are).
  const detail::PieceEdges* edges_of(const ConvexCell& c) const {
    return piece_edges.empty() ? nullptr : piece_edges[&c - cells.data()].get();
  }

  [[gnu::always_inline]] bool blocks(const ConvexCell& c, Point a, Point b) const {
    const double r = options.robot_radius;
    // A piece of many vertices: its k-gon cell's test costs as much as the piece's, so the
    // indexed piece test decides alone after the box. The same answer: a segment nearer than r
    // to the piece meets the open cell, which contains the piece grown by the open disk.
    if (!piece_edges.empty() && options.cspace == CSpaceModel::disk && r > 0)
      if (const detail::PieceEdges* edges = piece_edges[&c - cells.data()].get())
        return meets_open_box(c.box, a, b) && !detail::segment_clears_piece(*edges, r, a, b);
    if (!(a == b ? inside_open(c, a) : meets_interior(c, a, b))) return false;
    if (options.cspace == CSpaceModel::kgon) return true;
    if (c.piece.empty()) return !detail::segment_clears_circle(obstacles[c.obstacle].circle, r, a, b);
    return r == 0 || !detail::segment_clears_piece(c.piece, r, a, b);
  }

  // Calls f on every cell whose box may meet segment ab (grid or R-tree), piece by piece from a to b,
  // each cell once; stops when f returns true (a blocked segment usually stops early).
  template <class F>
  void for_cells_near(Point a, Point b, F f) const {
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    // clamped as a double: the ratio may exceed any integer (tiny cells, a long segment)
    const std::size_t pieces =
        static_cast<std::size_t>(std::min(length / (2 * typical_cell_size), 63.0)) + 1;
    // Not reentrant: f must not test points or segments itself. The buffers are reused (no
    // allocation per test). A cell met by several pieces is tested once: `seen` holds the
    // call's stamp (stamps grow per call, so another C-space's marks never match).
    // One thread-local block, initial-exec: in a shared object (the Python module) the default
    // model looks each variable up through __tls_get_addr on every segment test.
    struct Scratch {
      std::vector<std::size_t> hits;
      std::vector<unsigned> seen;
      unsigned stamp = 0;
    };
    static thread_local Scratch scratch __attribute__((tls_model("initial-exec")));
    // references, not a structured binding: a lambda below captures one (C++17 forbids that)
    std::vector<std::size_t>& hits = scratch.hits;
    std::vector<unsigned>& seen = scratch.seen;
    unsigned& stamp = scratch.stamp;
    if (seen.size() < cells.size()) seen.resize(cells.size(), 0);
    if (++stamp == 0) {
      std::fill(seen.begin(), seen.end(), 0);
      stamp = 1;
    }
    const CoveringBoxes boxes(a, b, pieces);  // made one at a time: a blocked segment stops early
    for (std::size_t piece = 0; piece < boxes.size(); ++piece) {
      hits.clear();
      const IndexBox q = boxes[piece];
      if (use_grid)
        grid.query({q.min_corner().get<0>(), q.min_corner().get<1>(), q.max_corner().get<0>(), q.max_corner().get<1>()},
                   [&](std::uint32_t i) { hits.push_back(i); });
      else
        index.query(bgi::intersects(q), boost::make_function_output_iterator(
                                            [&](const IndexValue& v) { hits.push_back(v.second); }));
      for (std::size_t i : hits) {
        if (seen[i] == stamp) continue;
        seen[i] = stamp;
        if (f(cells[i])) return;
      }
    }
  }
  bool point_free(Point p) const;
  bool segment_free(Point a, Point b, const DiskCircle* round = nullptr, CellsFirst* first = nullptr) const;

  mutable std::once_flag union_once, disk_once, corners_once;
  mutable std::vector<ConfigurationSpace::Corner> corners;
  // the layer above's caches (cspace_internals.h): one per (type, key), each made once
  struct CacheSlot {
    std::once_flag made;
    std::shared_ptr<void> value;
  };
  mutable std::mutex caches_mutex;
  mutable std::map<std::pair<std::type_index, int>, std::unique_ptr<CacheSlot>> caches;
  mutable std::vector<Polygon> exact_union;
  mutable detail::DiskCSpaceUnion disk_union;
};

const char* to_string(CSpaceModel model) { return model == CSpaceModel::disk ? "disk" : "kgon"; }

namespace {

// A prepared world's byte forms (the cells, the free tangents): counts as uint64, coordinates as
// host doubles, bit for bit, tangent ids as uint32.
class CellWriter {
 public:
  void count(std::size_t n) { raw(static_cast<std::uint64_t>(n)); }
  void point(Point p) { raw(p.x), raw(p.y); }
  void points(const std::vector<Point>& v) {
    count(v.size());
    for (Point p : v) point(p);
  }
  void ids(const std::vector<std::uint32_t>& v) {
    count(v.size());
    for (std::uint32_t id : v) raw(id);
  }
  std::string bytes;

 private:
  template <class T>
  void raw(T v) {
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
};

class CellReader {
 public:
  // `what` begins its messages: "cells", "tangents"
  explicit CellReader(std::string_view bytes, const char* what = "cells") : bytes_(bytes), what_(what) {}
  std::size_t count(std::size_t most) {
    const auto n = raw<std::uint64_t>();
    if (n > most) throw std::invalid_argument(what_ + ": a count beyond the bytes left");
    return static_cast<std::size_t>(n);
  }
  Point point() {
    const double x = raw<double>(), y = raw<double>();
    return {x, y};
  }
  std::vector<Point> points() {
    std::vector<Point> v(count(left() / 16));
    for (Point& p : v) p = point();
    return v;
  }
  std::vector<std::uint32_t> ids() {
    std::vector<std::uint32_t> v(count(left() / 4));
    for (std::uint32_t& id : v) id = raw<std::uint32_t>();
    return v;
  }
  std::size_t left() const { return bytes_.size() - at_; }

 private:
  template <class T>
  T raw() {
    if (left() < sizeof(T)) throw std::invalid_argument(what_ + ": truncated");
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string_view bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

detail::CellSet read_cells(std::string_view bytes, std::size_t obstacles) {
  CellReader r(bytes);
  detail::CellSet set;
  set.cells.resize(r.count(r.left() / 56));  // a cell takes 56 bytes at least
  for (ConvexCell& c : set.cells) {
    c.vertices = r.points();
    if (c.vertices.size() < 3) throw std::invalid_argument("cells: a cell with fewer than 3 vertices");
    for (Point v : c.vertices)
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw std::invalid_argument("cells: a vertex that is not finite");
    const Point lo = r.point(), hi = r.point();
    c.box = {lo.x, lo.y, hi.x, hi.y};
    c.obstacle = r.count(obstacles);
    if (c.obstacle == obstacles) throw std::invalid_argument("cells: an obstacle index out of range");
    c.piece = r.points();
  }
  set.seams.resize(r.count(r.left() / 32));
  for (detail::Seam& seam : set.seams) seam.a = r.point(), seam.b = r.point();
  if (r.left()) throw std::invalid_argument("cells: bytes after the last seam");
  return set;
}

}  // namespace

std::string ConfigurationSpace::cells_bytes() const {
  CellWriter w;
  w.count(impl_->cells.size());
  for (const ConvexCell& c : impl_->cells) {
    w.points(c.vertices);
    w.point({c.box.xmin, c.box.ymin});
    w.point({c.box.xmax, c.box.ymax});
    w.count(c.obstacle);
    w.points(c.piece);
  }
  w.count(impl_->seams.size());
  for (const detail::Seam& seam : impl_->seams) w.point(seam.a), w.point(seam.b);
  return std::move(w.bytes);
}

ConfigurationSpace ConfigurationSpace::from_cells_bytes(const std::vector<Obstacle>& obstacles,
                                                        const CSpaceOptions& options, std::string_view bytes) {
  return ConfigurationSpace(obstacles, options, &bytes);
}

ConfigurationSpace::ConfigurationSpace(const std::vector<Obstacle>& obstacles, const CSpaceOptions& options)
    : ConfigurationSpace(obstacles, options, nullptr) {}

ConfigurationSpace::ConfigurationSpace(const std::vector<Obstacle>& obstacles, const CSpaceOptions& options,
                                       const std::string_view* cells)
    : impl_(std::make_unique<Impl>()) {
  if (!(options.robot_radius >= 0) || !std::isfinite(options.robot_radius))
    throw std::invalid_argument("robot radius must be finite and >= 0");
  if (options.disk_sides < 3) throw std::invalid_argument("disk sides must be >= 3");
  auto t0 = std::chrono::steady_clock::now();
  impl_->obstacles = obstacles;
  impl_->options = options;
  impl_->kgon = detail::disk_polygon(options.robot_radius, 0, options.disk_sides);
  if (options.inscribed && options.cspace != CSpaceModel::kgon)
    throw std::invalid_argument("an inscribed k-gon C-space is a lower bound: model kgon only");
  detail::CellSet set = cells ? read_cells(*cells, obstacles.size())
                              : detail::build_cells(obstacles, options.robot_radius, options.disk_sides, options.inscribed);
  impl_->cells = std::move(set.cells);
  impl_->seams = std::move(set.seams);
  for (std::size_t i = 0; i < impl_->cells.size(); ++i) {
    if (impl_->cells[i].piece.size() >= detail::kIndexedPieceVertices) {
      impl_->piece_edges.resize(impl_->cells.size());
      impl_->piece_edges[i] = std::make_unique<detail::PieceEdges>(impl_->cells[i].piece);
    }
    if (impl_->cells[i].vertices.size() >= detail::kIndexedPieceVertices) {
      impl_->cell_edges.resize(impl_->cells.size());
      impl_->cell_edges[i] = std::make_unique<Impl::CellEdges>();
    }
  }
  if (options.bounds) {
    impl_->free_box = shrink_exactly(*options.bounds, options.robot_radius);
    impl_->bounds_empty = !impl_->free_box;
  }
  if (!impl_->cells.empty() || impl_->free_box)
    impl_->extent = bounding_box(impl_->cells, impl_->free_box);
  std::vector<Box> boxes;
  std::vector<double> sizes;
  for (const ConvexCell& c : impl_->cells) {
    boxes.push_back(c.box);
    sizes.push_back(std::hypot(c.box.xmax - c.box.xmin, c.box.ymax - c.box.ymin));
  }
  // one index, the one the queries use
  impl_->grid = BoxGrid(boxes);
  impl_->use_grid = impl_->grid.densest() <= 64;  // (64 boxes: about one R-tree descent)
  if (!impl_->use_grid) {
    impl_->grid = BoxGrid();
    std::vector<IndexValue> values;
    for (std::size_t i = 0; i < boxes.size(); ++i) values.emplace_back(index_box(boxes[i]), i);
    impl_->index = CellIndex(values.begin(), values.end());  // packed (STR) bulk load
  }
  if (!sizes.empty()) {
    std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
    impl_->typical_cell_size = std::max(sizes[sizes.size() / 2], 1e-300);
  }
  impl_->build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

ConfigurationSpace::~ConfigurationSpace() = default;
ConfigurationSpace::ConfigurationSpace(ConfigurationSpace&&) noexcept = default;
ConfigurationSpace& ConfigurationSpace::operator=(ConfigurationSpace&&) noexcept = default;

bool ConfigurationSpace::Impl::point_free(Point p) const {
  if (bounds_empty) return false;
  if (free_box && !inside_closed(*free_box, p)) return false;
  if (scan()) {
    for (const ConvexCell& c : cells)
      if (blocks(c, p, p)) return false;
  } else {
    bool blocked = false;
    for_cells_near(p, p, [&](const ConvexCell& c) { return blocked = blocks(c, p, p); });
    if (blocked) return false;
  }
  for (const detail::Seam& s : seams)
    if (on_seam_interior(s, p)) return false;
  return true;
}

bool ConfigurationSpace::Impl::segment_free(Point a, Point b, const DiskCircle* round, CellsFirst* first) const {
  if (a == b && !round) return point_free(a);
  if (bounds_empty) return false;
  if (free_box && !(inside_closed(*free_box, a) && inside_closed(*free_box, b)))
    return false;
  auto blocked_by = [&](const ConvexCell& c) {
    return !(round && round->owns(c.obstacle, c.piece, edges_of(c))) && blocks(c, a, b);
  };
  // one blocking cell decides, whichever it is: the recent ones first, then the index
  auto note_at = [first](std::uint32_t cell, std::size_t k) {
    if (first) first->found = true, first->blocker = cell, first->blocker_at = k;
  };
  if (first)
    for (std::size_t k = 0; k < first->count; ++k)
      if (blocked_by(cells[first->cells[k]])) return note_at(first->cells[k], k), false;
  auto note = [&](const ConvexCell& c) {
    if (first) note_at(static_cast<std::uint32_t>(&c - cells.data()), first->count);
  };
  if (scan()) {
    for (const ConvexCell& c : cells)
      if (blocked_by(c)) return note(c), false;
  } else {
    bool blocked = false;
    for_cells_near(a, b, [&](const ConvexCell& c) {
      if (!blocked_by(c)) return false;
      note(c);
      return blocked = true;
    });
    if (blocked) return false;
  }
  for (const detail::Seam& s : seams)
    if (overlaps_seam(s, a, b)) return false;
  return true;
}

bool ConfigurationSpace::point_free(Point p) const { return impl_->point_free(p); }
bool ConfigurationSpace::segment_free(Point a, Point b) const { return impl_->segment_free(a, b); }

const std::vector<ConvexCell>& ConfigurationSpace::cells() const { return impl_->cells; }
const std::vector<Obstacle>& ConfigurationSpace::obstacles() const { return impl_->obstacles; }
const CSpaceOptions& ConfigurationSpace::options() const { return impl_->options; }
std::optional<Box> ConfigurationSpace::extent() const { return impl_->extent; }
std::optional<Box> ConfigurationSpace::free_box() const { return impl_->free_box; }
const std::vector<Point>& ConfigurationSpace::disk_polygon() const { return impl_->kgon; }
void ConfigurationSpace::cell_edges_near(const Box& box, double reach, std::vector<std::pair<Point, Point>>& out) const {
  // rounded outwards past any rounding of the caller's own "farther than reach" tests
  const Box near = grown_box({box.xmin, box.ymin}, {box.xmax, box.ymax}, widened(reach));
  for (std::size_t i = 0; i < impl_->cells.size(); ++i) {
    const ConvexCell& c = impl_->cells[i];
    if (!boxes_meet(near, c.box)) continue;
    const std::size_t n = c.vertices.size();
    auto edge = [&](std::size_t k) { return std::pair{c.vertices[k], c.vertices[(k + 1) % n]}; };
    if (Impl::CellEdges* grid = impl_->cell_edges.empty() ? nullptr : impl_->cell_edges[i].get()) {
      std::call_once(grid->made, [&] {
        std::vector<Box> boxes;
        for (std::size_t k = 0; k < n; ++k) boxes.push_back(segment_box(c.vertices[k], c.vertices[(k + 1) % n]));
        grid->grid = BoxGrid(boxes);
      });
      grid->grid.query(near, [&](std::uint32_t k) { out.push_back(edge(k)); });
      continue;
    }
    for (std::size_t k = 0; k < n; ++k)
      if (const auto [p, q] = edge(k); boxes_meet(near, segment_box(p, q))) out.push_back({p, q});
  }
}

double ConfigurationSpace::build_ms() const { return impl_->build_ms; }

const std::vector<ConfigurationSpace::Corner>& ConfigurationSpace::corners() const {
  std::call_once(impl_->corners_once, [this] {
    std::map<std::pair<double, double>, std::size_t> index;
    std::vector<Corner> all;
    for (const ConvexCell& cell : impl_->cells) {
      const std::size_t n = cell.vertices.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Point v = cell.vertices[i];
        auto [it, fresh] = index.try_emplace({v.x, v.y}, all.size());
        if (fresh) all.push_back({v, {}});
        all[it->second].neighbours.emplace_back(cell.vertices[(i + n - 1) % n], cell.vertices[(i + 1) % n]);
      }
    }
    for (Corner& c : all)
      if (point_free(c.p)) impl_->corners.push_back(std::move(c));
  });
  return impl_->corners;
}

// The functions of cspace_internals.h that reach inside: its friend.
struct CSpaceInternals {
  using Impl = ConfigurationSpace::Impl;
  static const Impl* impl(const ConfigurationSpace& cs) { return cs.impl_.get(); }

  static std::shared_ptr<void> cache(const ConfigurationSpace& cs, std::type_index type, int key,
                                     const std::function<std::shared_ptr<void>()>& make) {
    Impl& impl = *cs.impl_;
    Impl::CacheSlot* slot;
    {
      const std::lock_guard<std::mutex> lock(impl.caches_mutex);
      std::unique_ptr<Impl::CacheSlot>& s = impl.caches[{type, key}];
      if (!s) s = std::make_unique<Impl::CacheSlot>();
      slot = s.get();
    }
    // made outside the lock: a cache that is slow to make holds up only the threads that want it
    std::call_once(slot->made, [&] { slot->value = make(); });
    return slot->value;
  }
};

ExactSegmentTest exact_segment_test(const ConfigurationSpace& cs) {
  // the Impl, not cs: it stays put when the ConfigurationSpace is moved
  const CSpaceInternals::Impl* impl = CSpaceInternals::impl(cs);
  return [impl](Point a, Point b, const DiskCircle* round, CellsFirst* first) {
    return impl->segment_free(a, b, round, first);
  };
}

const detail::PieceEdges* piece_edges(const ConfigurationSpace& cs, std::size_t cell) {
  const CSpaceInternals::Impl* impl = CSpaceInternals::impl(cs);
  return impl->piece_edges.empty() ? nullptr : impl->piece_edges[cell].get();
}

std::shared_ptr<void> cspace_cache(const ConfigurationSpace& cs, std::type_index type, int key,
                                   const std::function<std::shared_ptr<void>()>& make) {
  return CSpaceInternals::cache(cs, type, key, make);
}

std::vector<char> touching_corners(const ConfigurationSpace& cs) {
  const std::vector<ConvexCell>& cells = cs.cells();
  std::vector<Box> boxes;
  for (const ConvexCell& c : cells) boxes.push_back(c.box);
  const BoxGrid grid(boxes);
  std::vector<char> touching;
  for (const ConfigurationSpace::Corner& corner : cs.corners()) {
    const Point p = corner.p;
    std::optional<std::size_t> first;
    bool touch = false;
    grid.query({p.x, p.y, p.x, p.y}, [&](std::uint32_t k) {
      const ConvexCell& c = cells[k];
      if (touch || !inside_closed(c.box, p) || c.vertices.empty()) return;
      if (detail::segment_clears_piece(c.vertices, 0, p, p)) return;
      if (!first) first = c.obstacle;
      else if (*first != c.obstacle) touch = true;
    });
    touching.push_back(touch);
  }
  return touching;
}

std::string id_lists_bytes(const std::vector<std::vector<std::uint32_t>>& lists) {
  CellWriter w;
  w.count(lists.size());
  for (const std::vector<std::uint32_t>& list : lists) w.ids(list);
  return std::move(w.bytes);
}

std::vector<std::vector<std::uint32_t>> id_lists_from_bytes(std::string_view bytes, const char* what) {
  CellReader r(bytes, what);
  std::vector<std::vector<std::uint32_t>> lists(r.count(r.left() / 8));  // a list takes 8 bytes at least
  for (std::vector<std::uint32_t>& list : lists) list = r.ids();
  if (r.left()) throw std::invalid_argument(std::string(what) + ": bytes left over");
  return lists;
}

const std::vector<Polygon>& ConfigurationSpace::exact_union() const {
  std::call_once(impl_->union_once, [this] {
    impl_->exact_union = detail::cspace_union(impl_->obstacles, impl_->options.robot_radius,
                                              impl_->options.disk_sides);
  });
  return impl_->exact_union;
}

const std::vector<CurvePolygon>& ConfigurationSpace::disk_union() const {
  std::call_once(impl_->disk_once, [this] {
    impl_->disk_union = detail::disk_cspace_union(impl_->obstacles, impl_->options.robot_radius);
  });
  return impl_->disk_union.polygons;
}

const std::vector<std::string>& ConfigurationSpace::disk_union_warnings() const {
  disk_union();
  return impl_->disk_union.warnings;
}

}  // namespace psoplan
